#include "continuum/langevin/equation.hpp"

#include <cmath>

#include "common/error.hpp"

namespace lf::langevin {

const char* name(Model m) {
  switch (m) {
    case Model::Linear: return "linear";
    case Model::Cubic: return "cubic";
    case Model::Quintic: return "quintic";
  }
  return "?";
}

Model model_from_name(const std::string& s) {
  if (s == "linear") return Model::Linear;
  if (s == "cubic") return Model::Cubic;
  if (s == "quintic") return Model::Quintic;
  throw InputError("model '" + s + "' is not one of: cubic, quintic, linear");
}

stationary::Model to_stationary(Model m) {
  if (m == Model::Cubic) return stationary::Model::Cubic;
  if (m == Model::Quintic) return stationary::Model::Quintic;
  throw InputError("the linear model has no entry in the stationary library (it is Rayleigh)");
}

void Equation::validate() const {
  if (!(D > 0.0) || !std::isfinite(D))
    throw InputError("noise intensity D (--eta/--sigma) must be > 0, got " + std::to_string(D));
  if (!std::isfinite(eps) || std::fabs(eps) > 1e3)
    throw InputError("eps must be finite and within [-1000, 1000], got " + std::to_string(eps));
  if (model == Model::Linear && !(eps < 0.0))
    throw InputError("the linear model (no nonlinearity) is stationary only for eps < 0, got eps = " +
                     std::to_string(eps));
}

double Equation::mode() const {
  if (model == Model::Linear) return std::sqrt(D / (2.0 * std::fabs(eps)));
  return stationary::mode(to_stationary(model), eps, D);
}

double Equation::relaxation_time() const {
  const double r = mode();
  const int m = order();
  const double nl = (m == 0) ? 0.0 : (2 * m + 1) * std::pow(r, 2 * m);
  const double slope = eps - nl - D / (2.0 * r * r);  // f'(r*) < 0
  return 1.0 / std::fabs(slope);
}

}  // namespace lf::langevin
