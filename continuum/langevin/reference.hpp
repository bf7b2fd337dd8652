#pragma once
// The exact stationary radial density of |a| that every run is compared with: the
// stationary library's P_s for cubic and quintic, and the Rayleigh density
//   P(r) = (2r/s) exp(-r^2/s),  s = D/|eps| = <|a|^2>,
// for the linear (OU) model.
#include <memory>
#include <vector>

#include "continuum/langevin/equation.hpp"

namespace lf::langevin {

class RadialReference {
 public:
  explicit RadialReference(const Equation& eq);
  ~RadialReference();
  RadialReference(RadialReference&&) noexcept;

  double pdf(double r) const;
  double cdf(double r) const;
  double mode() const;
  double mean() const;       // <|a|>
  double mean_abs2() const;  // <|a|^2>
  double quantile(double p) const;

  // Inverse CDF from a table (for drawing many initial conditions fast; accurate to the
  // table's resolution, which is all an initial condition needs).
  class Sampler {
   public:
    double operator()(double u) const;  // u in [0, 1)
   private:
    friend class RadialReference;
    std::vector<double> r_, F_;
  };
  Sampler sampler(int n = 4096) const;

 private:
  Equation eq_;
  std::unique_ptr<stationary::Distribution> dist_;  // null for Linear
};

}  // namespace lf::langevin
