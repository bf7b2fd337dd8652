#pragma once
// Small helpers shared by the SH tests (no physics here).
#include <cmath>
#include <numbers>
#include <vector>

#include "continuum/sh/solver.hpp"

namespace lf::sh::test {

inline SolverOptions options(double L, std::size_t N, const std::string& scheme, double dt,
                             std::uint64_t seed = 7) {
  SolverOptions o;
  o.grid.L = L;
  o.grid.N = N;
  o.scheme = scheme;
  o.dt = dt;
  o.seed = seed;
  o.planner = Planner::Estimate;
  o.check_every = 1;
  return o;
}

inline std::size_t steps_for(double T, double dt) {
  return static_cast<std::size_t>(std::llround(T / dt));
}

}  // namespace lf::sh::test
