#pragma once
// Strang splitting into two exactly solvable flows, weak order 2 for the additive noise:
//   N(h/2) O(h) N(h/2),
// O: the linear part plus noise, da = eps a dt + sqrt(D) dW, solved exactly (Ornstein-
//    Uhlenbeck, for either sign of eps): a' = e^(eps h) a + sqrt(D expm1(2 eps h)/(2 eps)) N;
// N: the nonlinearity da/dt = -|a|^(2m) a, whose radius has the closed-form flow
//    r(t) = r0 (1 + 2m r0^(2m) t)^(-1/(2m)) at fixed phase.
// Both sub-flows are exact and N contracts, so the scheme never diverges at any h (up to
// eps h <= 300, where e^(2 eps h) would overflow; resolve() enforces it); with the
// nonlinearity off (Model::Linear) it is the exact OU update, exact at any h.
#include <cmath>

#include "continuum/langevin/equation.hpp"

namespace lf::langevin {

template <class DriftT>
struct StrangSplit {
  static constexpr const char* kName = "split";
  static constexpr int kWeakOrder = 2;
  static constexpr int M = DriftT::order;
  double lambda, s, half_h;
  StrangSplit(const Equation& e, double dt)
      : lambda(std::exp(e.eps * dt)),
        s(std::sqrt(e.eps == 0.0 ? e.D * dt : e.D * std::expm1(2.0 * e.eps * dt) / (2.0 * e.eps))),
        half_h(0.5 * dt) {}
  // Factor r(t)/r0 of the radial flow over time t.
  static double nonlinear_factor(double r2, double t) {
    if constexpr (M == 0) return 1.0;
    else if constexpr (M == 1) return 1.0 / std::sqrt(1.0 + 2.0 * r2 * t);
    else return 1.0 / std::sqrt(std::sqrt(1.0 + 4.0 * r2 * r2 * t));
  }
  void nonlinear(double& x, double& y, double t) const {
    const double f = nonlinear_factor(x * x + y * y, t);
    x *= f;
    y *= f;
  }
  void ou(double& x, double& y, double n1, double n2) const {
    x = lambda * x + s * n1;
    y = lambda * y + s * n2;
  }
  // One full step N(h/2) O(h) N(h/2).
  void step(double& x, double& y, double n1, double n2) const {
    nonlinear(x, y, half_h);
    ou(x, y, n1, n2);
    nonlinear(x, y, half_h);
  }
  // n steps in a row: the inner half steps of N merge into exact full steps (N is a flow),
  // N(h/2) [O N(h)]^(n-1) O N(h/2), one nonlinear evaluation per step.
  static constexpr bool kFused = true;
  void begin(double& x, double& y) const { nonlinear(x, y, half_h); }
  void inner(double& x, double& y, double n1, double n2) const {
    ou(x, y, n1, n2);
    nonlinear(x, y, 2.0 * half_h);
  }
  void last(double& x, double& y, double n1, double n2) const {
    ou(x, y, n1, n2);
    nonlinear(x, y, half_h);
  }
};

}  // namespace lf::langevin
