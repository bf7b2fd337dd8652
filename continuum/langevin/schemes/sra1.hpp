#pragma once
// Rößler's SRA1 (BIT Numer. Math. 50, 2010; SIAM J. Numer. Anal. 48, 922 (2010)): the
// two-stage stochastic Runge-Kutta method for additive noise, strong order 1.5 and weak
// order 2. For time-independent additive noise g = sqrt(D) its tableau
// (c0 = (0, 3/4), A0_21 = 3/4, B0_21 = 3/2, alpha = (1/3, 2/3), beta1 = (1, 0), beta2 = (-1, 1))
// reduces to
//   H = a + (3/4) h f(a) + (3/2) g I10 / h,     a' = a + h (f(a)/3 + 2 f(H)/3) + g I1,
// with I1 = dW and I10 = int_0^h W ds = (h/2)(dW + dU/sqrt 3), dU an independent N(0, h):
// four normals per step (two per component).
#include <cmath>

#include "continuum/langevin/equation.hpp"

namespace lf::langevin {

template <class DriftT>
struct SRA1 {
  static constexpr const char* kName = "sra1";
  static constexpr int kWeakOrder = 2;
  static constexpr bool kFourNormals = true;
  DriftT drift;
  double h, s;
  SRA1(const Equation& e, double dt) : drift{e.eps}, h(dt), s(std::sqrt(e.D * dt)) {}
  // n1, n2: dW / sqrt(h) per component; n3, n4: dU / sqrt(h).
  void step(double& x, double& y, double n1, double n2, double n3, double n4) const {
    constexpr double kInvSqrt3 = 0.57735026918962576451;
    const double wx = s * n1, wy = s * n2;
    // (3/2) g I10 / h = (3/4) g (dW + dU/sqrt 3)
    const double zx = 0.75 * (wx + s * n3 * kInvSqrt3), zy = 0.75 * (wy + s * n4 * kInvSqrt3);
    const double c0 = drift.coeff(x * x + y * y);
    const double hx = x + 0.75 * h * c0 * x + zx, hy = y + 0.75 * h * c0 * y + zy;
    const double c1 = drift.coeff(hx * hx + hy * hy);
    x += h * (c0 * x + 2.0 * c1 * hx) / 3.0 + wx;
    y += h * (c0 * y + 2.0 * c1 * hy) / 3.0 + wy;
  }
};

}  // namespace lf::langevin
