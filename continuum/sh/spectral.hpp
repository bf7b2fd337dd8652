#pragma once
// FFTW real-to-complex transforms on one grid, planned once (plan once, execute many).
// Convention (the issue's): w^(k_m) = (1/N) sum_j w_j exp(-i k_m x_j), so
// w_j = sum_m w^_m exp(i k_m x_j) over the full spectrum. The 1/N is applied by forward().
//
// Planning: FFTW_MEASURE with wisdom kept in a file between runs
// ($LF_FFTW_WISDOM, else $XDG_CACHE_HOME/leidenfrost/fftw-wisdom, else
// ~/.cache/leidenfrost/fftw-wisdom); FFTW_ESTIMATE (tests) plans instantly and
// touches no file.
#include <complex>
#include <cstddef>
#include <filesystem>
#include <string>

namespace lf::sh {

using cplx = std::complex<double>;

enum class Planner { Estimate, Measure };
Planner planner_from_name(const std::string& s);  // "estimate" | "measure"

std::filesystem::path wisdom_path();

class Spectral {
 public:
  Spectral(std::size_t n, Planner planner);
  ~Spectral();
  Spectral(const Spectral&) = delete;
  Spectral& operator=(const Spectral&) = delete;

  std::size_t n() const { return n_; }
  std::size_t modes() const { return n_ / 2 + 1; }
  // Work arrays the plans are made on (FFTW-aligned).
  double* real() { return real_; }
  cplx* spec() { return spec_; }
  // real() -> spec(), scaled by 1/N; real() is preserved.
  void forward();
  // real() -> spec() without the 1/N (callers that fold it into their own factors).
  void forward_unscaled();
  // spec() -> real(); spec() is destroyed (FFTW c2r overwrites its input).
  void backward();

  // Convenience (allocating-free if the caller's arrays are reused): copies in and out.
  void forward(const double* in, cplx* out);
  void backward(const cplx* in, double* out);

 private:
  std::size_t n_;
  double* real_ = nullptr;
  cplx* spec_ = nullptr;
  void* fwd_ = nullptr;  // fftw_plan
  void* bwd_ = nullptr;
};

}  // namespace lf::sh
