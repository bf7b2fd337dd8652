#pragma once
// Low-frequency oscillations of the bed (Sec. sec:ConvectionTransient, Rivas et al. 2013):
// "By observing the evolution of the center of mass, and computing its fast-Fourier
// transform, it was verified that this periodic correlation corresponds to the recently
// reported low-frequency oscillations". The LFO frequency f* (cycles per time unit) is the
// spectral peak of z_cm(t) that stands above its red-noise background:
//  - spectrum: Welch's average of Hann-windowed periodograms of segments of `segment`
//    time units, half overlapping, each segment's least-squares line removed (the bed's
//    drift); one-sided PSD, sum over f of power * df = variance. FFTW r2c planned once.
//    The degrees of freedom nu of each bin follow from the number of segments and the
//    window's overlap correlation (Welch 1967).
//  - floor: a bent power law P0 / (1 + (f / f_b)^beta) (beta = 2: AR(1)/Ornstein-Uhlenbeck
//    red noise; z_cm falls faster above its corner, so beta is free, in [0, 8]) fitted to
//    ln P over the search band by least squares with ln's bias for chi^2_nu / nu removed,
//    excluding the bins that stand significantly above the fit, refitted until none changes.
//  - peak: a bin of the band [2 df, f_max] whose power is a strict local maximum, not on the
//    band's edge, with P / floor above the chi^2_nu quantile at false-alarm probability
//    `false_alarm` over the band (Bonferroni); of those, the one highest above the floor.
//    f* is refined by the parabola through ln P at the bin and its two neighbours (so
//    |f* - f_bin| <= df / 2, and f* > 0). No such bin: f* = NaN and `reason` says why.
// f_max is half the drive frequency omega / (4 pi) in the analysis, so the drive itself is
// never taken for the LFO.
#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace lf::granular::analysis {

struct LfoOptions {
  double segment = 100.0;     // Welch segment (time units): resolution df = 1 / segment
  double false_alarm = 0.01;  // probability that red noise alone gives a peak in the band
};

enum class LfoReason {
  found,            // f_peak is the peak
  too_short,        // fewer than 8 samples, or a band of fewer than 5 bins
  not_significant,  // no bin stands above the floor at the false-alarm level
  edge,             // significant power only at the band's edges or not as a local maximum
};
const char* lfo_reason_name(LfoReason r);

struct Spectrum {
  std::vector<double> f, power;  // Welch PSD at f_m = m / (L dt), m = 0 .. L/2 (L samples a segment)
  double f_peak = 0;             // f*, NaN when no peak stands above the floor (see reason)
  // added with the red-noise test:
  std::vector<double> floor;     // the fitted background on f (0 outside the band)
  LfoReason reason = LfoReason::too_short;
  double dof = 0;                // nu of each bin
  double threshold = 0;          // P / floor above this is significant
  double peak_ratio = 0;         // P / floor at the peak bin (NaN without a peak)
  double floor_beta = 0, floor_f_break = 0;  // the floor's shape
  std::size_t segments = 0;
};

Spectrum lfo_spectrum(std::span<const double> z, double dt, double f_max);
Spectrum lfo_spectrum(std::span<const double> z, double dt, double f_max, const LfoOptions& opt);

// Offset of a peak's vertex from bin m in bins, from the parabola through y[m-1], y[m],
// y[m+1]; 0 unless y[m] is a local maximum, never beyond +-1/2.
double parabola_vertex_offset(double ym1, double y0, double yp1);

}  // namespace lf::granular::analysis
