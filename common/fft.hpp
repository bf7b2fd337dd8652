#pragma once
// One real FFT for the whole program, on FFTW (plan once, execute many).
//
// FFTW's planner (making and destroying plans, importing and exporting wisdom) is process-wide
// state and not thread-safe; executing a plan is. A pipeline runs Swift-Hohenberg and particle
// analyses on threads side by side, so every plan of the program is made and destroyed here,
// under one lock (fft_planner_mutex). Issue 19 found two: granular/analysis and continuum/sh
// each held its own, and planning on both at once would have raced.
//
// Planning: Estimate plans at once and touches no file (tests, analyses of one series);
// Measure times candidate algorithms, with wisdom kept between runs in a file
// ($LF_FFTW_WISDOM, else $XDG_CACHE_HOME/leidenfrost/fftw-wisdom, else
// ~/.cache/leidenfrost/fftw-wisdom), read before the first Measure plan and written after each.
#include <complex>
#include <cstddef>
#include <filesystem>
#include <mutex>
#include <string>

namespace lf {

enum class FftPlanner { Estimate, Measure };
FftPlanner fft_planner_from_name(const std::string& s);  // "estimate" | "measure"

std::filesystem::path fftw_wisdom_path();

// The lock every FFTW planner call of the program takes.
std::mutex& fft_planner_mutex();

// A real-to-complex and complex-to-real pair of length n (n >= 1) on FFTW-aligned buffers,
// both zeroed. Unnormalised, as FFTW: backward(forward(x)) = n x.
class RealFft {
 public:
  explicit RealFft(std::size_t n, FftPlanner planner = FftPlanner::Estimate);
  ~RealFft();
  RealFft(const RealFft&) = delete;
  RealFft& operator=(const RealFft&) = delete;

  std::size_t size() const { return n_; }
  std::size_t modes() const { return n_ / 2 + 1; }
  double* real() { return real_; }                       // n values
  std::complex<double>* spectrum() { return spec_; }     // n/2 + 1 values
  // real() -> spectrum(); real() is kept (out of place)
  void forward();
  // spectrum() -> real(); spectrum() is overwritten (FFTW's c2r destroys its input)
  void backward();

 private:
  std::size_t n_;
  double* real_ = nullptr;
  std::complex<double>* spec_ = nullptr;
  void* fwd_ = nullptr;  // fftw_plan
  void* bwd_ = nullptr;
};

}  // namespace lf
