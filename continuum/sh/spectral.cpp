#include "continuum/sh/spectral.hpp"

#include <cstring>

#include "common/error.hpp"

namespace lf::sh {

std::size_t Spectral::checked(std::size_t n) {
  if (n < 4 || n % 2 != 0) throw InputError("grid.N must be even and >= 4 (got " + std::to_string(n) + ")");
  return n;
}

Spectral::Spectral(std::size_t n, Planner planner) : fft_(checked(n), planner) {}

void Spectral::forward() {
  fft_.forward();
  const double s = 1.0 / static_cast<double>(n());
  cplx* spec = fft_.spectrum();
  const std::size_t m = modes();
  for (std::size_t i = 0; i < m; ++i) spec[i] *= s;
}

void Spectral::forward(const double* in, cplx* out) {
  std::memcpy(real(), in, sizeof(double) * n());
  forward();
  std::memcpy(static_cast<void*>(out), spec(), sizeof(cplx) * modes());
}

void Spectral::backward(const cplx* in, double* out) {
  std::memcpy(static_cast<void*>(spec()), in, sizeof(cplx) * modes());
  backward();
  std::memcpy(out, real(), sizeof(double) * n());
}

}  // namespace lf::sh
