#pragma once
// The equation, kept apart from the integrators:
//   da/dt = eps a - g |a|^(2m) a + sqrt(D) zeta(t),  a = x + i y complex,
//   zeta = zeta_x + i zeta_y, <zeta_x(t) zeta_x(t')> = <zeta_y(t) zeta_y(t')> = delta(t - t').
// m = 1: the paper's cubic amplitude equation (section sec:Amplitude, D = eta; its mode is
// eq. a_max); m = 2: eq. quintic (D = sigma; mode eq. a_max5). Model::Linear switches the
// nonlinearity off (g = 0): an Ornstein-Uhlenbeck process, stationary only for eps < 0,
// with <|a|^2> = D/|eps| exactly (the check on the noise convention).
#include <string>

#include "continuum/stationary/stationary.hpp"

namespace lf::langevin {

enum class Model { Linear = 0, Cubic = 1, Quintic = 2 };

const char* name(Model m);                  // "linear" | "cubic" | "quintic"
Model model_from_name(const std::string&);  // throws InputError naming the choices
// The exact P_s of the stationary library (cubic/quintic only; throws for Linear).
stationary::Model to_stationary(Model m);

struct Equation {
  Model model = Model::Cubic;
  double eps = 0.0;  // bifurcation parameter
  double D = 1e-3;   // noise intensity (eta for cubic, sigma for quintic)

  int order() const { return static_cast<int>(model); }  // m, 0 for linear
  // Throws InputError unless D > 0 and (model != Linear or eps < 0).
  void validate() const;
  // Radial relaxation time near the most probable |a|: 1/|f'(r*)| for the Ito drift of
  // r = |a|, f(r) = eps r - g r^(2m+1) + D/(2r). Sets default burn-in and sampling times.
  double relaxation_time() const;
  // Most probable |a| of the exact P_s (Linear: sqrt(D/(2|eps|)), Rayleigh).
  double mode() const;
};

// Compile-time drift for the hot loops: drift(a) = coeff(|a|^2) a, coeff = eps - g r2^M.
template <int M>
struct Drift {
  double eps;
  static constexpr int order = M;
  double coeff(double r2) const {
    if constexpr (M == 0) return eps;
    else if constexpr (M == 1) return eps - r2;
    else return eps - r2 * r2;
  }
  // |a|^(2M) for r2 = |a|^2.
  static double power(double r2) {
    if constexpr (M == 0) return 0.0;
    else if constexpr (M == 1) return r2;
    else return r2 * r2;
  }
};

}  // namespace lf::langevin
