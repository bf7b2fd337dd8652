// The textbook baseline: classical explicit RK4 on the whole right-hand side
// lambda w^ + N^(w^). R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24, stable on the negative real
// axis for z >= -2.785293563405282 (the real root of |R| = 1), so dt < 2.785 / max|lambda|.
#include "continuum/sh/schemes/scheme.hpp"

#include <fmt/format.h>

namespace lf::sh {
namespace {

constexpr double kRk4RealStability = 2.785293563405282;

class Rk4 final : public Scheme {
 public:
  Rk4(Semilinear& p, double dt) : Scheme(p, dt) {
    for (auto* v : {&k_, &acc_, &t_}) v->resize(p.modes());
  }
  const char* name() const override { return "rk4"; }
  int order() const override { return 4; }
  double amplification_minus_one(double z) const override {
    return z * (1.0 + z * (0.5 + z * (1.0 / 6.0 + z / 24.0)));
  }
  double stable_dt() const override { return kRk4RealStability / p_.max_abs_lambda(); }
  std::string stability_note() const override {
    return fmt::format("explicit RK4 is stable for dt < 2.785/max|lambda(k)| = {:.6g} "
                       "(max|lambda| = {:.6g})",
                       stable_dt(), p_.max_abs_lambda());
  }
  void step(cplx* u) override {
    const std::size_t m = k_.size();
    const double h = dt_, h2 = 0.5 * dt_, h6 = dt_ / 6.0;
    p_.rhs(u, k_.data());  // k1
    for (std::size_t i = 0; i < m; ++i) {
      acc_[i] = k_[i];
      t_[i] = u[i] + h2 * k_[i];
    }
    p_.rhs(t_.data(), k_.data());  // k2
    for (std::size_t i = 0; i < m; ++i) {
      acc_[i] += 2.0 * k_[i];
      t_[i] = u[i] + h2 * k_[i];
    }
    p_.rhs(t_.data(), k_.data());  // k3
    for (std::size_t i = 0; i < m; ++i) {
      acc_[i] += 2.0 * k_[i];
      t_[i] = u[i] + h * k_[i];
    }
    p_.rhs(t_.data(), k_.data());  // k4
    for (std::size_t i = 0; i < m; ++i) u[i] += h6 * (acc_[i] + k_[i]);
  }

 private:
  std::vector<cplx> k_, acc_, t_;
};

}  // namespace

std::unique_ptr<Scheme> make_rk4(Semilinear& p, double dt) { return std::make_unique<Rk4>(p, dt); }

}  // namespace lf::sh
