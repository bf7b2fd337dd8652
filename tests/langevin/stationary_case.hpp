#pragma once
// Shared by the fast and the long suites: one ensemble run sized from the model's own
// relaxation time, and its L1 distance from the exact P_s of the stationary library.
#include <cmath>

#include "continuum/langevin/ensemble.hpp"
#include "continuum/langevin/reference.hpp"
#include "continuum/langevin/statistics.hpp"

namespace lf::langevin::testing {

struct CaseResult {
  double l1, floor, mode_kde, mode_exact, mean_abs, mean_exact;
  EnsembleResult run;
};

// dt_over_tau: step as a fraction of the radial relaxation time tau; samples are taken
// every tau (nearly independent) after 5 tau of burn-in from the exact mode.
inline CaseResult stationary_case(Model m, double eps, double D, Scheme s, double dt_over_tau,
                                  std::uint64_t M, int samples_per, int bins = 40,
                                  std::uint64_t seed = 99) {
  EnsembleConfig c;
  c.eq = {m, eps, D};
  const double tau = c.eq.relaxation_time();
  c.scheme = s;
  c.dt = dt_over_tau * tau;
  c.t_sample = c.dt * std::max(1.0, std::round(1.0 / dt_over_tau));
  c.t_burn = 5 * tau;
  c.t_end = c.t_burn + samples_per * c.t_sample + 0.5 * c.dt;
  c.realisations = M;
  c.seed = seed;
  c.bins = bins;
  c.init = Init::Mode;
  CaseResult out{};
  out.run = run_ensemble(c);
  const RadialReference ref(c.eq);
  const auto& r = out.run;
  out.l1 = l1_to_exact(r.counts, r.below, r.above, r.edges, ref);
  out.floor = l1_noise_floor(r.edges, ref, double(r.samples));
  out.mode_kde = kde_mode(r.fine_counts, r.edges.front(), r.edges.back());
  out.mode_exact = ref.mode();
  out.mean_abs = r.mean_abs;
  out.mean_exact = ref.mean();
  return out;
}

}  // namespace lf::langevin::testing
