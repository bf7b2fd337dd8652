// Exponential Euler (ETD1): w^_{n+1} = e^z w^_n + dt phi1(z) N^(w^_n), z = lambda dt.
// Exact on the linear part for any dt; first order in the nonlinearity.
#include <cmath>

#include "continuum/sh/phi.hpp"
#include "continuum/sh/schemes/scheme.hpp"

namespace lf::sh {
namespace {

class Etd1 final : public Scheme {
 public:
  Etd1(Semilinear& p, double dt) : Scheme(p, dt), e_(p.modes()), f_(p.modes()), n_(p.modes()) {
    for (std::size_t i = 0; i < p.modes(); ++i) {
      const double z = p.lambda()[i] * dt;
      e_[i] = std::exp(z);
      f_[i] = dt * phi1(z);
    }
  }
  const char* name() const override { return "etd1"; }
  int order() const override { return 1; }
  double amplification_minus_one(double z) const override { return std::expm1(z); }
  void step(cplx* w) override {
    p_.nonlinear(w, n_.data());
    const std::size_t m = n_.size();
    for (std::size_t i = 0; i < m; ++i) w[i] = e_[i] * w[i] + f_[i] * n_[i];
  }

 private:
  std::vector<double> e_, f_;
  std::vector<cplx> n_;
};

}  // namespace

std::unique_ptr<Scheme> make_etd1(Semilinear& p, double dt) { return std::make_unique<Etd1>(p, dt); }

}  // namespace lf::sh
