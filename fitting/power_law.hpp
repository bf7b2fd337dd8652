#pragma once
// Power law y = c |eps|^(-xi) fitted as a straight line in log-log (GSL gsl_fit_wlinear):
// log y = log c - xi log|eps|, weighted by 1/(y_err/y)^2 when errors are given. Used for the
// correlation time, omega tau_v ~ |eps|^(-xi) below onset (paper, sec. ConvectionTransient,
// xi = 0.59 +- 0.02 narrow, 0.60 +- 0.02 wide).
#include <vector>

namespace lf::fitting {

struct PowerLaw {
  double xi = 0, xi_err = 0;
  double c = 0;  // prefactor
  std::size_t n = 0;
  double chi2 = 0;
  double operator()(double eps) const;
};

// Points with a non-finite or non-positive y, eps == 0, or non-finite/positive error are
// skipped; y_err may be empty (unweighted, error scaled by the scatter). Throws InputError
// when fewer than 3 points remain.
PowerLaw fit_power_law(const std::vector<double>& eps, const std::vector<double>& y,
                       const std::vector<double>& y_err);

}  // namespace lf::fitting
