#pragma once
// Euler-Maruyama: a' = a + h drift(a) + sqrt(D h) N. Weak order 1 (strong order 1 for
// additive noise). Explicit in the superlinear drift, so it diverges once h |a|^(2m) is
// of order 1 (the quintic at large h or from a large initial |a|).
#include <cmath>

#include "continuum/langevin/equation.hpp"

namespace lf::langevin {

template <class DriftT>
struct EulerMaruyama {
  static constexpr const char* kName = "em";
  static constexpr int kWeakOrder = 1;
  DriftT drift;
  double h, s;
  EulerMaruyama(const Equation& e, double dt) : drift{e.eps}, h(dt), s(std::sqrt(e.D * dt)) {}
  void step(double& x, double& y, double n1, double n2) const {
    const double hc = h * drift.coeff(x * x + y * y);
    x += hc * x + s * n1;
    y += hc * y + s * n2;
  }
};

}  // namespace lf::langevin
