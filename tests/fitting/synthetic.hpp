#pragma once
// Synthetic <A_c>(omega) data made in the tests from the exact modes of the stationary
// densities (continuum/stationary), with known D and omega_c and Gaussian relative noise.
#include <cstdint>
#include <vector>

#include "common/rng.hpp"
#include "continuum/stationary/stationary.hpp"
#include "fitting/amplitude_data.hpp"

namespace lf::fitting::testing {

inline AmplitudeData synthetic_sweep(stationary::Model m, double D, double omega_c,
                                     double rel_noise, std::uint64_t seed,
                                     double w_lo = 30.0, double w_hi = 38.0, int n = 21) {
  AmplitudeData d;
  d.abscissa = Abscissa::Omega;
  d.origin = "synthetic";
  Rng rng(seed, 0);
  for (int i = 0; i < n; ++i) {
    const double w = w_lo + (w_hi - w_lo) * i / (n - 1);
    const double a = stationary::mode(m, (w - omega_c) / omega_c, D);
    d.x.push_back(w);
    d.A.push_back(a * (1.0 + rel_noise * rng.normal()));
    d.A_err.push_back(rel_noise * a);
  }
  return d;
}

// The same in eps (omega_c already divided out).
inline AmplitudeData in_eps(const AmplitudeData& w, double omega_c) {
  AmplitudeData d = w;
  d.abscissa = Abscissa::Eps;
  for (auto& x : d.x) x = (x - omega_c) / omega_c;
  return d;
}

}  // namespace lf::fitting::testing
