#include "continuum/sh/grid.hpp"

#include <algorithm>

#include "common/error.hpp"

namespace lf::sh {

Dealias dealias_from_name(const std::string& s) {
  if (s == "none") return Dealias::None;
  if (s == "two_thirds") return Dealias::TwoThirds;
  if (s == "half") return Dealias::Half;
  throw InputError("dealias: unknown rule '" + s + "' (allowed: none, two_thirds, half)");
}

const char* name(Dealias d) {
  switch (d) {
    case Dealias::None: return "none";
    case Dealias::TwoThirds: return "two_thirds";
    case Dealias::Half: return "half";
  }
  return "?";
}

std::size_t Grid::nearest_mode(double q) const {
  const double m = std::round(std::abs(q) * L / (2.0 * std::numbers::pi));
  return std::min<std::size_t>(static_cast<std::size_t>(m), N / 2);
}

bool Grid::kept(std::size_t m, Dealias d) const {
  switch (d) {
    case Dealias::None: return true;
    case Dealias::TwoThirds: return 3 * m < N;
    case Dealias::Half: return 4 * m < N;
  }
  return true;
}

}  // namespace lf::sh
