#pragma once
// Weighted nonlinear least squares of <A_c>(eps) to the mode of a stationary density
// (GSL multifit_nlinear, Levenberg-Marquardt trust region). Standard errors come from the
// Jacobian at the minimum, cov = (J^T W J)^-1; when the data carries no A_err the fit is
// unweighted and cov is scaled by chi2/dof (the error scale estimated from the scatter).
#include <optional>
#include <vector>

#include "fitting/amplitude_data.hpp"
#include "fitting/models.hpp"

namespace lf::fitting {

struct FitOptions {
  bool free_omega_c = false;  // data in omega, omega_c a parameter
  double omega_c = 0;         // data in omega, omega_c given (> 0)
  bool free_scale = false;    // fit the amplitude scale s of a = s A_c too (models.hpp)
  // Start here instead of the grid search (the bootstrap restarts from the best fit).
  std::optional<double> D_start, omega_c_start, scale_start;
  int max_iter = 500;
};

struct ModeFit {
  Model model = Model::Cubic;
  ModeCurve curve;
  std::vector<double> p;                 // log D [, omega_c] [, log s]
  std::vector<std::vector<double>> cov;  // covariance of p
  double D = 0, D_err = 0;               // D_err = D * se(log D) (delta method)
  bool has_omega_c = false;
  double omega_c = 0, omega_c_err = 0;
  bool has_scale = false;
  double scale = 1, scale_err = 0;  // s of a = s A_c (1, exactly, in the paper's convention)
  double chi2 = 0;  // sum of squared weighted residuals (RSS when unweighted)
  std::size_t n = 0;
  int dof = 0;
  double aic = 0, bic = 0;
  bool weighted = false;
  int iterations = 0;
  std::vector<double> fitted;  // the curve at the data points
  // Filled by bootstrap(): standard deviations of the refitted parameters.
  int bootstrap_samples = 0;
  double D_err_bootstrap = -1, omega_c_err_bootstrap = -1;

  double value_at_eps(double eps) const;  // the fitted curve at any eps
};

// Throws InputError for fewer than n_params + 1 points and when the fit does not converge
// or its parameters are not determined by the data (singular Jacobian).
ModeFit fit_mode(const AmplitudeData& d, Model m, const FitOptions& o);

}  // namespace lf::fitting
