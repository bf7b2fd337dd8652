// ETDRK4 of Cox & Matthews (J. Comput. Phys. 176, 430 (2002)) in the form of Kassam &
// Trefethen (2005), with the phi-function weights from continuum/sh/phi.hpp:
//   a = E2 u + Q N(u),  b = E2 u + Q N(a),  c = E2 a + Q (2 N(b) - N(u)),
//   u+ = E u + f1 N(u) + 2 f2 (N(a) + N(b)) + f3 N(c).
// Exact on the linear part; fourth order.
//
// The step is fused for speed (it is FFT-bound only once the passes over the spectrum are
// few): each stage vector is written straight into the transform buffer
// (Semilinear::stage()), the dealiasing mask and the 1/N of the unscaled transform are
// folded into Q, f1, f2, f3, and u+ is accumulated in place as soon as each N(.) is known,
// so a step makes one copy and four passes over the spectrum besides its eight FFTs.
#include <cmath>
#include <cstring>

#include "continuum/sh/phi.hpp"
#include "continuum/sh/schemes/scheme.hpp"

namespace lf::sh {
namespace {

// The stage loops are streams of multiplies and adds over a few arrays: with AVX2 they do
// twice as much per instruction. The clone is picked at load time; AVX2 alone (no FMA)
// rounds exactly as SSE2 does, so the results are the same bits on every x86-64.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define LF_SH_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define LF_SH_CLONES
#endif

class Etdrk4 final : public Scheme {
 public:
  Etdrk4(Semilinear& p, double dt) : Scheme(p, dt) {
    const std::size_t m = p.modes();
    // Coefficients per real component (each twice: re, im), so every loop below is a flat
    // loop over doubles that the compiler vectorises (on std::complex it spills to memory).
    for (auto* v : {&e_, &e2_, &q_, &f1_, &f2_, &f3_, &nu_, &a_}) v->resize(2 * m);
    const double* mk = p.mask_over_n().data();
    for (std::size_t i = 0; i < m; ++i) {
      const Etdrk4Weights w = etdrk4_weights(p.lambda()[i] * dt);
      for (std::size_t r = 2 * i; r < 2 * i + 2; ++r) {
        e_[r] = w.e;
        e2_[r] = w.e2;
        q_[r] = mk[i] * dt * w.q;
        f1_[r] = mk[i] * dt * w.f1;
        f2_[r] = mk[i] * 2.0 * dt * w.f2;  // the factor 2 of the middle stages, folded in
        f3_[r] = mk[i] * dt * w.f3;
      }
    }
  }
  const char* name() const override { return "etdrk4"; }
  int order() const override { return 4; }
  double amplification_minus_one(double z) const override { return std::expm1(z); }
  void step(cplx* uc) override {
    const std::size_t n = e_.size();  // 2 x modes
    double* u = reinterpret_cast<double*>(uc);
    double* s = reinterpret_cast<double*>(p_.stage());  // N(.) arrives unscaled, unmasked
    std::memcpy(s, u, sizeof(double) * n);
    p_.nonlinear_stage();  // s = N(u)
    stage_a(n, e2_.data(), q_.data(), u, s, nu_.data(), a_.data());
    p_.nonlinear_stage();  // s = N(a)
    stage_b(n, e_.data(), e2_.data(), q_.data(), f1_.data(), f2_.data(), nu_.data(), u, s);
    p_.nonlinear_stage();  // s = N(b)
    stage_c(n, e2_.data(), q_.data(), f2_.data(), nu_.data(), a_.data(), u, s);
    p_.nonlinear_stage();  // s = N(c)
    stage_d(n, f3_.data(), s, u);
  }

 private:
  // The stage loops, with restrict-qualified arguments so that they vectorise.
  // a = E2 u + Q N(u) into s (the next transform's input) and a; N(u) kept in nu.
  LF_SH_CLONES static void stage_a(std::size_t n, const double* __restrict e2, const double* __restrict q,
                      const double* __restrict u, double* __restrict s, double* __restrict nu,
                      double* __restrict a) {
    for (std::size_t j = 0; j < n; ++j) {
      const double nj = s[j];
      const double aj = e2[j] * u[j] + q[j] * nj;
      nu[j] = nj;
      a[j] = aj;
      s[j] = aj;
    }
  }
  // b = E2 u + Q N(a) into s; u <- E u + f1 N(u) + 2 f2 N(a), the update so far.
  LF_SH_CLONES static void stage_b(std::size_t n, const double* __restrict e, const double* __restrict e2,
                      const double* __restrict q, const double* __restrict f1,
                      const double* __restrict f2, const double* __restrict nu,
                      double* __restrict u, double* __restrict s) {
    for (std::size_t j = 0; j < n; ++j) {
      const double nj = s[j], uj = u[j];
      s[j] = e2[j] * uj + q[j] * nj;
      u[j] = e[j] * uj + f1[j] * nu[j] + f2[j] * nj;
    }
  }
  // u += f3 N(c): the step is done.
  LF_SH_CLONES static void stage_d(std::size_t n, const double* __restrict f3,
                                   const double* __restrict s, double* __restrict u) {
    for (std::size_t j = 0; j < n; ++j) u[j] += f3[j] * s[j];
  }
  // c = E2 a + Q (2 N(b) - N(u)) into s; u += 2 f2 N(b).
  LF_SH_CLONES static void stage_c(std::size_t n, const double* __restrict e2, const double* __restrict q,
                      const double* __restrict f2, const double* __restrict nu,
                      const double* __restrict a, double* __restrict u, double* __restrict s) {
    for (std::size_t j = 0; j < n; ++j) {
      const double nj = s[j];
      s[j] = e2[j] * a[j] + q[j] * (2.0 * nj - nu[j]);
      u[j] += f2[j] * nj;
    }
  }

  std::vector<double> e_, e2_, q_, f1_, f2_, f3_;  // per real component: see the constructor
  std::vector<double> nu_, a_;                     // N(u) and the stage a, as doubles
};

}  // namespace

std::unique_ptr<Scheme> make_etdrk4(Semilinear& p, double dt) {
  return std::make_unique<Etdrk4>(p, dt);
}

}  // namespace lf::sh
