#include "granular/analysis/velocity_correlation.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <stdexcept>

#include <gsl/gsl_fit.h>

#include "common/fft.hpp"

namespace lf::granular::analysis {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
int padded_length(std::size_t n) {
  int L = 1;
  while (static_cast<std::size_t>(L) < 2 * n) L *= 2;
  return L;
}
}  // namespace

struct VelocityCorrelation::Fft {
  explicit Fft(std::size_t n) : f(n) {}
  lf::RealFft f;
};

VelocityCorrelation::VelocityCorrelation(std::size_t n_windows, std::size_t n_bins, double dt)
    : nw_(n_windows), nb_(n_bins), dt_(dt), fft_(new Fft(padded_length(std::max<std::size_t>(n_windows, 1)))) {}

VelocityCorrelation::~VelocityCorrelation() { delete fft_; }

VelocityCorrelationResult VelocityCorrelation::compute(std::span<const double> vx, std::span<const double> vz,
                                                       std::span<const double> count,
                                                       std::span<const double> occupancy,
                                                       const CorrelationOptions& opt) {
  if (vx.size() != nw_ * nb_ || vz.size() != nw_ * nb_ || count.size() != nw_ * nb_ ||
      occupancy.size() != nb_)
    throw std::invalid_argument("VelocityCorrelation: array sizes do not match");
  VelocityCorrelationResult r;
  const std::size_t max_lag = nw_ / 2;
  // acc[m]: sum over bins, components and window pairs (t, t + m) of dv(t) dv(t + m);
  // pairs[m]: how many such pairs had both windows occupied.
  std::vector<double> acc(max_lag + 1, 0.0), pairs(max_lag + 1, 0.0), bin_pairs(max_lag + 1, 0.0);
  lf::RealFft& f = fft_->f;
  const int L = static_cast<int>(f.size());
  // lagged sums of a zero-padded series by FFT: in[m] <- sum_t y(t) y(t + m), m <= max_lag
  const auto lag_sums = [&](auto&& value, std::vector<double>& out) {
    double* in = f.real();
    for (int i = 0; i < L; ++i) in[i] = 0.0;
    for (std::size_t w = 0; w < nw_; ++w) in[w] = value(w);
    f.forward();
    std::complex<double>* s = f.spectrum();
    for (int k = 0; k <= L / 2; ++k) s[k] = std::norm(s[k]);
    f.backward();  // in[m] = L * sum_t y(t) y(t + m)
    for (std::size_t lag = 0; lag <= max_lag; ++lag) out[lag] += in[lag] / L;
  };
  for (std::size_t b = 0; b < nb_; ++b) {
    if (!(occupancy[b] >= opt.min_occupancy)) continue;
    std::size_t occupied = 0;
    for (std::size_t w = 0; w < nw_; ++w) occupied += count[w * nb_ + b] > 0 ? 1 : 0;
    if (occupied == 0) continue;
    ++r.bins_used;
    const auto occ = [&](std::size_t w) { return count[w * nb_ + b] > 0 ? 1.0 : 0.0; };
    for (const auto* v : {&vx, &vz}) {
      // <v>_t over the windows where the bin held particles
      double m = 0;
      for (std::size_t w = 0; w < nw_; ++w)
        if (count[w * nb_ + b] > 0) m += (*v)[w * nb_ + b];
      m /= static_cast<double>(occupied);
      lag_sums([&](std::size_t w) { return count[w * nb_ + b] > 0 ? (*v)[w * nb_ + b] - m : 0.0; }, acc);
    }
    // pairs with both windows occupied, once per component
    std::vector<double>& pb = bin_pairs;
    std::fill(pb.begin(), pb.end(), 0.0);
    if (occupied == nw_)
      for (std::size_t lag = 0; lag <= max_lag; ++lag) pb[lag] = static_cast<double>(nw_ - lag);
    else
      lag_sums(occ, pb);
    for (std::size_t lag = 0; lag <= max_lag; ++lag) pairs[lag] += 2.0 * pb[lag];
  }
  r.tau.resize(max_lag + 1);
  r.F.resize(max_lag + 1);
  for (std::size_t lag = 0; lag <= max_lag; ++lag) {
    r.tau[lag] = static_cast<double>(lag) * dt_;
    // round-off of the FFT pair count: it is an integer
    const double np = std::round(pairs[lag]);
    r.F[lag] = np > 0 ? acc[lag] / np : kNaN;
  }
  const double F0 = r.F.empty() ? 0.0 : r.F[0];
  for (double& x : r.F) x = F0 > 0 ? x / F0 : kNaN;
  r.fit = fit_exponential_tail(r.tau, r.F,
                               {opt.fit_hi, opt.fit_lo, opt.tail_excess, opt.noise_sigmas * upper_half_rms(r.F)});
  return r;
}

double upper_half_rms(std::span<const double> F) {
  const std::size_t from = F.size() / 2 + 1;
  if (from >= F.size()) return 0.0;
  double s = 0;
  for (std::size_t i = from; i < F.size(); ++i) s += F[i] * F[i];
  return std::sqrt(s / static_cast<double>(F.size() - from));
}

CorrelationFit fit_exponential_tail(std::span<const double> tau, std::span<const double> F,
                                    const TailWindow& w) {
  CorrelationFit fit{kNaN, kNaN, kNaN, kNaN, kNaN, kNaN};
  const double floor = std::max(w.fit_lo, w.noise_floor);
  fit.floor = floor;
  std::size_t lo = 1;
  while (lo < F.size() && !(F[lo] < w.fit_hi)) ++lo;
  // a dip below the floor inside the quick decay (one drive period's anticorrelation) is not
  // the tail's end; the tail starts after it (no further than two lags)
  for (int k = 0; k < 2 && lo < F.size() && !(F[lo] >= floor && F[lo] > 0); ++k) ++lo;
  std::size_t hi = lo;  // exclusive
  while (hi < F.size() && F[hi] >= floor && F[hi] > 0) ++hi;
  double c0 = 0, c1 = 0, cov11 = 0;
  const auto line = [&] {
    double cov00, cov01, sumsq;
    std::vector<double> y;
    for (std::size_t i = lo; i < hi; ++i) y.push_back(std::log(F[i]));
    // gsl_fit_linear estimates the covariance from the scatter about the line.
    gsl_fit_linear(tau.data() + lo, 1, y.data(), 1, y.size(), &c0, &c1, &cov00, &cov01, &cov11, &sumsq);
  };
  if (lo >= F.size() || hi < lo + 3) return fit;
  line();
  // peel the quick decay off the front: it lies above the tail's extrapolation
  while (hi >= lo + 4 && F[lo] > (1.0 + w.tail_excess) * std::exp(c0 + c1 * tau[lo])) {
    ++lo;
    line();
  }
  if (!(c1 < 0)) return fit;
  fit.tau_v = -1.0 / c1;
  fit.tau_v_err = std::sqrt(cov11) / (c1 * c1);
  fit.amplitude = std::exp(c0);
  fit.window_lo = tau[lo];
  fit.window_hi = tau[hi - 1];
  return fit;
}

}  // namespace lf::granular::analysis
