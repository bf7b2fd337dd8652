#pragma once
// FFTW plans are made once per analysis object (plan once, execute many). Making and
// destroying plans is not thread-safe in FFTW, executing them is: sweep workers analyse
// runs side by side, so plan creation goes through one lock.
#include <mutex>

#include <fftw3.h>

namespace lf::granular::analysis {

inline std::mutex& fftw_planner_mutex() {
  static std::mutex m;
  return m;
}

// A real-to-complex and complex-to-real pair of length n on owned buffers.
class RealFft {
 public:
  explicit RealFft(int n) : n_(n) {
    std::lock_guard lock(fftw_planner_mutex());
    in_ = fftw_alloc_real(static_cast<std::size_t>(n));
    out_ = fftw_alloc_complex(static_cast<std::size_t>(n / 2 + 1));
    fwd_ = fftw_plan_dft_r2c_1d(n, in_, out_, FFTW_ESTIMATE);
    bwd_ = fftw_plan_dft_c2r_1d(n, out_, in_, FFTW_ESTIMATE);
  }
  ~RealFft() {
    std::lock_guard lock(fftw_planner_mutex());
    fftw_destroy_plan(fwd_);
    fftw_destroy_plan(bwd_);
    fftw_free(in_);
    fftw_free(out_);
  }
  RealFft(const RealFft&) = delete;
  RealFft& operator=(const RealFft&) = delete;

  int size() const { return n_; }
  double* real() { return in_; }             // n values
  fftw_complex* spectrum() { return out_; }  // n/2 + 1 values
  void forward() { fftw_execute(fwd_); }     // real -> spectrum (unnormalised)
  void backward() { fftw_execute(bwd_); }    // spectrum -> real (times n)

 private:
  int n_;
  double* in_ = nullptr;
  fftw_complex* out_ = nullptr;
  fftw_plan fwd_ = nullptr, bwd_ = nullptr;
};

}  // namespace lf::granular::analysis
