// The scheme registry: a new scheme is one file in this directory plus one line here.
#include <fmt/format.h>

#include "common/error.hpp"
#include "continuum/sh/schemes/scheme.hpp"

namespace lf::sh {

std::unique_ptr<Scheme> make_etd1(Semilinear&, double);
std::unique_ptr<Scheme> make_etdrk4(Semilinear&, double);
std::unique_ptr<Scheme> make_imex_euler(Semilinear&, double);
std::unique_ptr<Scheme> make_rk4(Semilinear&, double);

const std::vector<SchemeInfo>& schemes() {
  static const std::vector<SchemeInfo> s = {
      {"etd1", "exponential Euler, exact linear part, order 1", &make_etd1},
      {"etdrk4", "Cox-Matthews ETDRK4 (Kassam-Trefethen weights), exact linear part, order 4",
       &make_etdrk4},
      {"imex_euler", "semi-implicit Euler (linear implicit, cubic explicit), order 1",
       &make_imex_euler},
      {"rk4", "classical explicit RK4 (textbook baseline), order 4", &make_rk4},
  };
  return s;
}

std::vector<std::string> scheme_names() {
  std::vector<std::string> n;
  for (const auto& s : schemes()) n.push_back(s.name);
  return n;
}

std::unique_ptr<Scheme> make_scheme(const std::string& name, Semilinear& p, double dt) {
  if (!(dt > 0.0)) throw InputError(fmt::format("run.dt must be > 0 (got {})", dt));
  for (const auto& s : schemes())
    if (s.name == name) return s.make(p, dt);
  throw InputError(fmt::format("run.scheme: unknown scheme '{}' (allowed: {})", name,
                               fmt::join(scheme_names(), ", ")));
}

std::string Scheme::stability_note() const {
  return fmt::format("{} treats the linear part {} and has no linear stability limit; the "
                     "explicit cubic term limits dt (reduce run.dt)",
                     name(), std::string(name()) == "imex_euler" ? "implicitly" : "exactly");
}

}  // namespace lf::sh
