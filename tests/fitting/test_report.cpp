// The report pieces: base64 against RFC 4648 vectors, the power-law fit on exact data, the
// report data gathered from inputs this test writes (sweep CSV, Langevin-style HDF5), and
// the whole page from build_report.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "common/error.hpp"
#include "common/h5.hpp"
#include "continuum/langevin/run.hpp"
#include "continuum/langevin/scene_schema.hpp"
#include "continuum/stationary/stationary.hpp"
#include "fitting/power_law.hpp"
#include "fitting/report/html.hpp"
#include "fitting/report/report.hpp"
#include "fitting/report/report_data.hpp"
#include "fitting/report/scene_schema.hpp"

using namespace lf;
using namespace lf::fitting;
using namespace lf::fitting::report;
namespace fs = std::filesystem;

TEST(Report, Base64MatchesRfc4648) {
  EXPECT_EQ(base64(""), "");
  EXPECT_EQ(base64("f"), "Zg==");
  EXPECT_EQ(base64("fo"), "Zm8=");
  EXPECT_EQ(base64("foo"), "Zm9v");
  EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(base64(std::string("\xff\x00\x10", 3)), "/wAQ");
  EXPECT_EQ(html_escape("<a & \"b\">"), "&lt;a &amp; &quot;b&quot;&gt;");
}

TEST(Report, PowerLawOnExactData) {
  std::vector<double> e, y;
  for (double x : {-0.3, -0.2, -0.1, -0.05, -0.02}) e.push_back(x), y.push_back(0.8 * std::pow(-x, -0.59));
  const auto p = fit_power_law(e, y, {});
  EXPECT_NEAR(p.xi, 0.59, 1e-12);
  EXPECT_NEAR(p.c, 0.8, 1e-12);
  EXPECT_THROW(fit_power_law({-0.1, 0.0}, {1.0, 2.0}, {}), InputError);
}

namespace {

struct Inputs {
  fs::path dir, sweep, amp;
};

Inputs write_inputs() {
  Inputs in;
  in.dir = fs::temp_directory_path() / ("lf_report_" + std::to_string(::getpid()));
  fs::create_directories(in.dir);
  in.sweep = in.dir / "summary.csv";
  {
    std::ofstream f(in.sweep);
    f.precision(17);
    f << "# synthetic sweep: quintic <A_c> with sigma = 8e-4, omega_c = 33.4, no noise\n";
    f << "omega,eps,boundary,C_mean,A_c_mean,A_c_err,wall_seconds,events\n";
    for (int i = 0; i <= 16; ++i) {
      const double w = 30 + 0.5 * i, e = (w - 33.4) / 33.4;
      const double a = stationary::mode(stationary::Model::Quintic, e, 8e-4);
      f << w << "," << e << ",ebc," << 0.1 * w * (e > 0 ? 1.5 : 0.7) << "," << a << ","
        << 0.02 * a << ",2,1000\n";
    }
  }
  // the Langevin producer's own output (continuum/langevin/run.hpp), read by its reader
  in.amp = in.dir / "amplitude.h5";
  const Scene amp = Scene::defaults(langevin::scene_schema(),
                                    {"model.name=\"cubic\"", "model.eps=0.02", "model.D=1e-3", "run.dt=0.5",
                                     "run.time=50.0", "run.sample_dt=0.5", "run.realisations=200", "output.bins=40"});
  langevin::run_scene(amp, in.amp, true);
  return in;
}

Scene scene_for(const Inputs& in) {
  return Scene::defaults(report_schema(),
                         {"inputs.sweeps=[\"" + in.sweep.string() + "\"]",
                          "inputs.amplitude=[\"" + in.amp.string() + "\"]", "fit.bootstrap=0"});
}

}  // namespace

TEST(Report, GathersFitsHistogramsCostsAndMissing) {
  const auto in = write_inputs();
  const auto d = gather_report_data(scene_for(in));
  ASSERT_EQ(d["amplitude_fits"].size(), 2u);  // the paper's convention, then a free scale
  const auto& q = d["amplitude_fits"][0]["result"]["quintic"];
  EXPECT_NEAR(q["sigma"].get<double>(), 8e-4, 1e-9);  // exact data: exact sigma
  EXPECT_EQ(d["amplitude_fits"][0]["result"]["preferred"], "quintic");
  EXPECT_FALSE(q.contains("scale"));
  // the data were made with a = A_c: the free scale is 1 and sigma unchanged
  const auto& qs = d["amplitude_fits"][1]["result"]["quintic"];
  EXPECT_NEAR(qs["scale"].get<double>(), 1.0, 1e-6);
  EXPECT_NEAR(qs["sigma"].get<double>(), 8e-4, 1e-8);
  EXPECT_NEAR(d["sweeps"][0]["omega_c"].get<double>(), 33.4, 1e-9);
  ASSERT_EQ(d["ps"]["histograms"].size(), 1u);
  const auto& h = d["ps"]["histograms"][0];
  EXPECT_EQ(h["source"], "langevin");
  // the P_s drawn is the one of the run's own scene
  EXPECT_EQ(h["model"], "cubic");
  EXPECT_EQ(h["eps"].get<double>(), 0.02);
  EXPECT_EQ(h["D"].get<double>(), 1e-3);
  EXPECT_EQ(h["edges"].size(), 41u);
  // The exact curve the file's eps and D fix integrates to 1 (trapezoid over the table).
  const auto& c = d["ps"]["curves"][0];
  const auto r = c["r"].get<std::vector<double>>(), p = c["p"].get<std::vector<double>>();
  double s = 0;
  for (std::size_t i = 1; i < r.size(); ++i) s += 0.5 * (p[i] + p[i - 1]) * (r[i] - r[i - 1]);
  EXPECT_NEAR(s, 1.0, 1e-3);
  ASSERT_EQ(d["costs"].size(), 2u);
  EXPECT_DOUBLE_EQ(d["costs"][0]["wall_seconds"].get<double>(), 34.0);
  EXPECT_DOUBLE_EQ(d["costs"][0]["work"].get<double>(), 17000.0);
  // the ensemble's work: 200 realisations x 100 steps of dt = 0.5 (over time 50)
  EXPECT_EQ(d["costs"][1]["work_unit"], "realisation-steps");
  EXPECT_EQ(d["costs"][1]["work"].get<double>(), 200.0 * 100.0);
  EXPECT_TRUE(d["missing"].contains("structure"));  // no S(k) input: said, not skipped
  EXPECT_TRUE(d["missing"].contains("ps"));         // no SH, no particle samples
  fs::remove_all(in.dir);
}

TEST(Report, WritesOneSelfContainedPage) {
  const auto in = write_inputs();
  const auto out = in.dir / "out";
  const auto r = build_report(scene_for(in), out, "test");
  std::ifstream f(r.html);
  const std::string html((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  for (const char* fig : {"C_omega", "C_star", "A_c", "P_s"})
    EXPECT_NE(html.find(std::string("alt=\"") + fig + "\" src=\"data:image/png;base64,"), std::string::npos) << fig;
  EXPECT_EQ(html.find("http"), std::string::npos);
  EXPECT_NE(html.find("No S(k) curves"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "report_data.json"));
  fs::remove_all(in.dir);
}

TEST(Report, MissingMatplotlibIsARunError) {
  const auto in = write_inputs();
  auto sc = scene_for(in);
  sc.set("report.python=\"/nonexistent/python3\"");
  EXPECT_THROW(build_report(sc, in.dir / "out", "test"), RunError);
  EXPECT_FALSE(fs::exists(in.dir / "out" / "report.html"));
  fs::remove_all(in.dir);
}

// lambda_c at threshold is 1/k_c of "this maximum" at the point nearest "the transition point"
// (Sec. sec:StaticStructure) whose S(k) maximum is a peak, not the lowest k searched
// (k_c_edge = 1). lambda_c(Sigma) leaves such points out and lists them. A wide sweep with omega_c = 32.5 and A = 0.2:
// lambda = 20 + 0.5 Sigma exactly at 33, 35, 36; 32 and 34 are edge maxima.
TEST(Report, LambdaAtThresholdAndAgainstSigmaSkipMaximaWithoutAPeak) {
  const fs::path dir = fs::temp_directory_path() / ("lf_report_lambda_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path sweep = dir / "summary.csv";
  auto lam = [](double w) { return 20.0 + 0.5 * 0.04 * w * w; };
  {
    std::ofstream f(sweep);
    f.precision(17);
    f << "omega,eps,boundary,branch,amplitude,lx,k_c,k_c_err,k_c_edge\n";
    const std::vector<std::tuple<double, double, int>> pts{
        {31, 1 / 45.0, 0}, {32, 0.01, 1}, {33, 1 / lam(33), 0}, {34, 0.01, 1}, {35, 1 / lam(35), 0}, {36, 1 / lam(36), 0}};
    for (const auto& [w, k, edge] : pts)
      f << w << "," << (w - 32.5) / 32.5 << ",ebc,ebc,0.2,400," << k << "," << 1e-4 << "," << edge << "\n";
  }
  const Scene sc = Scene::defaults(report_schema(), {"inputs.sweeps=[\"" + sweep.string() + "\"]", "fit.bootstrap=0"});
  const auto d = gather_report_data(sc);
  ASSERT_EQ(d["sweeps"].size(), 1u);
  // 32 and 33 are equally near threshold; 32's maximum is an edge (lambda would read 100): 33
  EXPECT_NEAR(d["sweeps"][0]["lambda_c"].get<double>(), lam(33), 1e-9);
  EXPECT_GT(d["sweeps"][0]["lambda_eps"].get<double>(), 0.0);
  ASSERT_EQ(d["lambda_sigma"].size(), 1u);
  const auto& e = d["lambda_sigma"][0];
  EXPECT_EQ(e["Sigma"].size(), 3u);
  ASSERT_EQ(e["Sigma_edge"].size(), 1u);  // 34 (32 is below threshold)
  EXPECT_NEAR(e["Sigma_edge"][0].get<double>(), 0.04 * 34 * 34, 1e-9);
  EXPECT_NEAR(e["fit"]["b"].get<double>(), 0.5, 1e-9);
  EXPECT_NEAR(e["fit"]["a"].get<double>(), 20.0, 1e-6);
  fs::remove_all(dir);
}

// A branch without a transition in its range (eps NaN on every row: a continuation going down
// that keeps its rolls to its lowest omega) has nothing to fit against eps; the page says so
// instead of failing on the first row.
TEST(Report, ABranchWithoutOmegaCSaysSo) {
  const fs::path dir = fs::temp_directory_path() / ("lf_report_no_wc_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path sweep = dir / "summary.csv";
  {
    std::ofstream f(sweep);
    f << "omega,eps,boundary,branch,A_c_mean,A_c_err,tau_v,tau_v_err\n";
    for (double w : {32.0, 33.0, 34.0, 35.0}) f << w << ",nan,ebc,ebc down," << 0.01 * (w - 31) << ",0.001,5,0.5\n";
  }
  const Scene sc = Scene::defaults(report_schema(), {"inputs.sweeps=[\"" + sweep.string() + "\"]", "fit.bootstrap=0"});
  const auto d = gather_report_data(sc);
  ASSERT_FALSE(d["amplitude_fits"].empty());
  EXPECT_NE(d["amplitude_fits"][0].value("error", "").find("no omega_c in this branch"), std::string::npos)
      << d["amplitude_fits"][0].dump();
  ASSERT_FALSE(d["tau_fits"].empty());
  EXPECT_NE(d["tau_fits"][0].value("error", "").find("no omega_c in this branch"), std::string::npos)
      << d["tau_fits"][0].dump();
  fs::remove_all(dir);
}
