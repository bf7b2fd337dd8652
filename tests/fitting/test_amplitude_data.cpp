// Reading fit data: CSV (header, comments, extra and text columns) and the HDF5 sweep
// summary by column name; every kind of bad input is an InputError naming the problem.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "common/error.hpp"
#include "common/h5.hpp"
#include "fitting/amplitude_data.hpp"

using namespace lf;
using namespace lf::fitting;
namespace fs = std::filesystem;

namespace {

fs::path tmpdir() {
  auto d = fs::temp_directory_path() / ("lf_fitting_data_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

std::string message_of(const std::string& csv, const DataSelection& sel = {}) {
  try {
    amplitude_data(DataTable::from_csv_text(csv, "t.csv"), sel);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(DataTable, CsvWithCommentsTextAndExtraColumns) {
  const std::string csv =
      "# a sweep\n"
      "omega, eps, boundary, A_c_mean, A_c_err, note\n"
      "30, -0.1, ebc, 0.05, 0.001, x\n"
      "# interleaved comment\n"
      "31, -0.07, pbc, 0.06, 0.001, y\n"
      "32, -0.04, ebc, 0.07, 0.002, z\n";
  const auto t = DataTable::from_csv_text(csv, "t.csv");
  EXPECT_EQ(t.rows(), 3u);
  EXPECT_TRUE(t.has("omega"));
  EXPECT_TRUE(t.has_text("boundary"));
  EXPECT_FALSE(t.has("boundary"));
  const auto d = amplitude_data(t, {});
  ASSERT_EQ(d.size(), 3u);
  EXPECT_EQ(d.abscissa, Abscissa::Eps);
  EXPECT_DOUBLE_EQ(d.x[1], -0.07);
  EXPECT_DOUBLE_EQ(d.A[2], 0.07);
  EXPECT_DOUBLE_EQ(d.A_err[2], 0.002);
  DataSelection s;
  s.boundary = "ebc";
  const auto e = amplitude_data(t, s);
  ASSERT_EQ(e.size(), 2u);
  EXPECT_DOUBLE_EQ(e.x[1], -0.04);
  s.want_omega = true;
  EXPECT_EQ(amplitude_data(t, s).abscissa, Abscissa::Omega);
}

TEST(DataTable, OptionalErrorColumn) {
  const auto d = amplitude_data(DataTable::from_csv_text("eps,A\n-0.1,0.1\n0.1,0.3\n", "t"), {});
  EXPECT_FALSE(d.weighted());
}

TEST(DataTable, BadInputIsNamed) {
  EXPECT_NE(message_of("eps,B\n0.1,0.2\n").find("missing column 'A'"), std::string::npos);
  EXPECT_NE(message_of("x,A\n0.1,0.2\n").find("missing column 'eps'"), std::string::npos);
  EXPECT_NE(message_of("omega,A\n30,0.2\n").find("--omega-c"), std::string::npos);
  EXPECT_NE(message_of("eps,A\n0.1,0.2\n0.2,0\n").find("row 2"), std::string::npos);
  EXPECT_NE(message_of("eps,A\n0.1,-0.2\n").find("> 0"), std::string::npos);
  EXPECT_NE(message_of("eps,A\n0.1,nan\n").find("finite"), std::string::npos);
  EXPECT_NE(message_of("eps,A\n0.1,inf\n").find("finite"), std::string::npos);
  EXPECT_NE(message_of("eps,A\n0.1,\n").find("finite"), std::string::npos);
  EXPECT_NE(message_of("eps,A,A_err\n0.1,0.2,0\n").find("A_err"), std::string::npos);
  EXPECT_NE(message_of("eps,A\n0.1,0.2\n0.3,0.3\n0.1,0.25\n").find("duplicate eps"),
            std::string::npos);
  EXPECT_NE(message_of("eps,A\n").find("no data rows"), std::string::npos);
  EXPECT_NE(message_of("eps,A\n0.1,0.2,3\n").find("fields"), std::string::npos);
  EXPECT_NE(message_of("eps,A\n0.1,abc\n").find("not numeric"), std::string::npos);
  DataSelection s;
  s.boundary = "dbc";
  EXPECT_NE(message_of("eps,A,boundary\n0.1,0.2,ebc\n", s).find("no row"), std::string::npos);
  EXPECT_THROW(DataTable::load("/nonexistent/file.csv"), InputError);
}

// A sweep summary's seeds of one point: mean, and the larger of the combined errors and the
// seeds' scatter (by hand: seeds 0.2 and 0.3 with errors 0.01: sqrt(2e-4)/2 = 0.0071 against
// sd/sqrt(2) = 0.0707/1.414 = 0.05).
TEST(DataTable, SweepSeedsOfOnePointAreAveraged) {
  const auto d = amplitude_data(DataTable::from_csv_text("eps,A_c_mean,A_c_err,seed_index\n"
                                                         "0.2,0.4,0.02,0\n0.1,0.2,0.01,0\n0.1,0.3,0.01,1\n",
                                                         "summary"),
                                {});
  ASSERT_EQ(d.size(), 2u);
  EXPECT_DOUBLE_EQ(d.x[0], 0.1);
  EXPECT_NEAR(d.A[0], 0.25, 1e-15);
  EXPECT_NEAR(d.A_err[0], 0.05, 1e-12);
  EXPECT_DOUBLE_EQ(d.x[1], 0.2);
  EXPECT_NEAR(d.A[1], 0.4, 1e-15);
  EXPECT_NEAR(d.A_err[1], 0.02, 1e-15);
  // seeds that agree: their own errors, combined
  const auto e = amplitude_data(DataTable::from_csv_text("eps,A,A_err,seed_index\n0.1,0.2,0.03,0\n0.1,0.2,0.04,1\n"
                                                         "0.2,0.3,0.01,0\n",
                                                         "summary"),
                                {});
  EXPECT_NEAR(e.A_err[0], 0.025, 1e-15);
}

TEST(DataTable, Hdf5SweepSummaryByColumnName) {
  const auto path = tmpdir() / "summary.h5";
  {
    using V = std::vector<double>;
    H5Writer w(path);
    w.dimension("point", 4);
    w.dataset("omega", V{30, 32, 34, 36}, {"point"}, "1/sqrt(d/g)", "drive frequency");
    w.dataset("eps", V{-0.1, -0.04, 0.02, 0.08}, {"point"}, "1", "bifurcation parameter");
    w.dataset("A_c_mean", V{0.05, 0.1, 0.3, 0.5}, {"point"}, "1", "mean critical amplitude");
    w.dataset("A_c_err", V{0.001, 0.002, 0.003, 0.004}, {"point"}, "1", "its error");
    w.dataset("C_mean", V{1, 2, 3, 4}, {"point"}, "sqrt(g d)", "convection intensity");
    w.commit();
  }
  const auto t = DataTable::load(path);
  EXPECT_EQ(t.rows(), 4u);
  EXPECT_TRUE(t.has("C_mean"));
  const auto d = amplitude_data(t, {});
  ASSERT_EQ(d.size(), 4u);
  EXPECT_DOUBLE_EQ(d.x[3], 0.08);
  EXPECT_DOUBLE_EQ(d.A[2], 0.3);
  EXPECT_DOUBLE_EQ(d.A_err[0], 0.001);
  DataSelection s;
  s.want_omega = true;
  EXPECT_DOUBLE_EQ(amplitude_data(t, s).x[1], 32.0);
  fs::remove_all(path.parent_path());
}

// A sweep with axes has several branches per boundary (sweep_plan.hpp). Rows of two branches
// at the same omega would be averaged as seeds of one point: they are refused, naming the
// branches, and --branch keeps one.
TEST(AmplitudeData, RowsOfSeveralBranchesAreRefusedAndBranchSelectsOne) {
  const std::string csv =
      "omega,eps,boundary,branch,seed_index,A_c_mean,A_c_err\n"
      "34,0.01,ebc,ebc drive.amplitude=0.1,0,0.010,0.001\n"
      "34,0.05,ebc,ebc drive.amplitude=0.2,0,0.050,0.001\n"
      "35,0.04,ebc,ebc drive.amplitude=0.1,0,0.020,0.001\n"
      "35,0.08,ebc,ebc drive.amplitude=0.2,0,0.070,0.001\n";
  std::string m = message_of(csv);
  EXPECT_NE(m.find("2 branches ('ebc drive.amplitude=0.1', 'ebc drive.amplitude=0.2')"), std::string::npos) << m;
  DataSelection s;
  s.boundary = "ebc";  // one boundary is still two branches
  m = message_of(csv, s);
  EXPECT_NE(m.find("--branch"), std::string::npos) << m;
  s.branch = "ebc drive.amplitude=0.2";
  const auto d = amplitude_data(DataTable::from_csv_text(csv, "t.csv"), s);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_DOUBLE_EQ(d.A[0], 0.050);
  EXPECT_DOUBLE_EQ(d.A[1], 0.070);
  s.branch = "ebc drive.amplitude=0.3";
  m = message_of(csv, s);
  EXPECT_NE(m.find("no row has branch = 'ebc drive.amplitude=0.3'"), std::string::npos) << m;
}

// A branch whose omega_c was not found has eps = NaN in every row. Merging its seeds used
// to loop without end (NaN == NaN is false) and fill the memory (found by `compare` on a
// two-branch sweep summary, 24 GB before the kernel killed it); now the NaN is named.
TEST(AmplitudeData, NanAbscissaeInASweepSummaryAreNamedNotLoopedOn) {
  const std::string csv =
      "omega,eps,seed_index,A_c_mean,A_c_err\n"
      "30,nan,0,0.010,0.001\n"
      "30,nan,1,0.011,0.001\n"
      "40,nan,0,0.020,0.001\n";
  const std::string m = message_of(csv);
  EXPECT_NE(m.find("eps = nan is not finite"), std::string::npos) << m;
  // NaN among finite rows: the finite ones still merge by seed
  AmplitudeData d;
  d.x = {0.1, std::nan(""), 0.1, -0.2};
  d.A = {1.0, 5.0, 3.0, 2.0};
  const auto merged = merge_seeds(d);
  ASSERT_EQ(merged.size(), 3u);
  EXPECT_EQ(merged.x[0], -0.2);
  EXPECT_EQ(merged.x[1], 0.1);
  EXPECT_EQ(merged.A[1], 2.0);
  EXPECT_TRUE(std::isnan(merged.x[2]));
}
