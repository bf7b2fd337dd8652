#pragma once
// The registry of integrators (one small header each under schemes/). Adding a scheme: one
// header, one enum value, one line in scheme.cpp and one case in ensemble.cpp's dispatch.
#include <string>
#include <vector>

namespace lf::langevin {

enum class Scheme { EulerMaruyama, Heun, Tamed, Split, SRA1 };

const char* name(Scheme s);                   // "em" | "heun" | "tamed" | "split" | "sra1"
Scheme scheme_from_name(const std::string&);  // throws InputError naming the choices
std::vector<std::string> scheme_names();
int weak_order(Scheme s);  // theoretical weak order for additive noise
const char* describe(Scheme s);

}  // namespace lf::langevin
