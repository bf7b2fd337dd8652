#pragma once
// One stochastic Swift-Hohenberg run on a grid: the problem (plans, tables), a scheme,
// the noise and the state w^, advanced step by step. Construction does all the planning
// and table building; step() allocates nothing.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "common/rng.hpp"
#include "continuum/sh/model.hpp"
#include "continuum/sh/noise.hpp"
#include "continuum/sh/schemes/scheme.hpp"
#include "continuum/sh/semilinear.hpp"

namespace lf::sh {

struct SolverOptions {
  Grid grid;
  Dealias dealias = Dealias::None;
  Planner planner = Planner::Measure;
  std::string scheme = "etdrk4";
  double dt = 0.1;
  std::uint64_t seed = 1;
  int check_every = 1;  // blow-up check stride (steps); O(N/2) per check, cheap next to the FFTs
};

class Solver {
 public:
  Solver(const Model& model, const SolverOptions& o);

  // Initial data in real space (length N), masked like the nonlinear term.
  void set_state(const std::vector<double>& w);
  // Gaussian random data, iid per grid point with standard deviation `amplitude`,
  // from stream 1 of the seed (the noise uses stream 0).
  void set_random_state(double amplitude);

  // One step: deterministic scheme step, then the noise. Throws RunError on blow-up.
  void step();
  void advance(std::size_t steps);

  double time() const { return static_cast<double>(steps_) * dt(); }
  std::uint64_t steps() const { return steps_; }
  double dt() const { return scheme_->dt(); }
  const Scheme& scheme() const { return *scheme_; }
  Semilinear& problem() { return problem_; }
  const Grid& grid() const { return problem_.grid(); }
  const std::vector<cplx>& spectrum() const { return w_; }
  std::vector<cplx>& spectrum() { return w_; }
  // Real-space state into out (length N); uses the transform buffers.
  void real_state(double* out);
  std::vector<double> real_state();

 private:
  void check_finite() const;
  Semilinear problem_;
  std::unique_ptr<Scheme> scheme_;
  Noise noise_;
  std::uint64_t seed_;
  std::vector<cplx> w_;
  std::uint64_t steps_ = 0;
  int check_every_;
};

}  // namespace lf::sh
