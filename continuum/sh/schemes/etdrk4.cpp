// ETDRK4 of Cox & Matthews (J. Comput. Phys. 176, 430 (2002)) in the form of Kassam &
// Trefethen (2005), with the phi-function weights from continuum/sh/phi.hpp:
//   a = E2 u + Q N(u),  b = E2 u + Q N(a),  c = E2 a + Q (2 N(b) - N(u)),
//   u+ = E u + f1 N(u) + 2 f2 (N(a) + N(b)) + f3 N(c).
// Exact on the linear part; fourth order.
#include "continuum/sh/phi.hpp"
#include "continuum/sh/schemes/scheme.hpp"

#include <cmath>

namespace lf::sh {
namespace {

class Etdrk4 final : public Scheme {
 public:
  Etdrk4(Semilinear& p, double dt) : Scheme(p, dt) {
    const std::size_t m = p.modes();
    for (auto* v : {&e_, &e2_, &q_, &f1_, &f2_, &f3_}) v->resize(m);
    for (auto* v : {&nu_, &na_, &nb_, &nc_, &a_, &b_}) v->resize(m);
    for (std::size_t i = 0; i < m; ++i) {
      const Etdrk4Weights w = etdrk4_weights(p.lambda()[i] * dt);
      e_[i] = w.e;
      e2_[i] = w.e2;
      q_[i] = dt * w.q;
      f1_[i] = dt * w.f1;
      f2_[i] = 2.0 * dt * w.f2;  // the factor 2 of the middle stages, folded in
      f3_[i] = dt * w.f3;
    }
  }
  const char* name() const override { return "etdrk4"; }
  int order() const override { return 4; }
  double amplification_minus_one(double z) const override { return std::expm1(z); }
  void step(cplx* u) override {
    const std::size_t m = e_.size();
    p_.nonlinear(u, nu_.data());
    for (std::size_t i = 0; i < m; ++i) a_[i] = e2_[i] * u[i] + q_[i] * nu_[i];
    p_.nonlinear(a_.data(), na_.data());
    for (std::size_t i = 0; i < m; ++i) b_[i] = e2_[i] * u[i] + q_[i] * na_[i];
    p_.nonlinear(b_.data(), nb_.data());
    // c overwrites a (a is not needed after this line)
    for (std::size_t i = 0; i < m; ++i) a_[i] = e2_[i] * a_[i] + q_[i] * (2.0 * nb_[i] - nu_[i]);
    p_.nonlinear(a_.data(), nc_.data());
    for (std::size_t i = 0; i < m; ++i)
      u[i] = e_[i] * u[i] + f1_[i] * nu_[i] + f2_[i] * (na_[i] + nb_[i]) + f3_[i] * nc_[i];
  }

 private:
  std::vector<double> e_, e2_, q_, f1_, f2_, f3_;
  std::vector<cplx> nu_, na_, nb_, nc_, a_, b_;
};

}  // namespace

std::unique_ptr<Scheme> make_etdrk4(Semilinear& p, double dt) {
  return std::make_unique<Etdrk4>(p, dt);
}

}  // namespace lf::sh
