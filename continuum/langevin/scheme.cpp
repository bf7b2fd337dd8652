#include "continuum/langevin/scheme.hpp"

#include "common/error.hpp"

namespace lf::langevin {

namespace {
struct Entry {
  Scheme s;
  const char* name;
  int order;
  const char* doc;
};
constexpr Entry kSchemes[] = {
    {Scheme::EulerMaruyama, "em", 1, "Euler-Maruyama"},
    {Scheme::Heun, "heun", 2, "stochastic Heun (weak order 2 for additive noise)"},
    {Scheme::Tamed, "tamed", 1, "tamed Euler (never diverges)"},
    {Scheme::Split, "split", 2, "Strang splitting: exact OU + exact radial nonlinear flow"},
    {Scheme::SRA1, "sra1", 2, "Roessler SRA1 stochastic Runge-Kutta (additive noise)"},
};
const Entry& entry(Scheme s) {
  for (const auto& e : kSchemes)
    if (e.s == s) return e;
  return kSchemes[0];
}
}  // namespace

const char* name(Scheme s) { return entry(s).name; }
int weak_order(Scheme s) { return entry(s).order; }
const char* describe(Scheme s) { return entry(s).doc; }

std::vector<std::string> scheme_names() {
  std::vector<std::string> v;
  for (const auto& e : kSchemes) v.emplace_back(e.name);
  return v;
}

Scheme scheme_from_name(const std::string& n) {
  for (const auto& e : kSchemes)
    if (n == e.name) return e.s;
  throw InputError("scheme '" + n + "' is not one of: em, heun, tamed, split, sra1");
}

}  // namespace lf::langevin
