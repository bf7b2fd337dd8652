#pragma once
// Bootstrap of a mode fit: B synthetic data sets around the fitted curve f_i, each refitted
// from the best fit. Weighted data (A_err known): parametric, A*_i = f_i + A_err_i N(0,1),
// which tests exactly the linearisation behind the Jacobian errors. Unweighted data:
// residual bootstrap, A*_i = f_i + r*_i with r* drawn with replacement from the residuals
// A_i - f_i, inflated by sqrt(n/dof) for the degrees of freedom the fit used up. The standard deviation of
// the refitted D (and omega_c) is an error estimate independent of the Jacobian
// linearisation, to cross-check it. Seeded: the same seed gives the same numbers.
#include <cstdint>

#include "fitting/least_squares.hpp"

namespace lf::fitting {

// Fills fit.bootstrap_samples, D_err_bootstrap and omega_c_err_bootstrap. Refits that do
// not converge are dropped (and counted out of bootstrap_samples); fewer than half
// converging leaves the bootstrap errors at -1.
void bootstrap(const AmplitudeData& d, const FitOptions& o, ModeFit& fit, int B,
               std::uint64_t seed);

}  // namespace lf::fitting
