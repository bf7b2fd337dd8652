#pragma once
// FFTW real-to-complex transforms on one grid, planned once (plan once, execute many), on the
// program's one FFT (common/fft.hpp: its planner lock, its wisdom file).
// Convention (the issue's): w^(k_m) = (1/N) sum_j w_j exp(-i k_m x_j), so
// w_j = sum_m w^_m exp(i k_m x_j) over the full spectrum. The 1/N is applied by forward().
//
// Planning: Measure (wisdom kept between runs, common/fft.hpp); Estimate (tests) plans
// instantly and touches no file.
#include <complex>
#include <cstddef>
#include <string>

#include "common/fft.hpp"

namespace lf::sh {

using cplx = std::complex<double>;

using Planner = lf::FftPlanner;
inline Planner planner_from_name(const std::string& s) { return lf::fft_planner_from_name(s); }

class Spectral {
 public:
  // n: even, >= 4 (InputError naming grid.N otherwise)
  Spectral(std::size_t n, Planner planner);

  std::size_t n() const { return fft_.size(); }
  std::size_t modes() const { return fft_.modes(); }
  // Work arrays the plans are made on (FFTW-aligned).
  double* real() { return fft_.real(); }
  cplx* spec() { return fft_.spectrum(); }
  // real() -> spec(), scaled by 1/N; real() is preserved.
  void forward();
  // real() -> spec() without the 1/N (callers that fold it into their own factors).
  void forward_unscaled() { fft_.forward(); }
  // spec() -> real(); spec() is destroyed (FFTW c2r overwrites its input).
  void backward() { fft_.backward(); }

  // Convenience (allocating-free if the caller's arrays are reused): copies in and out.
  void forward(const double* in, cplx* out);
  void backward(const cplx* in, double* out);

 private:
  static std::size_t checked(std::size_t n);
  lf::RealFft fft_;
};

}  // namespace lf::sh
