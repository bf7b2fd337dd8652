#pragma once
// Low-frequency oscillations of the bed (Sec. sec:ConvectionTransient, Rivas et al. 2013):
// the power spectrum of z_cm(t) (least-squares line removed, Hann window, FFTW r2c planned
// once) and its dominant frequency f* (cycles per time unit) in [2 / (n dt), f_max], refined by a parabola
// through the peak bin and its neighbours. f_max defaults to half the drive frequency
// omega / (4 pi), so the drive itself is never taken for the LFO.
#include <cstddef>
#include <span>
#include <vector>

namespace lf::granular::analysis {

struct Spectrum {
  std::vector<double> f, power;  // f_m = m / (n dt), m = 0 .. n/2; power: |FFT|^2 dt / n
  double f_peak = 0;             // NaN when the series is too short
};

Spectrum lfo_spectrum(std::span<const double> z, double dt, double f_max);

}  // namespace lf::granular::analysis
