#pragma once
// Periodic grid x_j = j L / N, j = 0..N-1 (N even), and its half spectrum
// k_m = 2 pi m / L, m = 0..N/2 (the r2c layout; m = N/2 is the Nyquist mode).
#include <cmath>
#include <cstddef>
#include <numbers>
#include <string>

namespace lf::sh {

enum class Dealias { None, TwoThirds, Half };
Dealias dealias_from_name(const std::string& s);  // "none" | "two_thirds" | "half"
const char* name(Dealias d);

struct Grid {
  double L = 8.0 * std::numbers::pi;
  std::size_t N = 64;

  std::size_t modes() const { return N / 2 + 1; }
  double dx() const { return L / static_cast<double>(N); }
  double x(std::size_t j) const { return static_cast<double>(j) * dx(); }
  double k(std::size_t m) const { return 2.0 * std::numbers::pi * static_cast<double>(m) / L; }
  // Nearest grid mode to wavenumber q (clamped to 0..N/2).
  std::size_t nearest_mode(double q) const;
  // Is mode m kept by the dealiasing rule? "two_thirds": |m| < N/3 (Orszag's rule for
  // quadratic terms); "half": |m| < N/4, which makes the cubic term alias-free
  // (3K - N < -K for K < N/4).
  bool kept(std::size_t m, Dealias d) const;
};

}  // namespace lf::sh
