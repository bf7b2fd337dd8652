#pragma once
// Contact times as roots of quadratics, written for round-off robustness.
#include <cmath>
#include <limits>

namespace lf::granular {

inline constexpr double kNever = std::numeric_limits<double>::infinity();

// A gap h(tau) = c + b tau + a tau^2 that must stay >= 0 (distance to a wall, to the floor,
// to a cell face). Returns the first tau >= 0 at which h reaches 0 while decreasing (the
// "entering" root, h' = -sqrt(disc) there), or kNever. A gap already negative by round-off
// and not opening (c < 0, b <= 0) gives 0: an approaching contact fires at once.
inline double entering_root(double c, double b, double a) {
  if (c <= 0.0 && b <= 0.0) return (c < 0.0 || b < 0.0 || a < 0.0) ? 0.0 : kNever;
  const double disc = b * b - 4.0 * a * c;
  if (disc < 0.0) {
    // Never reaching 0 again, except when inside by round-off and curving back in: then
    // the contact is at the top of the arc (relative velocity 0), never a tunnel.
    return (c < 0.0 && a < 0.0) ? -b / (2.0 * a) : kNever;
  }
  const double s = std::sqrt(disc);
  double tau;
  if (b < 0.0) {
    tau = 2.0 * c / (s - b);  // no cancellation for b < 0
  } else {
    if (a >= 0.0) return kNever;  // opening and not curving back
    tau = (b + s) / (-2.0 * a);
  }
  return tau < 0.0 ? 0.0 : tau;
}

// Pair of spheres with relative position dr and relative velocity dv (relative motion is
// linear: both feel the same gravity), diameter 1. b = dr.dv, dr2 = |dr|^2, dv2 = |dv|^2.
// Returns the time to contact, or kNever. Overlapping by round-off and approaching: 0.
inline double pair_contact(double b, double dr2, double dv2) {
  if (b >= 0.0) return kNever;
  const double c = dr2 - 1.0;
  if (c <= 0.0) return 0.0;
  const double disc = b * b - dv2 * c;
  if (disc < 0.0) return kNever;
  return c / (std::sqrt(disc) - b);
}

}  // namespace lf::granular
