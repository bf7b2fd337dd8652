// Exponential Euler (ETD1): w^_{n+1} = e^z w^_n + dt phi1(z) N^(w^_n), z = lambda dt.
// Exact on the linear part for any dt; first order in the nonlinearity.
// Fused like ETDRK4: w^ goes straight into the transform buffer and the mask and 1/N of
// the unscaled transform are folded into dt phi1(z), so a step is one copy and one pass.
#include <cmath>
#include <cstring>

#include "continuum/sh/phi.hpp"
#include "continuum/sh/schemes/scheme.hpp"

namespace lf::sh {
namespace {

class Etd1 final : public Scheme {
 public:
  // Coefficients per real component (re, im): flat double loops vectorise.
  Etd1(Semilinear& p, double dt) : Scheme(p, dt), e_(2 * p.modes()), f_(2 * p.modes()) {
    for (std::size_t j = 0; j < e_.size(); ++j) {
      const double z = p.lambda()[j / 2] * dt;
      e_[j] = std::exp(z);
      f_[j] = p.mask_over_n()[j / 2] * dt * phi1(z);
    }
  }
  const char* name() const override { return "etd1"; }
  int order() const override { return 1; }
  double amplification_minus_one(double z) const override { return std::expm1(z); }
  void step(cplx* w) override {
    const std::size_t n = e_.size();
    double* s = reinterpret_cast<double*>(p_.stage());
    std::memcpy(s, w, sizeof(double) * n);
    p_.nonlinear_stage();  // s = N(w), unscaled and unmasked: see f_
    update(n, e_.data(), f_.data(), s, reinterpret_cast<double*>(w));
  }

 private:
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
  __attribute__((target_clones("avx2", "default")))  // same bits (no FMA), 2x wider
#endif
  static void update(std::size_t n, const double* __restrict e, const double* __restrict f,
                     const double* __restrict s, double* __restrict w) {
    for (std::size_t j = 0; j < n; ++j) w[j] = e[j] * w[j] + f[j] * s[j];
  }
  std::vector<double> e_, f_;
};

}  // namespace

std::unique_ptr<Scheme> make_etd1(Semilinear& p, double dt) { return std::make_unique<Etd1>(p, dt); }

}  // namespace lf::sh
