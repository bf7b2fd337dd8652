#pragma once
// A fixed-step scheme for d_t w^ = lambda w^ + N^(w^) on any Semilinear problem.
// Constructed once per (problem, dt): coefficient tables and stage buffers are made here,
// step() allocates nothing.
//
// Every scheme also states its amplification factor on the linear part, R(z), z = lambda dt
// (w^ -> R w^ when N = 0). The noise (continuum/sh/noise.hpp) uses it so that each linear
// Fourier mode gets exactly the right variance, and the blow-up message uses stable_dt().
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "continuum/sh/semilinear.hpp"

namespace lf::sh {

class Scheme {
 public:
  Scheme(Semilinear& p, double dt) : p_(p), dt_(dt) {}
  virtual ~Scheme() = default;
  virtual const char* name() const = 0;
  virtual int order() const = 0;  // deterministic order of accuracy
  // One step of size dt(), in place.
  virtual void step(cplx* w) = 0;
  // R(z) - 1, computed without cancellation near z = 0.
  virtual double amplification_minus_one(double z) const = 0;
  // Largest dt for which |R(lambda dt)| <= 1 on every decaying mode of the problem
  // (infinity where the linear part is treated exactly or implicitly).
  virtual double stable_dt() const { return std::numeric_limits<double>::infinity(); }
  // One-line description of the stability limit, for error messages.
  virtual std::string stability_note() const;
  double dt() const { return dt_; }
  Semilinear& problem() { return p_; }

 protected:
  Semilinear& p_;
  double dt_;
};

struct SchemeInfo {
  std::string name;
  std::string description;
  std::unique_ptr<Scheme> (*make)(Semilinear&, double dt);
};
// The registry (schemes/registry.cpp): one line per scheme.
const std::vector<SchemeInfo>& schemes();
std::vector<std::string> scheme_names();
// Throws InputError naming the allowed schemes.
std::unique_ptr<Scheme> make_scheme(const std::string& name, Semilinear& p, double dt);

}  // namespace lf::sh
