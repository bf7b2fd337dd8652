#include "continuum/sh/semilinear.hpp"

#include <cmath>
#include <cstring>

namespace lf::sh {

Semilinear::Semilinear(const Model& model, const Grid& grid, Dealias dealias, Planner planner)
    : model_(model), grid_(grid), dealias_(dealias), spectral_(grid.N, planner) {
  const std::size_t m = grid.modes();
  lambda_.resize(m);
  mask_.resize(m);
  for (std::size_t i = 0; i < m; ++i) {
    lambda_[i] = model.linear(grid.k(i));
    mask_[i] = grid.kept(i, dealias) ? 1.0 : 0.0;
    mask_over_n_.push_back(mask_[i] / static_cast<double>(grid.N));
    max_abs_lambda_ = std::max(max_abs_lambda_, std::abs(lambda_[i]));
  }
}

void Semilinear::nonlinear(const cplx* in, cplx* out) {
  const std::size_t m = modes();
  cplx* s = spectral_.spec();
  std::memcpy(static_cast<void*>(s), in, sizeof(cplx) * m);
  nonlinear_stage();  // the 1/N is folded into the mask
  const double* mk = mask_over_n_.data();
  for (std::size_t i = 0; i < m; ++i) out[i] = mk[i] * s[i];
}

void Semilinear::nonlinear_stage() {
  spectral_.backward();
  model_.nonlinear(spectral_.real(), spectral_.real(), grid_.N);
  spectral_.forward_unscaled();
}

void Semilinear::rhs(const cplx* in, cplx* out) {
  nonlinear(in, out);
  const double* l = lambda_.data();
  const std::size_t m = modes();
  for (std::size_t i = 0; i < m; ++i) out[i] += l[i] * in[i];
}

}  // namespace lf::sh
