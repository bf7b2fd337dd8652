// <C>_t read as the time average of C(t) (Sec. sec:ConvectionIntensity, eq.
// eq:convection_intensity on each short-time field): windows with a known C(t) give it back,
// and the two readings of <C>_t differ as the paper's discussion says they must: a roll that
// reverses from window to window has a large C(t) in every window but none in the
// time-averaged field ("the convective velocity field is present only as an average").
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "granular/analysis/convection_intensity.hpp"

using namespace lf::granular::analysis;

namespace {
// nw windows of nz x nx; in window w, row 1 holds +c_w on the left half and -c_w on the
// right half (C = c_w), row 0 holds +-0.2 c_w (a lower difference), row 2 is empty.
struct Windows {
  std::size_t nw, nz = 3, nx = 6;
  std::vector<double> vz, count, samples, c;
  explicit Windows(std::size_t n, bool reversing) : nw(n) {
    const std::size_t per = nz * nx;
    vz.assign(nw * per, 0.0);
    count.assign(nw * per, 0.0);
    samples.assign(nw, 10.0);
    for (std::size_t w = 0; w < nw; ++w) {
      const double cw = 0.5 + 0.1 * static_cast<double>(w % 7), sign = reversing && (w % 2) ? -1.0 : 1.0;
      c.push_back(cw);
      for (std::size_t x = 0; x < nx; ++x) {
        const double s = (x < nx / 2 ? 1.0 : -1.0) * sign;
        vz[w * per + 1 * nx + x] = s * cw;
        vz[w * per + 0 * nx + x] = s * 0.2 * cw;
        count[w * per + 1 * nx + x] = count[w * per + 0 * nx + x] = 20.0;  // 2 per sample
      }
    }
  }
};
}  // namespace

TEST(ConvectionSeries, KnownWindowsGiveTheirCAndItsMean) {
  const Windows win(21, false);
  const auto C = convection_series(win.vz, win.count, win.samples, win.nz, win.nx);
  ASSERT_EQ(C.size(), win.nw);
  double mean = 0, want = 0;
  for (std::size_t w = 0; w < win.nw; ++w) {
    EXPECT_DOUBLE_EQ(C[w], win.c[w]);
    mean += C[w] / win.nw;
    want += win.c[w] / win.nw;
  }
  EXPECT_NEAR(mean, want, 1e-15);
}

TEST(ConvectionSeries, ReversingRollsAreSeenByCOfTAndNotByTheAveragedField) {
  const Windows win(20, true);  // an even number of windows: the roll's mean is zero
  const auto C = convection_series(win.vz, win.count, win.samples, win.nz, win.nx);
  for (std::size_t w = 0; w < win.nw; ++w) EXPECT_DOUBLE_EQ(C[w], win.c[w]);
  // the time-averaged field of the same windows (count-weighted mean velocity per bin)
  const std::size_t per = win.nz * win.nx;
  std::vector<double> vz(per, 0.0), cnt(per, 0.0);
  double samples = 0;
  for (std::size_t w = 0; w < win.nw; ++w) {
    samples += win.samples[w];
    for (std::size_t i = 0; i < per; ++i) {
      vz[i] += win.vz[w * per + i] * win.count[w * per + i];
      cnt[i] += win.count[w * per + i];
    }
  }
  for (std::size_t i = 0; i < per; ++i) vz[i] = cnt[i] > 0 ? vz[i] / cnt[i] : 0.0;
  const auto avg = convection_intensity(vz, cnt, win.nz, win.nx, samples);
  EXPECT_LT(avg.C, 0.05 * C[0]);  // reversing rolls cancel in the average: only the w % 7 imbalance is left
}

TEST(ConvectionSeries, EmptyWindowIsNaNAndSizesAreChecked) {
  Windows win(3, false);
  const std::size_t per = win.nz * win.nx;
  for (std::size_t i = 0; i < per; ++i) win.count[per + i] = 0.0;
  const auto C = convection_series(win.vz, win.count, win.samples, win.nz, win.nx);
  EXPECT_TRUE(std::isnan(C[1]));
  EXPECT_FALSE(std::isnan(C[0]));
  win.samples.push_back(1.0);
  EXPECT_THROW(convection_series(win.vz, win.count, win.samples, win.nz, win.nx), std::invalid_argument);
}
