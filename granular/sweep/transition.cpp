#include "granular/sweep/transition.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <gsl/gsl_fit.h>

namespace lf::granular::sweep {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
struct Line {
  double c0 = 0, c1 = 0, sse = 0;
};
Line fit(std::span<const double> x, std::span<const double> y) {
  Line l;
  double cov00, cov01, cov11;
  gsl_fit_linear(x.data(), 1, y.data(), 1, x.size(), &l.c0, &l.c1, &cov00, &cov01, &cov11, &l.sse);
  return l;
}
double cross(const Line& a, const Line& b) {
  return a.c1 == b.c1 ? kNaN : (b.c0 - a.c0) / (a.c1 - b.c1);
}
}  // namespace

Transition estimate_transition(std::span<const double> omega, std::span<const double> C, double A) {
  Transition t{kNaN, kNaN, kNaN, kNaN, kNaN};
  const std::size_t n = std::min(omega.size(), C.size());
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double d0 = C[i] - A * omega[i], d1 = C[i + 1] - A * omega[i + 1];
    if (std::isfinite(d0) && std::isfinite(d1) && d0 < 0 && d1 >= 0) {
      t.omega_c = omega[i] + (omega[i + 1] - omega[i]) * (-d0) / (d1 - d0);
      break;
    }
  }
  if (n < 4) return t;
  // Only a real transition counts: a steep middle line between two flatter branches,
  // crossing them in order inside the swept range. Of the splits that describe one, the
  // one with the least total squared residual wins (the unconstrained best can be a split
  // that a single off-branch point, e.g. another roll state, bends out of order).
  double best = std::numeric_limits<double>::infinity();
  double w1 = kNaN, w2 = kNaN;
  std::size_t best_i = 0, best_j = 0;
  for (std::size_t i = 2; i + 4 <= n; ++i)      // group 1: [0, i)
    for (std::size_t j = i + 2; j + 2 <= n; ++j) {  // group 2: [i, j), group 3: [j, n)
      const Line a = fit(omega.subspan(0, i), C.subspan(0, i));
      const Line b = fit(omega.subspan(i, j - i), C.subspan(i, j - i));
      const Line c = fit(omega.subspan(j, n - j), C.subspan(j, n - j));
      const double s = a.sse + b.sse + c.sse;
      if (!(s < best)) continue;
      const double x1 = cross(a, b), x2 = cross(b, c);
      if (!(b.c1 > a.c1 && b.c1 > c.c1 && x1 < x2 && x1 >= omega[0] && x2 <= omega[n - 1])) continue;
      best = s;
      w1 = x1;
      w2 = x2;
      best_i = i;
      best_j = j;
    }
  // two states on either side of a two-point middle group: a step all the same
  auto separates = [&](std::size_t k) {  // points [0, k] vs [k + 1, n)
    const double below = *std::max_element(C.begin(), C.begin() + k + 1);
    const double above = *std::min_element(C.begin() + k + 1, C.begin() + n);
    return below > 0 && above >= 2 * below;
  };
  if (std::isfinite(best) && best_j - best_i == 2 && separates(best_i)) t.step = true;
  if (!std::isfinite(best)) {
    // the step fall-back (transition.hpp): outer lines through [0, k] and [k + 1, n), the
    // transient through points k and k + 1; the steepest step that describes a transition
    double steepest = -std::numeric_limits<double>::infinity();
    for (std::size_t k = 1; k + 2 < n; ++k) {
      // two states, as in state_band: every point below the step a factor 2 under every
      // point above it (without this any two adjacent points of a noisy line would do)
      if (!separates(k)) continue;
      const Line a = fit(omega.subspan(0, k + 1), C.subspan(0, k + 1));
      const Line b = fit(omega.subspan(k, 2), C.subspan(k, 2));
      const Line c = fit(omega.subspan(k + 1, n - k - 1), C.subspan(k + 1, n - k - 1));
      const double x1 = cross(a, b), x2 = cross(b, c);
      if (!(b.c1 > a.c1 && b.c1 > c.c1 && x1 < x2 && x1 >= omega[0] && x2 <= omega[n - 1])) continue;
      if (!(b.c1 > steepest)) continue;
      steepest = b.c1;
      w1 = x1;
      w2 = x2;
    }
    if (!std::isfinite(steepest)) return t;
    t.step = true;
  }
  t.omega_1 = w1;
  t.omega_2 = w2;
  t.delta_omega = t.omega_2 - t.omega_1;
  t.omega_c_lines = 0.5 * (t.omega_1 + t.omega_2);
  return t;
}

StateBand state_band(std::span<const double> omega, std::span<const double> C) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  StateBand b{false, kNaN, kNaN, kNaN};
  std::vector<std::pair<double, double>> runs;  // (C, omega) of the runs with C > 0
  for (std::size_t i = 0; i < omega.size() && i < C.size(); ++i)
    if (std::isfinite(C[i]) && C[i] > 0 && std::isfinite(omega[i])) runs.emplace_back(C[i], omega[i]);
  if (runs.size() < 2) return b;
  std::sort(runs.begin(), runs.end());
  // Otsu's split of ln(value): the cut that maximises the between-cluster variance
  // n1 n2 (m2 - m1)^2, so that a run caught part-way (it switched during the run) goes to
  // the nearer cluster instead of hiding the gap between them
  const std::size_t n = runs.size();
  std::vector<double> cum(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i) cum[i + 1] = cum[i] + std::log(runs[i].first);
  std::size_t cut = 0;  // the upper state starts at runs[cut]
  double best = -1, sep = 0;
  for (std::size_t i = 1; i < n; ++i) {
    const double n1 = static_cast<double>(i), n2 = static_cast<double>(n - i);
    const double m1 = cum[i] / n1, m2 = (cum[n] - cum[i]) / n2;
    const double v = n1 * n2 * (m2 - m1) * (m2 - m1);
    if (v > best) best = v, cut = i, sep = m2 - m1;
  }
  if (!(sep >= std::log(2.0))) return b;
  b.two_states = true;
  b.split = std::sqrt(runs[cut - 1].first * runs[cut].first);
  b.lo = runs[cut].second;
  b.hi = runs[0].second;
  for (std::size_t i = cut; i < runs.size(); ++i) b.lo = std::min(b.lo, runs[i].second);
  for (std::size_t i = 0; i < cut; ++i) b.hi = std::max(b.hi, runs[i].second);
  return b;
}

const char* state_order_parameter(std::string_view boundary, std::string_view states_by) {
  if (states_by == "C_star") return "C_star";
  if (states_by == "S_m") return "S_m";
  return boundary == "pbc" ? "S_m" : "C_star";
}

}  // namespace lf::granular::sweep
