#pragma once
// Static structure factor of the depth-averaged density (Sec. sec:StaticStructure):
//   S(k) = (1/N) < | n^(k, t) - < n^(k, t) >_t |^2 >_t,
//   n^(k, t) = sum_j n(x_j, t) e^(-2 pi i k x_j),  x_j = (j + 1/2) dx,  k = 1/lambda,
// with n(x_j, t) the number of particles in column j (so S = 1 for uncorrelated
// particles). k runs over the box's modes k_m = m / l_x, m = 1 .. n_x / 2 (l_x = n_x dx).
// (The paper's printed formula has n(x_j, t) in the exponent, a typo for x_j.)
// k_c = argmax S(k) over 0 < k <= k_max, S_m = S(k_c). The column counts approximate the
// density only for 1/k >> dx (the paper's remark), and S(k) of a dense bed rises again
// towards k ~ 1/d (the packing), so the search for the convective mode stops at k_max
// (analysis default 0.1, lambda >= 10 d; 0: no limit). One r2c FFT per sample (FFTW,
// planned once).
#include <cstddef>
#include <span>
#include <vector>

namespace lf::granular::analysis {

struct StructureFactorResult {
  std::vector<double> k, S;
  double k_c = 0, S_m = 0;
  std::size_t m_c = 0;  // index of k_c in k (mode m_c + 1)
};

class StructureFactor {
 public:
  StructureFactor(std::size_t nx, double dx);
  ~StructureFactor();
  StructureFactor(const StructureFactor&) = delete;
  StructureFactor& operator=(const StructureFactor&) = delete;
  // counts: [t][x] for samples t in [t0, t1); n_particles: N of the run.
  StructureFactorResult compute(std::span<const double> counts, std::size_t t0, std::size_t t1,
                                double n_particles, double k_max = 0.0);

 private:
  std::size_t nx_;
  double dx_;
  struct Fft;
  Fft* fft_;
};

}  // namespace lf::granular::analysis
