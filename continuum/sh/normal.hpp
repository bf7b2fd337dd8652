#pragma once
// Fast standard normal deviates from lf::Rng bits: the 256-layer ziggurat of Marsaglia &
// Tsang (J. Stat. Softw. 5(8), 2000), in the form of Doornik (2005) with independent bits
// for the layer (low 8) and the abscissa (high 52). One 64-bit draw and one compare in
// ~99% of calls, against a log, a sqrt and a rejection loop for the polar method of
// Rng::normal(): the noise of a step needs N of them, as many as its FFTs cost.
// Deterministic given the Rng state.
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>

#include "common/rng.hpp"

namespace lf::sh {

class Ziggurat {
 public:
  static constexpr double kR = 3.6541528853610088;  // start of the tail, 256 layers
  Ziggurat();  // builds the tables (once per object; cheap)

  double operator()(Rng& g) const {
    for (;;) {
      const std::uint64_t bits = g.next();
      const unsigned i = layer(bits);
      const double u = abscissa(bits);
      const double x = u * x_[i];
      if (std::abs(x) < x_[i + 1]) return x;
      if (i == 0) return tail(g, u);
      if (wedge(i, x, g)) return x;
    }
  }
  // Layer (low 8 bits) and u uniform in [-1, 1) (top 52 bits) of one 64-bit word.
  static unsigned layer(std::uint64_t bits) { return static_cast<unsigned>(bits & 0xffu); }
  // u = 2^-51 (bits >> 12) - 1, computed as 2 d - 3 with d in [1, 2) the 52 bits put under
  // the exponent of 1.0: exactly the same value, without an int -> double conversion.
  static double abscissa(std::uint64_t bits) {
    return 2.0 * std::bit_cast<double>((bits >> 12) | 0x3ff0000000000000ull) - 3.0;
  }

  const std::array<double, 257>& x_table() const { return x_; }

 private:
  bool wedge(unsigned i, double x, Rng& g) const {
    return f_[i + 1] + (f_[i] - f_[i + 1]) * g.uniform() < std::exp(-0.5 * x * x);
  }
  static double tail(Rng& g, double u) {
    double x, y;
    do {
      x = std::log(g.uniform_pos()) / kR;
      y = std::log(g.uniform_pos());
    } while (-2.0 * y < x * x);
    return u < 0 ? x - kR : kR - x;
  }
  std::array<double, 257> x_{}, f_{};
};

}  // namespace lf::sh
