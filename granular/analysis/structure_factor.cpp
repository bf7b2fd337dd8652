#include "granular/analysis/structure_factor.hpp"

#include <complex>
#include <stdexcept>

#include "granular/analysis/fftw_plans.hpp"

namespace lf::granular::analysis {

struct StructureFactor::Fft {
  explicit Fft(int n) : f(n) {}
  RealFft f;
};

StructureFactor::StructureFactor(std::size_t nx, double dx)
    : nx_(nx), dx_(dx), fft_(new Fft(static_cast<int>(nx))) {}
StructureFactor::~StructureFactor() { delete fft_; }

StructureFactorResult StructureFactor::compute(std::span<const double> counts, std::size_t t0, std::size_t t1,
                                               double n_particles, double k_max) {
  if (counts.size() % nx_ != 0 || t1 * nx_ > counts.size() || t0 >= t1)
    throw std::invalid_argument("StructureFactor: bad sample range");
  const std::size_t nm = nx_ / 2;  // modes m = 1 .. nx/2
  std::vector<std::complex<double>> mean(nm, 0.0);
  std::vector<double> power(nm, 0.0);
  RealFft& f = fft_->f;
  // The phase e^(-i pi m / nx) from x_j = (j + 1/2) dx is common to all t and drops out of
  // |n^ - <n^>|^2, so the plain DFT over j is used.
  for (std::size_t t = t0; t < t1; ++t) {
    for (std::size_t j = 0; j < nx_; ++j) f.real()[j] = counts[t * nx_ + j];
    f.forward();
    for (std::size_t m = 0; m < nm; ++m) {
      const std::complex<double> c(f.spectrum()[m + 1][0], f.spectrum()[m + 1][1]);
      mean[m] += c;
      power[m] += std::norm(c);
    }
  }
  const double nt = static_cast<double>(t1 - t0);
  StructureFactorResult r;
  const double lx = static_cast<double>(nx_) * dx_;
  for (std::size_t m = 0; m < nm; ++m) {
    // <|n^ - <n^>|^2> = <|n^|^2> - |<n^>|^2
    const double s = (power[m] / nt - std::norm(mean[m] / nt)) / n_particles;
    r.k.push_back(static_cast<double>(m + 1) / lx);
    r.S.push_back(s);
    const bool in_range = k_max <= 0 || r.k.back() <= k_max * (1 + 1e-12) || m == 0;
    if (in_range && (m == 0 || s > r.S_m)) {
      r.S_m = s;
      r.m_c = m;
    }
  }
  if (!r.k.empty()) r.k_c = r.k[r.m_c];
  return r;
}

}  // namespace lf::granular::analysis
