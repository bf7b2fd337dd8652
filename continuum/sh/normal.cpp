#include "continuum/sh/normal.hpp"

#include <numbers>

namespace lf::sh {

Ziggurat::Ziggurat() {
  // Every layer (and the base strip with the tail) has area v = r f(r) + int_r^inf f.
  const auto f = [](double x) { return std::exp(-0.5 * x * x); };
  const double v = kR * f(kR) + std::sqrt(std::numbers::pi / 2) * std::erfc(kR / std::numbers::sqrt2);
  x_[0] = v / f(kR);
  x_[1] = kR;
  for (int i = 1; i < 256; ++i) {
    const double a = v / x_[i] + f(x_[i]);
    x_[i + 1] = a < 1.0 ? std::sqrt(-2.0 * std::log(a)) : 0.0;
  }
  x_[256] = 0.0;
  for (int i = 0; i <= 256; ++i) f_[i] = f(x_[i]);
}

}  // namespace lf::sh
