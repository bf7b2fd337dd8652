#include "fitting/models.hpp"

#include <cmath>

namespace lf::fitting {

const char* noise_name(Model m) { return m == Model::Cubic ? "eta" : "sigma"; }

double ModeCurve::eps(double x, const double* p) const {
  if (abscissa == Abscissa::Eps) return x;
  const double wc = free_omega_c ? p[1] : omega_c;
  return (x - wc) / wc;
}

double ModeCurve::value(double x, const double* p) const {
  return stationary::mode(model, eps(x, p), std::exp(p[0])) / scale(p);
}

void ModeCurve::gradient(double x, const double* p, double* g) const {
  const double D = std::exp(p[0]);
  const auto mg = stationary::mode_gradient(model, eps(x, p), D);
  const double inv_s = 1.0 / scale(p);
  g[0] = mg.d_D * D * inv_s;  // chain rule for p[0] = log D
  if (free_omega_c) {
    const double wc = p[1];
    g[1] = mg.d_eps * (-x / (wc * wc)) * inv_s;  // d eps / d omega_c = -omega / omega_c^2
  }
  if (free_scale) g[scale_index()] = -value(x, p);  // d (mode / s) / d log s
}

}  // namespace lf::fitting
