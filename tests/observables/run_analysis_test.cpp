// analyze_run on a run file the test builds from synthetic samples (observers fed by hand,
// written as the runner writes them): a two-roll velocity field v_z = U cos(2 pi x / 50)
// whose amplitude is modulated in time, with a flickering density wave at the same k, gives
// back C = U (within the bin discretisation), k_c = 1/50, the paper's A_c(t) (the mode of
// v_z itself: the standing rolls' amplitude) and A_w(t) (the mode of v_z - <v_z>_t: only
// the modulation).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "common/error.hpp"
#include "common/h5.hpp"
#include "common/provenance.hpp"
#include "common/scene.hpp"
#include "granular/analysis/run_analysis.hpp"
#include "granular/observers/centre_of_mass_observer.hpp"
#include "granular/observers/columns_observer.hpp"
#include "granular/observers/fields_observer.hpp"
#include "granular/scene_schema.hpp"
#include "synthetic.hpp"

using namespace lf::granular;

TEST(RunAnalysis, SyntheticRunFileGivesTheImposedObservables) {
  const double omega = 2 * std::numbers::pi, U = 0.5, dt = 0.1;
  const auto scene = lf::Scene::defaults(granular_schema(), {"drive.omega=6.283185307179586", "box.lx=50.0"});
  FieldsObserver::Config fc;
  fc.sample_dt = dt;
  fc.zmax = 10;
  fc.window_periods = 1;
  fc.block_dt = 10;
  fc.transient = 0;
  FieldsObserver fields(fc);
  ColumnsObserver cols({dt, 1.0, 0.0});
  CentreOfMassObserver com(dt);
  test::OwnedSample s;
  s.box.lx = 50;
  s.box.ly = 5;
  s.drive.omega = omega;
  auto fill = [&](int k) {
    s.clear();
    s.t = k * dt;
    // the mode's amplitude |a(t)| = U sqrt3 / (2 omega) (1 + 0.2 sin), phase fixed: walls pin it
    const double mod = 1.0 + 0.2 * std::sin(0.05 * k);
    for (int ix = 0; ix < 50; ++ix) {
      const double x = ix + 0.5;
      const double c = std::cos(2 * std::numbers::pi * x / 50.0);
      // a density wave at k = 1/50 that flips sign every sample (no uniform part, which a
      // continuous-k S(k) would see leak off k = 0)
      const int layers = 4 + ((c > 0) == (k % 2 == 0) ? 1 : 0);
      for (int iz = 0; iz < layers; ++iz) s.add(x, 2.5, iz + 0.5 + 0.3 * std::sin(0.1 * k), 0, 0, U * mod * c);
    }
  };
  fill(0);
  fields.on_start(s.info(), s.view());
  cols.on_start(s.info(), s.view());
  com.on_start(s.info(), s.view());
  for (int k = 1; k <= 2000; ++k) {
    fill(k);
    fields.on_sample(s.view());
    cols.on_sample(s.view());
    com.on_sample(s.view());
  }
  const auto path = std::filesystem::temp_directory_path() / "lf_obs_synthetic_RUN.h5";
  {
    lf::H5Writer w(path);
    lf::write_provenance(w, lf::Provenance::now(1), &scene);
    w.attr("/", "complete", std::int64_t{1});
    w.attr("/", "t", 200.0);
    for (Observer* o : std::initializer_list<Observer*>{&fields, &cols, &com}) o->write(w, "/" + o->name());
    w.commit();
  }
  analysis::AnalysisOptions opt;
  const auto r = analysis::analyze_run(path, opt);
  const auto& j = r.summary;
  // C: half the spread of the time-averaged profile U <mod> cos at the bin centres
  double mean_mod = 0;
  for (int k = 1; k <= 2000; ++k) mean_mod += (1.0 + 0.2 * std::sin(0.05 * k)) / 2000;
  double hi = -1, lo = 1;
  for (int ix = 0; ix < 50; ++ix) {
    hi = std::max(hi, std::cos(2 * std::numbers::pi * (ix + 0.5) / 50.0));
    lo = std::min(lo, std::cos(2 * std::numbers::pi * (ix + 0.5) / 50.0));
  }
  EXPECT_NEAR(j["C_mean"].get<double>(), 0.5 * U * mean_mod * (hi - lo), 1e-9);
  EXPECT_NEAR(j["C_star"].get<double>(), j["C_mean"].get<double>() / (0.1 * omega), 1e-12);
  EXPECT_TRUE(std::isfinite(j["C_err"].get<double>()));
  // the density flickers at k = 1/50; with one period in the box the continuous S(k) peaks
  // near it (the two sincs of +-k overlap), never below the harmonic value
  EXPECT_GT(j["k_c"].get<double>(), 0.5 / 50);
  EXPECT_LT(j["k_c"].get<double>(), 1.5 / 50);
  EXPECT_GE(j["S_m"].get<double>(), r.sk.S.at(0) * (1 - 1e-12));
  // A_c (Sec. sec:Amplitude, time mean kept) at the wall mode 1/l_x: v_z = U mod cos(2 pi x / 50)
  // is the mode with |a| = sqrt3 U mod / (2 omega), so <A> = sqrt3 U <mod> / (2 omega)
  EXPECT_NEAR(j["A_lx_mean"].get<double>(), std::sqrt(3.0) * U * mean_mod / (2 * omega), 1e-9);
  // at k_c, whatever it is: v_z = U mod(t) f(x) projects to mod(t) |f^(k_c)|, so A_c(t) is
  // proportional to mod(t) and A_w(t) to |mod(t) - <mod>| with the same factor
  ASSERT_EQ(r.A_c.size(), 2000u);
  ASSERT_EQ(r.A_w.size(), 2000u);
  const double factor = r.A_c[0] / (1.0 + 0.2 * std::sin(0.05));
  for (int k = 1; k <= 2000; k += 97) {
    const double mod = 1.0 + 0.2 * std::sin(0.05 * k);
    EXPECT_NEAR(r.A_c[k - 1], factor * mod, 1e-12);
    EXPECT_NEAR(r.A_w[k - 1], factor * std::abs(mod - mean_mod), 1e-12);
  }
  EXPECT_DOUBLE_EQ(j["A_col_mean"].get<double>(), j["A_c_mean"].get<double>());  // the default reading
  EXPECT_TRUE(std::isfinite(j["A_flux_mean"].get<double>()));
  EXPECT_EQ(j["velocity_field"], "column_mean");
  // analysis file: datasets the comparison report reads
  const auto out = std::filesystem::temp_directory_path() / "lf_obs_synthetic_RUN.analysis.h5";
  analysis::write_analysis(r, out);
  lf::H5Reader a(out);
  for (const char* d : {"/S", "/k", "/F_v", "/tau", "/A_c", "/hist_edges", "/hist_density", "/z_cm_power"})
    EXPECT_TRUE(a.exists(d)) << d;
  EXPECT_EQ(a.shape("/hist_edges")[0], a.shape("/hist_density")[0] + 1);
  EXPECT_NEAR(a.attr_real("/", "C_mean"), j["C_mean"].get<double>(), 1e-15);
  // the z_cm oscillation 0.3 sin(0.1 k) has frequency 0.1 / (2 pi dt) = 0.159 per time unit
  EXPECT_NEAR(j["lfo_frequency"].get<double>(), 1.0 / (2 * std::numbers::pi), 0.01);
}

// A 50-wide run file of columns only: counts(ix, k) particles in column ix at sample k
// (t = 0.1 k, k = 0 .. 320), fed through the observers as the engine would.
template <class Counts>
std::filesystem::path column_wave_run(const std::string& name, Counts counts) {
  const auto scene = lf::Scene::defaults(granular_schema(), {"box.lx=50.0"});
  ColumnsObserver cols({0.1, 1.0, 0.0});
  FieldsObserver fields({0.1, 1.0, 10.0, 1, 2.0, 10.0, 0.0});
  CentreOfMassObserver com(0.1);
  test::OwnedSample s;
  s.box.lx = 50;
  s.box.ly = 5;
  auto fill = [&](int k) {
    s.clear();
    s.t = 0.1 * k;
    for (int ix = 0; ix < 50; ++ix)
      for (int p = 0, n = counts(ix, k); p < n; ++p) s.add(ix + 0.5, 2.5, p + 0.5, 0, 0, 0);
  };
  fill(0);
  for (Observer* o : std::initializer_list<Observer*>{&fields, &cols, &com}) o->on_start(s.info(), s.view());
  for (int k = 1; k <= 320; ++k) {
    fill(k);
    for (Observer* o : std::initializer_list<Observer*>{&fields, &cols, &com}) o->on_sample(s.view());
  }
  const auto path = std::filesystem::temp_directory_path() / name;
  lf::H5Writer w(path);
  lf::write_provenance(w, lf::Provenance::now(1), &scene);
  for (Observer* o : std::initializer_list<Observer*>{&fields, &cols, &com}) o->write(w, "/" + o->name());
  w.commit();
  return path;
}

TEST(RunAnalysis, DensityWaveAtTheCriticalModeGivesKc) {
  // columns only: a travelling density wave at k = 2/50 on top of noise-free counts
  const auto path = column_wave_run("lf_obs_wave_RUN.h5", [](int ix, int k) {
    return 6 + static_cast<int>(std::lround(3 * std::cos(2 * std::numbers::pi * (2.0 * (ix + 0.5) / 50.0 - k / 16.0))));
  });
  const auto r = analysis::analyze_run(path);
  // k_c: the maximum of S on the continuous k grid (8 points per harmonic), within a tenth of
  // its step of the imposed mode; the integer counts' distortion moves it a little
  EXPECT_NEAR(r.summary["k_c"].get<double>(), 2.0 / 50.0, 0.1 / (8 * 50.0));
  EXPECT_NEAR(r.summary["lambda_c"].get<double>() * r.summary["k_c"].get<double>(), 1.0, 1e-12);
}

// The paper's k_c is "the position of this maximum", the narrow peak at k ~ 0.02 that the rolls
// make; a longer mode with more variance (the wide box's slow mass drift) must not take its
// place when the search starts above it. Two travelling waves, the stronger (amplitude 3) at
// k = 1/50 and the weaker (1.5) at 4/50: S(k) ~ amplitude^2, so the whole curve's maximum is
// at 1/50, and from k_min = 2.5/50 it is at 4/50.
TEST(RunAnalysis, KcSearchedFromKminFindsTheShorterPeak) {
  const auto path = column_wave_run("lf_obs_two_waves_RUN.h5", [](int ix, int k) {
    const double x = (ix + 0.5) / 50.0;
    return 12 + static_cast<int>(std::lround(3 * std::cos(2 * std::numbers::pi * (x - k / 32.0)) +
                                             1.5 * std::cos(2 * std::numbers::pi * (4 * x - k / 10.0))));
  });
  const auto whole = analysis::analyze_run(path);
  EXPECT_NEAR(whole.summary["k_c"].get<double>(), 1.0 / 50.0, 0.1 / (8 * 50.0));
  analysis::AnalysisOptions o;
  o.k_min = 2.5 / 50.0;
  const auto from = analysis::analyze_run(path, o);
  EXPECT_NEAR(from.summary["k_c"].get<double>(), 4.0 / 50.0, 0.1 / (8 * 50.0));
  EXPECT_DOUBLE_EQ(from.summary["k_min"].get<double>(), 2.5 / 50.0);
  EXPECT_LT(from.summary["S_m"].get<double>(), whole.summary["S_m"].get<double>());
  EXPECT_EQ(whole.summary["k_c_edge"].get<int>(), 0);
  EXPECT_EQ(from.summary["k_c_edge"].get<int>(), 0);
  // from k_min = 1.5/50 the search starts on the falling flank of the 1/50 peak: a box
  // harmonic's transform between harmonics is |sinc|^2, 9 x (2/pi)^2 = 3.6 at half a step,
  // above the 4/50 peak's 1.5^2 = 2.25, so the maximum is the lowest k searched: no peak
  o.k_min = 1.5 / 50.0;
  const auto flank = analysis::analyze_run(path, o);
  EXPECT_EQ(flank.summary["k_c_edge"].get<int>(), 1);
  EXPECT_NEAR(flank.summary["k_c"].get<double>(), 1.5 / 50.0, 1e-12);
  o.k_min = 0.2;  // above k_max = 0.1
  EXPECT_THROW((void)analysis::analyze_run(path, o), lf::InputError);
  std::filesystem::remove(path);
}

// A run file whose datasets disagree in shape is refused by name, not handed to the analysis
// (the h5 fuzz target's input: a real run file with /columns/n's length changed from 75 to 4171
// rows, which made mode_amplitude throw std::invalid_argument out of analyze_run).
TEST(RunAnalysis, DatasetsOfDisagreeingShapeAreRefusedByName) {
  const auto f = std::filesystem::path(LF_SOURCE_DIR) / "tests/fuzz/regressions/h5/h5-columns-shape.h5";
  ASSERT_TRUE(std::filesystem::exists(f)) << f;
  {
    lf::H5Reader in(f);
    ASSERT_EQ(in.shape("/columns/n").at(0), 4171u);
    ASSERT_EQ(in.shape("/columns/vz").at(0), 75u);
  }
  try {
    (void)analysis::analyze_run(f);
    ADD_FAILURE() << "analysed";
  } catch (const lf::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("'/columns/vz' has 450 values, 25026 expected from the shape of '/columns/n'"), std::string::npos)
        << m;
  }
}
