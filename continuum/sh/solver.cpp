#include "continuum/sh/solver.hpp"

#include <cmath>

#include <fmt/format.h>

#include "common/error.hpp"

namespace lf::sh {

Solver::Solver(const Model& model, const SolverOptions& o)
    : problem_(model, o.grid, o.dealias, o.planner),
      scheme_(make_scheme(o.scheme, problem_, o.dt)),
      noise_(*scheme_, problem_, Rng(o.seed, 0)),
      seed_(o.seed),
      w_(problem_.modes(), cplx(0.0)),
      check_every_(std::max(1, o.check_every)) {}

void Solver::set_state(const std::vector<double>& w) {
  if (w.size() != grid().N)
    throw InputError(fmt::format("initial state has {} points, grid.N = {}", w.size(), grid().N));
  problem_.spectral().forward(w.data(), w_.data());
  for (std::size_t m = 0; m < w_.size(); ++m) w_[m] *= problem_.mask()[m];
  w_.front() = w_.front().real();
  w_.back() = w_.back().real();
}

void Solver::set_random_state(double amplitude) {
  Rng init(seed_, 1);
  std::vector<double> w(grid().N);
  for (auto& v : w) v = amplitude * init.normal();
  set_state(w);
}

void Solver::step() {
  scheme_->step(w_.data());
  if (noise_.active()) noise_.apply(w_.data());
  ++steps_;
  if (steps_ % static_cast<std::uint64_t>(check_every_) == 0) check_finite();
}

void Solver::advance(std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) step();
}

void Solver::check_finite() const {
  // Parseval: mean of w^2 over the grid is sum over the full spectrum of |w^_m|^2; any NaN
  // or inf in w^ makes the sum non-finite. Four independent partial sums: one running sum
  // is a chain of dependent additions that cost as much as a quarter of an FFT at N = 512.
  const double* d = reinterpret_cast<const double*>(w_.data());
  const std::size_t n = 2 * w_.size();
  double p0 = 0.0, p1 = 0.0, p2 = 0.0, p3 = 0.0;
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) {
    p0 += d[i] * d[i];
    p1 += d[i + 1] * d[i + 1];
    p2 += d[i + 2] * d[i + 2];
    p3 += d[i + 3] * d[i + 3];
  }
  for (; i < n; ++i) p0 += d[i] * d[i];
  const double s = (p0 + p1) + (p2 + p3);
  if (std::isfinite(s) && s < 1e100) return;
  throw RunError(fmt::format(
      "blow-up: scheme {} with dt = {:.6g} gave a non-finite or huge state (mean w^2 = {:.3g}) "
      "at t = {:.6g} (step {}). {}",
      scheme_->name(), dt(), 2.0 * s, time(), steps_, scheme_->stability_note()));
}

void Solver::real_state(double* out) { problem_.spectral().backward(w_.data(), out); }

std::vector<double> Solver::real_state() {
  std::vector<double> w(grid().N);
  real_state(w.data());
  return w;
}

}  // namespace lf::sh
