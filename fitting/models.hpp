#pragma once
// The fitted curves: <A_c>(eps) = most probable |a| of the stationary density of the cubic
// (paper eq. a_max, D = eta) or quintic (eq. a_max5, D = sigma) amplitude equation, taken
// from stationary::mode(), which is valid for every eps (the paper's quintic closed form
// breaks down for eps > (27/16)^(1/3) sigma^(2/3)).
//
// Parameters, as the least-squares solver sees them: p[0] = log D (so D stays > 0), then
// omega_c when the data is in omega and omega_c is fitted (with omega data and a given
// omega_c, eps = (omega - omega_c)/omega_c, paper sec. ConvectionIntensity), then log s
// when the amplitude scale is free: the normal form's a is s A_c, so the curve for A_c is
// mode(eps, D) / s. The paper's convention is s = 1 (its eq. a_max is <A_c>_t itself).
#include <cmath>
#include <string>

#include "continuum/stationary/stationary.hpp"
#include "fitting/amplitude_data.hpp"

namespace lf::fitting {

using stationary::Model;

// "eta" for the cubic model, "sigma" for the quintic (the paper's names for D).
const char* noise_name(Model m);

struct ModeCurve {
  Model model = Model::Cubic;
  Abscissa abscissa = Abscissa::Eps;
  bool free_omega_c = false;  // only with Abscissa::Omega
  double omega_c = 0;         // used when the abscissa is omega and omega_c is not fitted
  bool free_scale = false;    // a = s A_c with s fitted

  int n_params() const { return 1 + (free_omega_c ? 1 : 0) + (free_scale ? 1 : 0); }
  int scale_index() const { return free_omega_c ? 2 : 1; }  // of log s, when free_scale
  double scale(const double* p) const { return free_scale ? std::exp(p[scale_index()]) : 1.0; }
  double eps(double x, const double* p) const;
  double value(double x, const double* p) const;
  // d value / d p[j], j < n_params().
  void gradient(double x, const double* p, double* g) const;
};

}  // namespace lf::fitting
