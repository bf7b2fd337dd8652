#include "continuum/sh/noise.hpp"

#include <cmath>

namespace lf::sh {

double Noise::intensity(const Grid& g, double eta_prime, std::size_t m) {
  const bool real_mode = (m == 0 || m == g.N / 2);
  return real_mode ? eta_prime / g.L : eta_prime / (2.0 * g.L);
}

Noise::Noise(const Scheme& scheme, const Semilinear& p) : s_(p.modes(), 0.0) {
  const double eta = p.model().noise_intensity();
  active_ = eta > 0.0;
  if (!active_) return;
  const double dt = scheme.dt();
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
  }
}

void Noise::apply(cplx* w, Rng& rng) const {
  const std::size_t m = s_.size();
  w[0] += s_[0] * normal_(rng);
  for (std::size_t i = 1; i + 1 < m; ++i) {
    const double re = normal_(rng);
    const double im = normal_(rng);
    w[i] += cplx(s_[i] * re, s_[i] * im);
  }
  w[m - 1] += s_[m - 1] * normal_(rng);  // Nyquist: real
}

}  // namespace lf::sh
