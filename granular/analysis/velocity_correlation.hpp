#pragma once
// Self-correlation of the fluctuating velocity field (Sec. sec:ConvectionTransient):
//   F_v(tau) = c_F < delta v(x, t + tau) . delta v(x, t) >_{x, t},  F_v(0) = 1,
//   delta v = v(x, t) - <v(x, t)>_t,
// over the short-time (window-averaged) fields v = (v_x, v_z), arrays [window][bin]. The
// paper writes the mean as <.>_x ("with delta v = v(x, t) - <v(x, t)>_t, and c_F a
// normalization constant such that F_v(0) = 1"); tau is a lag, so the mean runs over t too.
// Only bins whose mean occupancy is at least `min_occupancy` particles per sample over the
// run are used (the bed, not the dilute gas; threshold as in convection_intensity).
// <.>_{x,t} is the mean over the (bin, window pair) products that exist: at lag m the sum of
// delta v(t + m) . delta v(t) over bins and t is divided by the number of pairs whose two
// windows both held particles (n_w - m per bin when none is empty; an empty window has no
// velocity, so it adds neither to the sum nor to the count). <v>_t is taken over a bin's
// occupied windows. Lag sums by FFT (FFTW, zero-padded, planned once per object).
// tau_v: from F_v ~ exp(-tau / tau_v) on its long-time decay ("an initial quick,
// power-law-like decay followed by a slower exponential decrease", sec:ConvectionTransient),
// a least-squares line through ln F_v (GSL gsl_fit_linear) on the fit window:
//   start: the first lag >= 1 where F_v < fit_hi, moved past at most two lags below the floor
//          (within the quick decay a lag of one drive period can fall below it, even below
//          zero: at A = 0.2, Gamma = A omega^2 ~ 200, the bed's flights alternate between
//          successive periods, and F_v at one period was -0.0007 against 0.017 at two, at
//          omega = 32.2); then the line is fitted and the start moved
//          on while F_v there exceeds the fitted tail by more than the fraction tail_excess
//          (the quick decay adds to the tail: it lies above the tail's extrapolation);
//   end:   the last lag before F_v first falls below the floor max(fit_lo, noise_sigmas x
//          the rms of F_v over the upper half of the lags, where nothing is correlated).
// The window, the floor and the fit are reported; fewer than 3 lags in it give NaN.
#include <cstddef>
#include <span>
#include <vector>

namespace lf::granular::analysis {

struct CorrelationFit {
  double tau_v = 0, tau_v_err = 0;  // NaN when the window holds fewer than 3 lags
  double amplitude = 0;             // F_v ~ amplitude exp(-tau / tau_v) in the window
  double window_lo = 0, window_hi = 0;  // fit window in time units
  double floor = 0;                 // the F_v level that ended the window
};

// Where the exponential tail is looked for (see the header comment).
struct TailWindow {
  double fit_hi = 0.5;       // window starts below this
  double fit_lo = 0.005;     // absolute floor
  double tail_excess = 0.1;  // F_v above the fitted tail by more than this: still the quick decay
  double noise_floor = 0.0;  // floor from the noise of F_v (0: none)
};

struct VelocityCorrelationResult {
  std::vector<double> tau, F;  // lags m dt, m = 0 .. n_w / 2
  CorrelationFit fit;
  std::size_t bins_used = 0;
};

struct CorrelationOptions {
  double min_occupancy = 0.1;
  double fit_hi = 0.5, fit_lo = 0.005, tail_excess = 0.1, noise_sigmas = 3.0;
};

class VelocityCorrelation {
 public:
  // n_windows windows of n_bins bins each, window spacing dt (time units).
  VelocityCorrelation(std::size_t n_windows, std::size_t n_bins, double dt);
  ~VelocityCorrelation();
  VelocityCorrelation(const VelocityCorrelation&) = delete;
  VelocityCorrelation& operator=(const VelocityCorrelation&) = delete;

  // occupancy[b]: mean particles per sample of bin b over the run (selects the bins);
  // count[w][b]: particle-samples of bin b in window w (0: empty).
  VelocityCorrelationResult compute(std::span<const double> vx, std::span<const double> vz,
                                    std::span<const double> count, std::span<const double> occupancy,
                                    const CorrelationOptions& opt = {});

 private:
  std::size_t nw_, nb_;
  double dt_;
  struct Fft;
  Fft* fft_;
};

// The exponential fit alone (used on block correlations too).
CorrelationFit fit_exponential_tail(std::span<const double> tau, std::span<const double> F,
                                    const TailWindow& w);
// rms of F over its upper half of lags (the noise level of an uncorrelated estimate).
double upper_half_rms(std::span<const double> F);

}  // namespace lf::granular::analysis
