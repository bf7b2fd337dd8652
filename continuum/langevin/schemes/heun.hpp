#pragma once
// Stochastic Heun (predictor-corrector with the same increment in both stages):
//   p  = a + h f(a) + sqrt(D h) N,   a' = a + (h/2)(f(a) + f(p)) + sqrt(D h) N.
// For additive noise it is of weak order 2 (Greiner, Strittmatter & Honerkamp, J. Stat.
// Phys. 51, 95 (1988)): its expansion matches the weak Taylor scheme of order 2 in mean.
// Explicit, so it shares Euler-Maruyama's divergence at large h |a|^(2m).
#include <cmath>

#include "continuum/langevin/equation.hpp"

namespace lf::langevin {

template <class DriftT>
struct Heun {
  static constexpr const char* kName = "heun";
  static constexpr int kWeakOrder = 2;
  DriftT drift;
  double h, s;
  Heun(const Equation& e, double dt) : drift{e.eps}, h(dt), s(std::sqrt(e.D * dt)) {}
  void step(double& x, double& y, double n1, double n2) const {
    const double c0 = drift.coeff(x * x + y * y);
    const double wx = s * n1, wy = s * n2;
    const double px = x + h * c0 * x + wx, py = y + h * c0 * y + wy;
    const double c1 = drift.coeff(px * px + py * py);
    x += 0.5 * h * (c0 * x + c1 * px) + wx;
    y += 0.5 * h * (c0 * y + c1 * py) + wy;
  }
};

}  // namespace lf::langevin
