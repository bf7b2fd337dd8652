#pragma once
// The equation, apart from any integrator: a semilinear stochastic PDE
//   d_t w = lambda(-i d_x) w + N(w) + sqrt(eta') zeta(x, t)
// with a diagonal (Fourier) linear operator lambda(k), a local nonlinearity N(w)
// evaluated in real space, and additive space-time white noise of intensity eta'.
// Schemes (continuum/sh/schemes/) see only this interface.
#include <cstddef>
#include <string>

namespace lf::sh {

// out[j] = c w[j]^3 (in place allowed): the cubic term, out of line so that it can be
// compiled for AVX2 as well (chosen at load time; the same bits, no FMA).
void cube_times(const double* w, double* out, std::size_t n, double c);

class Model {
 public:
  virtual ~Model() = default;
  virtual std::string name() const = 0;
  // Linear growth rate of the Fourier mode of wavenumber k.
  virtual double linear(double k) const = 0;
  // out[j] = N(w[j]) (in place allowed).
  virtual void nonlinear(const double* w, double* out, std::size_t n) const = 0;
  // eta': <zeta(x,t) zeta(x',t')> = delta(x - x') delta(t - t'), noise sqrt(eta') zeta.
  virtual double noise_intensity() const = 0;
};

// Stochastic Swift-Hohenberg, paper eq. (normalform):
//   d_t w = eps w - g w^3 - (d_xx + k_c^2)^2 w + sqrt(eta') zeta,
// lambda(k) = eps - (k_c^2 - k^2)^2. g = 1 is the paper's equation; g = 0 switches the
// nonlinearity off (the linear tests).
class SwiftHohenberg final : public Model {
 public:
  SwiftHohenberg(double eps, double kc, double eta_prime, double g = 1.0)
      : eps_(eps), kc_(kc), eta_(eta_prime), g_(g) {}
  std::string name() const override { return "swift-hohenberg"; }
  double linear(double k) const override {
    const double d = kc_ * kc_ - k * k;
    return eps_ - d * d;
  }
  void nonlinear(const double* w, double* out, std::size_t n) const override {
    cube_times(w, out, n, -g_);
  }
  double noise_intensity() const override { return eta_; }
  double eps() const { return eps_; }
  double kc() const { return kc_; }
  double g() const { return g_; }

 private:
  double eps_, kc_, eta_, g_;
};

}  // namespace lf::sh
