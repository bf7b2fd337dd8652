#include "continuum/sh/noise.hpp"

#include <cmath>

namespace lf::sh {

double Noise::intensity(const Grid& g, double eta_prime, std::size_t m) {
  const bool real_mode = (m == 0 || m == g.N / 2);
  return real_mode ? eta_prime / g.L : eta_prime / (2.0 * g.L);
}

Noise::Noise(const Scheme& scheme, const Semilinear& p, Rng stream)
    : s_(p.modes(), 0.0), s2_(2 * p.modes(), 0.0), xi_(2 * p.modes(), 0.0), rng_(stream) {
  const double eta = p.model().noise_intensity();
  active_ = eta > 0.0;
  if (!active_) return;
  const double dt = scheme.dt();
  const std::size_t nyquist = p.grid().N / 2;
  for (std::size_t m = 0; m < p.modes(); ++m) {
    if (p.mask()[m] == 0.0) continue;  // dealiased-away modes stay empty
    const double z = p.lambda()[m] * dt;
    double ratio = 1.0;  // (R^2 - 1)/(2z) -> R'(0) = 1
    if (z != 0.0) {
      const double rm1 = scheme.amplification_minus_one(z);
      ratio = rm1 * (rm1 + 2.0) / (2.0 * z);
    }
    // ratio < 0 only beyond the scheme's linear stability limit; the run then blows up
    // and is stopped with a message, so no noise is the honest choice there.
    s_[m] = std::sqrt(std::max(0.0, intensity(p.grid(), eta, m) * dt * ratio));
    s2_[2 * m] = s_[m];
    s2_[2 * m + 1] = (m == 0 || m == nyquist) ? 0.0 : s_[m];  // real modes: real noise
  }
}

namespace {
// w += s xi over the flat (re, im) array; AVX2 clone where available (same bits, no FMA).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
__attribute__((target_clones("avx2", "default")))
#endif
void add_scaled(std::size_t n, const double* __restrict s, const double* __restrict xi,
                double* __restrict w) {
  for (std::size_t j = 0; j < n; ++j) w[j] += s[j] * xi[j];
}
}  // namespace

void Noise::apply(cplx* wc) {
  // The deviates first, in the order of the per-mode loop (re of m = 0, then re, im of
  // each 0 < m < N/2, then re of N/2, one stream), then one flat multiply-add on doubles
  // (on std::complex GCC spills to the stack).
  const std::size_t m = s_.size();
  double* xi = xi_.data();
  xi[0] = normal_(rng_);
  for (std::size_t j = 2; j + 2 < 2 * m; ++j) xi[j] = normal_(rng_);
  xi[2 * m - 2] = normal_(rng_);  // xi[1] and xi[2m - 1] stay 0: real modes
  add_scaled(2 * m, s2_.data(), xi, reinterpret_cast<double*>(wc));
}

}  // namespace lf::sh
