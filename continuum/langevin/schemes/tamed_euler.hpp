#pragma once
// Tamed Euler (Hutzenthaler, Jentzen & Kloeden, Ann. Appl. Probab. 22, 1611 (2012)):
//   a' = a + h f(a) / (1 + h |f(a)|) + sqrt(D h) N.
// The drift increment is bounded by 1 per step, so the superlinear (cubic, quintic) drift
// can never blow up; weak order 1, the robust baseline.
#include <cmath>

#include "continuum/langevin/equation.hpp"

namespace lf::langevin {

template <class DriftT>
struct TamedEuler {
  static constexpr const char* kName = "tamed";
  static constexpr int kWeakOrder = 1;
  DriftT drift;
  double h, s;
  TamedEuler(const Equation& e, double dt) : drift{e.eps}, h(dt), s(std::sqrt(e.D * dt)) {}
  void step(double& x, double& y, double n1, double n2) const {
    const double r2 = x * x + y * y;
    const double c = drift.coeff(r2);
    const double hc = h * c / (1.0 + h * std::fabs(c) * std::sqrt(r2));
    x += hc * x + s * n1;
    y += hc * y + s * n2;
  }
};

}  // namespace lf::langevin
