#include "continuum/sh/phi.hpp"

#include <cmath>
#include <complex>
#include <numbers>

namespace lf::sh {

namespace {
using C = std::complex<double>;
constexpr double kContourBelow = 0.5;  // |z| below which the contour mean is used
constexpr int kPoints = 64;            // trapezoidal points on the upper half circle

// Mean of f over the circle z + e^{i theta}. For real z, f(conj u) = conj f(u), so the
// mean over the full circle is the real part of the mean over the upper half.
template <class F>
double contour(F f, double z) {
  double s = 0.0;
  for (int j = 1; j <= kPoints; ++j) {
    const double th = std::numbers::pi * (j - 0.5) / kPoints;
    s += f(C(z + std::cos(th), std::sin(th))).real();
  }
  return s / kPoints;
}

template <class T> T f_phi1(T z) { return (std::exp(z) - 1.0) / z; }
template <class T> T f_phi2(T z) { return (std::exp(z) - 1.0 - z) / (z * z); }
template <class T> T f_phi3(T z) { return (std::exp(z) - 1.0 - z - 0.5 * z * z) / (z * z * z); }
template <class T> T f_kt1(T z) {
  return (-4.0 - z + std::exp(z) * (4.0 - 3.0 * z + z * z)) / (z * z * z);
}
template <class T> T f_kt2(T z) { return (2.0 + z + std::exp(z) * (z - 2.0)) / (z * z * z); }
template <class T> T f_kt3(T z) {
  return (-4.0 - 3.0 * z - z * z + std::exp(z) * (4.0 - z)) / (z * z * z);
}

#define LF_SH_STABLE(fname, impl)                                       \
  double fname(double z) {                                              \
    if (std::abs(z) < kContourBelow) return contour(impl<C>, z);        \
    return impl<double>(z);                                             \
  }
}  // namespace

LF_SH_STABLE(phi1, f_phi1)
LF_SH_STABLE(phi2, f_phi2)
LF_SH_STABLE(phi3, f_phi3)

namespace {
LF_SH_STABLE(kt1, f_kt1)
LF_SH_STABLE(kt2, f_kt2)
LF_SH_STABLE(kt3, f_kt3)
}  // namespace
#undef LF_SH_STABLE

Etdrk4Weights etdrk4_weights(double z) {
  Etdrk4Weights w;
  w.e = std::exp(z);
  w.e2 = std::exp(0.5 * z);
  w.q = 0.5 * phi1(0.5 * z);
  w.f1 = kt1(z);
  w.f2 = kt2(z);
  w.f3 = kt3(z);
  return w;
}

}  // namespace lf::sh
