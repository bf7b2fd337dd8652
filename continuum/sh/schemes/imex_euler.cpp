// Semi-implicit (IMEX) Euler: linear part backward, nonlinearity forward,
//   w^_{n+1} = (w^_n + dt N^(w^_n)) / (1 - z),  z = lambda dt.
// R(z) = 1/(1 - z): A-stable on the linear part, not exact; first order.
#include "continuum/sh/schemes/scheme.hpp"

namespace lf::sh {
namespace {

class ImexEuler final : public Scheme {
 public:
  ImexEuler(Semilinear& p, double dt) : Scheme(p, dt), inv_(p.modes()), n_(p.modes()) {
    for (std::size_t i = 0; i < p.modes(); ++i) inv_[i] = 1.0 / (1.0 - p.lambda()[i] * dt);
  }
  const char* name() const override { return "imex_euler"; }
  int order() const override { return 1; }
  double amplification_minus_one(double z) const override { return z / (1.0 - z); }
  void step(cplx* w) override {
    p_.nonlinear(w, n_.data());
    const std::size_t m = n_.size();
    for (std::size_t i = 0; i < m; ++i) w[i] = inv_[i] * (w[i] + dt_ * n_[i]);
  }

 private:
  std::vector<double> inv_;
  std::vector<cplx> n_;
};

}  // namespace

std::unique_ptr<Scheme> make_imex_euler(Semilinear& p, double dt) {
  return std::make_unique<ImexEuler>(p, dt);
}

}  // namespace lf::sh
