// One contract per stage: a summary written by the sweep's own writer is read back by the
// fit's reader, from the CSV and from the HDF5 file alike, with every registry column, the
// boundary as text in both, and the rows of each boundary kept apart.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "common/summary_columns.hpp"
#include "fitting/amplitude_data.hpp"
#include "fitting/data_table.hpp"
#include "fitting/fit_summary.hpp"
#include "fitting/selection.hpp"
#include "granular/sweep/summary.hpp"

using namespace lf;

namespace {
std::vector<nlohmann::json> rows() {
  std::vector<nlohmann::json> r;
  int i = 0;
  for (const char* b : {"ebc", "pbc"})
    for (double w : {30.0, 31.0, 32.0, 32.5, 33.1, 33.25, 33.4, 34.0, 35.0, 36.0, 38.0}) {
      const double eps = (w - 33.25) / 33.25;
      r.push_back({{"omega", w},
                   {"boundary", b},
                   {"seed", 1000 + i},
                   {"seed_index", 0},
                   // three exact lines: omega_1 = 33, omega_2 = 33.5, two-line omega_c = 33.25
                   {"C_mean", w <= 33.0 ? 0.05 * w + 1.0 : (w <= 33.5 ? 2.65 + 2.0 * (w - 33.0) : 3.65 + 0.1 * (w - 33.5))},
                   {"C_t_mean", 0.2 * w},
                   {"A_c_mean", stationary::mode(stationary::Model::Quintic, eps, 8e-4)},
                   {"A_c_err", 0.01},
                   {"tau_v_resolved", i % 2 == 0},
                   {"events", 123456789ull},
                   {"wall_seconds", 1.5}});
      ++i;
    }
  return r;
}
}  // namespace

TEST(SummaryContract, WriterAndReadersAgreeOnEveryColumn) {
  const auto dir = std::filesystem::temp_directory_path() / "lf_summary_contract";
  std::filesystem::remove_all(dir);
  const auto s = granular::sweep::write_summary(rows(), 0.2, dir);
  const auto csv = fitting::DataTable::load(dir / "summary.csv");
  const auto h5 = fitting::DataTable::load(dir / "summary.h5");
  ASSERT_EQ(csv.rows(), 22u);
  ASSERT_EQ(h5.rows(), 22u);
  for (const auto& c : sweep_summary_columns()) {
    if (c.type == SummaryColumn::Type::Text) {
      ASSERT_TRUE(csv.has_text(c.name)) << c.name;
      ASSERT_TRUE(h5.has_text(c.name)) << c.name;
      EXPECT_EQ(csv.text(c.name), h5.text(c.name)) << c.name;
      continue;
    }
    ASSERT_TRUE(h5.has(c.name)) << c.name;  // every registry column is in the HDF5 file
    if (!csv.has(c.name)) continue;          // a CSV column of only "nan" cells reads as text
    for (std::size_t i = 0; i < csv.rows(); ++i) {
      const double a = csv.col(c.name)[i], b = h5.col(c.name)[i];
      if (std::isnan(a)) EXPECT_TRUE(std::isnan(b) || b == -1) << c.name;  // -1: integer not recorded
      else EXPECT_NEAR(a, b, 1e-9 * std::max(1.0, std::abs(a))) << c.name << " row " << i;
    }
  }
  EXPECT_EQ(h5.text("boundary")[0], "ebc");
  EXPECT_EQ(h5.col("tau_v_resolved")[0], 1.0);
  EXPECT_EQ(h5.col("tau_v_resolved")[1], 0.0);
  // the fit reads one boundary of the HDF5 summary, as of the CSV (the .h5 used to fail:
  // "no text column 'boundary'")
  for (const auto* t : {&csv, &h5}) {
    fitting::DataSelection sel;
    sel.boundary = "pbc";
    const auto d = fitting::amplitude_data(*t, sel);
    EXPECT_EQ(d.size(), 11u);
    const auto f = fitting::fit_mode(d, stationary::Model::Quintic, fitting::FitOptions{});
    EXPECT_NEAR(f.D, 8e-4, 1e-6);  // eps from the writer's two-line omega_c, 33.25 here
  }
  std::filesystem::remove_all(dir);
}
