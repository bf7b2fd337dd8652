#pragma once
// Adaptive reference solution of the deterministic problem (noise off) by SUNDIALS CVODE:
// variable-order BDF, Newton iterations with GMRES, preconditioned by the exact inverse
// of the stiff linear part (I - gamma lambda)^-1 applied in Fourier space. The state is
// w on the grid, the right-hand side the same discrete operator the fixed-step schemes
// integrate (lambda_m w^_m + masked N^), so the difference measures time-stepping error only.
#include <cstdint>
#include <vector>

#include "continuum/sh/grid.hpp"
#include "continuum/sh/model.hpp"

namespace lf::sh {

struct ReferenceOptions {
  double rtol = 1e-12;
  double atol = 1e-14;
  long max_steps = 50'000'000;
};

struct ReferenceStats {
  long steps = 0, rhs_evals = 0, lin_iters = 0;
};

// w(T) from w(0) = w0 (length grid.N).
std::vector<double> reference_solve(const Model& model, const Grid& grid, Dealias dealias,
                                    const std::vector<double>& w0, double T,
                                    const ReferenceOptions& o = {}, ReferenceStats* stats = nullptr);

}  // namespace lf::sh
