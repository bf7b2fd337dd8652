// The program's one real FFT (common/fft.hpp): its transforms against the DFT's closed forms,
// and its one planner lock, taken by every module that plans (Swift-Hohenberg's grid, the
// particle analyses), so that they can plan on threads side by side.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <complex>
#include <future>
#include <memory>
#include <numbers>
#include <thread>
#include <vector>

#include "common/fft.hpp"
#include "continuum/sh/spectral.hpp"
#include "granular/analysis/structure_factor.hpp"
#include "granular/analysis/velocity_correlation.hpp"

namespace {
// sum_j cos(2 pi m j / n + phi) exp(-2 pi i k j / n) = (n/2) e^{i phi} at k = m (0 < m < n/2), 0 elsewhere
TEST(Fft, CosineHasOneLineAndTheRoundTripIsNTimes) {
  const std::size_t n = 48, m = 5;
  const double phi = 0.3;
  lf::RealFft f(n);
  ASSERT_EQ(f.modes(), n / 2 + 1);
  std::vector<double> x(n);
  for (std::size_t j = 0; j < n; ++j) {
    x[j] = std::cos(2 * std::numbers::pi * static_cast<double>(m * j) / static_cast<double>(n) + phi);
    f.real()[j] = x[j];
  }
  f.forward();
  for (std::size_t k = 0; k < f.modes(); ++k) {
    const std::complex<double> want = k == m ? 0.5 * static_cast<double>(n) * std::polar(1.0, phi) : 0.0;
    EXPECT_NEAR(std::abs(f.spectrum()[k] - want), 0.0, 1e-12) << k;
  }
  for (std::size_t j = 0; j < n; ++j) EXPECT_DOUBLE_EQ(f.real()[j], x[j]) << "forward keeps its input";
  f.backward();
  for (std::size_t j = 0; j < n; ++j) EXPECT_NEAR(f.real()[j], static_cast<double>(n) * x[j], 1e-11) << j;
}

TEST(Fft, BadLengthAndPlannerNameAreRefused) {
  EXPECT_THROW(lf::RealFft(0), std::invalid_argument);
  EXPECT_EQ(lf::fft_planner_from_name("measure"), lf::FftPlanner::Measure);
  EXPECT_THROW((void)lf::fft_planner_from_name("patient"), std::exception);
}

// Makes an object on another thread while this one holds the planner lock: it must wait for
// the lock (not finish), then finish once the lock is released. Then the same for destroying
// it (FFTW's plan destruction is a planner call too).
template <class T, class F>
void expect_waits_for_the_planner_lock(F make, const char* what) {
  std::unique_ptr<T> made;
  {
    std::unique_lock hold(lf::fft_planner_mutex());
    auto done = std::async(std::launch::async, [&] { made = make(); });
    EXPECT_EQ(done.wait_for(std::chrono::milliseconds(300)), std::future_status::timeout)
        << what << " planned without the program's planner lock";
    hold.unlock();
    EXPECT_EQ(done.wait_for(std::chrono::seconds(30)), std::future_status::ready) << what;
    done.get();
  }
  ASSERT_TRUE(made) << what;
  std::unique_lock hold(lf::fft_planner_mutex());
  auto gone = std::async(std::launch::async, [&] { made.reset(); });
  EXPECT_EQ(gone.wait_for(std::chrono::milliseconds(300)), std::future_status::timeout)
      << what << " destroyed its plans without the program's planner lock";
  hold.unlock();
  EXPECT_EQ(gone.wait_for(std::chrono::seconds(30)), std::future_status::ready) << what;
  gone.get();
}

TEST(Fft, EveryModulePlansUnderTheOneLock) {
  using lf::granular::analysis::StructureFactor;
  using lf::granular::analysis::VelocityCorrelation;
  expect_waits_for_the_planner_lock<lf::sh::Spectral>(
      [] { return std::make_unique<lf::sh::Spectral>(64, lf::sh::Planner::Estimate); }, "sh::Spectral");
  expect_waits_for_the_planner_lock<StructureFactor>(
      [] { return std::make_unique<StructureFactor>(50, 1.0, lf::granular::analysis::StructureFactorGrid{}); },
      "StructureFactor");
  expect_waits_for_the_planner_lock<VelocityCorrelation>(
      [] { return std::make_unique<VelocityCorrelation>(40, 10, 0.5); }, "VelocityCorrelation");
}

// Plans made and destroyed on four threads at once, of both modules, give the same transforms
// as one made alone (FFTW's planner would corrupt its tables, or crash, if two planned at once).
TEST(Fft, ModulesPlanOnThreadsSideBySide) {
  const std::size_t n = 64;
  std::vector<double> x(n);
  for (std::size_t j = 0; j < n; ++j) x[j] = std::sin(0.37 * static_cast<double>(j * j));
  std::vector<lf::sh::cplx> want(n / 2 + 1);
  lf::sh::Spectral(n, lf::sh::Planner::Estimate).forward(x.data(), want.data());
  std::vector<std::future<double>> worst;
  for (int t = 0; t < 4; ++t)
    worst.push_back(std::async(std::launch::async, [&, t] {
      double err = 0;
      for (int i = 0; i < 200; ++i) {
        if ((i + t) % 2) {
          lf::granular::analysis::StructureFactor s(32 + static_cast<std::size_t>(i % 7), 1.0,
                                                   lf::granular::analysis::StructureFactorGrid{});
        }
        lf::sh::Spectral sp(n, lf::sh::Planner::Estimate);
        std::vector<lf::sh::cplx> got(n / 2 + 1);
        sp.forward(x.data(), got.data());
        for (std::size_t k = 0; k < got.size(); ++k) err = std::max(err, std::abs(got[k] - want[k]));
      }
      return err;
    }));
  for (auto& w : worst) EXPECT_LT(w.get(), 1e-14);
}
}  // namespace
