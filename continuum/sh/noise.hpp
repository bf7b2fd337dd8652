#pragma once
// Additive noise, added after each deterministic step: w^_m += s_m xi, xi ~ N(0, 1) for
// each real component. On the grid, sqrt(eta') zeta(x_j, t) over a step dt is
// sqrt(eta' dt / dx) xi_j, so with w^_m = (1/N) sum_j w_j e^{-i k_m x_j} each real
// component of a mode 0 < m < N/2 receives a Wiener increment of intensity
//   q_m = eta' / (2 L),
// while m = 0 and m = N/2 (real modes: e^{-i k x_j} = +-1) have one real component of
// intensity q_m = eta' / L and a zero imaginary part (docs/swift-hohenberg.md).
//
// The amplitude s_m makes the linear recursion x -> R(z) x + s_m xi (R the scheme's
// amplification factor, z = lambda_m dt) reproduce the exact Ornstein-Uhlenbeck process:
//   s_m^2 = q_m dt (R^2 - 1) / (2 z)        (-> q_m dt as z -> 0).
// For the exponential schemes (R = e^z) this is the exact OU variance of one step,
// q_m (e^{2 z} - 1)/(2 lambda), for any dt; for the others it gives the exact stationary
// variance q_m / (2 |lambda_m|) of every decaying mode, for any stable dt.
#include <vector>

#include "common/rng.hpp"
#include "continuum/sh/normal.hpp"
#include "continuum/sh/schemes/scheme.hpp"

namespace lf::sh {

class Noise {
 public:
  // The deviates come from `stream` (the solver passes Rng(seed, 0)), one ziggurat draw
  // per real component in mode order: reproducible bit for bit for a given seed.
  Noise(const Scheme& scheme, const Semilinear& p, Rng stream);
  // Intensity q_m of one real component of mode m (0 for the imaginary part of m = 0, N/2).
  static double intensity(const Grid& g, double eta_prime, std::size_t m);
  const std::vector<double>& amplitude() const { return s_; }
  bool active() const { return active_; }
  // w^_m += s_m (xi_re + i xi_im) on every mode (xi_im = 0 for m = 0, N/2); allocates nothing.
  void apply(cplx* w);

 private:
  std::vector<double> s_;   // s_m, the amplitude of each real component
  std::vector<double> s2_;  // per real component (re, im interleaved), for one flat loop
  std::vector<double> xi_;  // one step's deviates, (re, im) per mode; im = 0 for m = 0, N/2
  bool active_ = false;
  Rng rng_;
  Ziggurat normal_;
};

}  // namespace lf::sh
