#include "granular/analysis/low_frequency_oscillation.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "granular/analysis/fftw_plans.hpp"

namespace lf::granular::analysis {

Spectrum lfo_spectrum(std::span<const double> z, double dt, double f_max) {
  Spectrum s;
  s.f_peak = std::numeric_limits<double>::quiet_NaN();
  const std::size_t n = z.size();
  if (n < 8) return s;
  // remove the least-squares line (mean and slow drift of the bed), then a Hann window
  double st = 0, sz = 0, stt = 0, stz = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i);
    st += t; sz += z[i]; stt += t * t; stz += t * z[i];
  }
  const double nn = static_cast<double>(n);
  const double slope = (nn * stz - st * sz) / (nn * stt - st * st), icpt = (sz - slope * st) / nn;
  RealFft fft(static_cast<int>(n));
  for (std::size_t i = 0; i < n; ++i) {
    const double hann = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(n - 1));
    fft.real()[i] = (z[i] - icpt - slope * static_cast<double>(i)) * hann;
  }
  fft.forward();
  const std::size_t nf = n / 2 + 1;
  s.f.resize(nf);
  s.power.resize(nf);
  for (std::size_t m = 0; m < nf; ++m) {
    s.f[m] = static_cast<double>(m) / (static_cast<double>(n) * dt);
    const auto& c = fft.spectrum()[m];
    s.power[m] = (c[0] * c[0] + c[1] * c[1]) * dt / static_cast<double>(n);
  }
  std::size_t best = 0;
  // from the third bin on: the Hann window spreads what is left of the drift over m <= 1
  for (std::size_t m = 2; m < nf && s.f[m] <= f_max; ++m)
    if (best == 0 || s.power[m] > s.power[best]) best = m;
  if (best == 0) return s;
  double shift = 0;
  if (best + 1 < nf) {
    const double a = s.power[best - 1], b = s.power[best], c = s.power[best + 1];
    const double den = a - 2 * b + c;
    if (den < 0) shift = 0.5 * (a - c) / den;
  }
  s.f_peak = (static_cast<double>(best) + shift) / (static_cast<double>(n) * dt);
  return s;
}

}  // namespace lf::granular::analysis
