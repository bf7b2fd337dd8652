#include "granular/analysis/structure_factor.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>

#include "common/fft.hpp"

namespace lf::granular::analysis {

struct StructureFactor::Fft {
  explicit Fft(std::size_t n) : f(n) {}
  lf::RealFft f;
};

// Per FFT bin of bins_: sum over samples of n^ and of |n^|^2.
struct StructureFactor::Sums {
  std::vector<std::complex<double>> sum;
  std::vector<double> power;
  std::size_t n = 0;
  explicit Sums(std::size_t nb) : sum(nb, 0.0), power(nb, 0.0) {}
  Sums& operator+=(const Sums& o) {
    for (std::size_t i = 0; i < sum.size(); ++i) {
      sum[i] += o.sum[i];
      power[i] += o.power[i];
    }
    n += o.n;
    return *this;
  }
};

StructureFactor::StructureFactor(std::size_t nx, double dx, const StructureFactorGrid& grid)
    : nx_(nx), dx_(dx), grid_(grid) {
  if (nx < 2 || !(dx > 0)) throw std::invalid_argument("StructureFactor: need nx >= 2 columns of width dx > 0");
  if (grid_.per_harmonic < 1) throw std::invalid_argument("StructureFactor: grid.per_harmonic must be >= 1");
  if (!(grid_.k_min >= 0)) throw std::invalid_argument("StructureFactor: grid.k_min must be >= 0");
  fft_ = new Fft(nx_ * static_cast<std::size_t>(grid_.per_harmonic));
}
StructureFactor::~StructureFactor() { delete fft_; }

void StructureFactor::prepare(double k_max) {
  if (k_max == prepared_k_max_) return;
  prepared_k_max_ = k_max;
  const double P = grid_.per_harmonic, lx = static_cast<double>(nx_) * dx_;
  const std::size_t i_nyq = static_cast<std::size_t>(fft_->f.size() / 2);
  const double k_min = grid_.k_min > 0 ? grid_.k_min : 0.25 / lx;
  // the first harmonic is always in range (as k_c's search always held mode 1)
  const double k_hi = k_max > 0 ? std::max(k_max, 1.0 / lx) : 0.5 / dx_;
  i_lo_ = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(k_min * P * lx - 1e-9)));
  i_hi_ = std::min(i_nyq, static_cast<std::size_t>(std::floor(k_hi * P * lx + 1e-9)));
  if (i_hi_ < i_lo_) i_hi_ = i_lo_;
  bins_.clear();
  for (std::size_t i = i_lo_; i <= i_hi_; ++i) bins_.push_back(i);
  harmonic_pos_.clear();
  const std::size_t p = static_cast<std::size_t>(grid_.per_harmonic);
  for (std::size_t m = 1; m <= nx_ / 2; ++m) {
    const std::size_t i = m * p;
    if (i >= i_lo_ && i <= i_hi_) {
      harmonic_pos_.push_back(i - i_lo_);
    } else {
      harmonic_pos_.push_back(bins_.size());
      bins_.push_back(i);
    }
  }
}

void StructureFactor::accumulate(std::span<const double> counts, std::size_t t0, std::size_t t1,
                                 const double* ref, Sums& s) {
  lf::RealFft& f = fft_->f;
  double* in = f.real();
  const std::complex<double>* out = f.spectrum();
  for (std::size_t t = t0; t < t1; ++t) {
    const double* row = counts.data() + t * nx_;
    for (std::size_t j = 0; j < nx_; ++j) in[j] = row[j] - ref[j];
    f.forward();  // r2c out of place keeps the zero padding of `in`
    for (std::size_t b = 0; b < bins_.size(); ++b) {
      const std::complex<double> c = out[bins_[b]];
      s.sum[b] += c;
      s.power[b] += std::norm(c);
    }
  }
  s.n += t1 - t0;
}

StructureFactorResult StructureFactor::finish(const Sums& s, double n_particles, double k_max) const {
  const double nt = static_cast<double>(s.n);
  // <|n^ - <n^>|^2> = <|n^|^2> - |<n^>|^2
  const auto S = [&](std::size_t b) { return (s.power[b] / nt - std::norm(s.sum[b] / nt)) / n_particles; };
  StructureFactorResult r;
  const double lx = static_cast<double>(nx_) * dx_, P = grid_.per_harmonic;
  for (std::size_t m = 0; m < nx_ / 2; ++m) {
    r.k.push_back(static_cast<double>(m + 1) / lx);
    r.S.push_back(S(harmonic_pos_[m]));
    const bool in_range = k_max <= 0 || r.k.back() <= k_max * (1 + 1e-12) || m == 0;
    if (in_range && (m == 0 || r.S.back() > r.S_m_harmonic)) {
      r.S_m_harmonic = r.S.back();
      r.m_c = m;
    }
  }
  if (!r.k.empty()) r.k_c_harmonic = r.k[r.m_c];
  const std::size_t nf = i_hi_ - i_lo_ + 1;
  for (std::size_t i = 0; i < nf; ++i) {
    r.k_fine.push_back(static_cast<double>(i_lo_ + i) / (P * lx));
    r.S_fine.push_back(S(i));
    if (i == 0 || r.S_fine[i] > r.S_fine[r.i_c]) r.i_c = i;
  }
  const std::size_t i = r.i_c;
  r.k_c = r.k_fine[i];
  r.S_m = r.S_fine[i];
  // no fluctuation at any k (a static profile: S = 0 to round-off): no maximum to find;
  // keep the harmonic choice (mode 1, 1 / l_x) as the harmonic search did
  double scale = 0;
  for (double p : s.power) scale = std::max(scale, p / nt / n_particles);
  if (!(r.S_m > 1e-12 * scale)) {
    r.k_c = r.k_c_harmonic;
    r.S_m = r.S_m_harmonic;
    return r;
  }
  r.k_c_interior = i > 0 && i + 1 < nf;
  if (r.k_c_interior) {
    const double a = r.S_fine[i - 1], b = r.S_fine[i], c = r.S_fine[i + 1];
    const double den = a - 2 * b + c;
    if (den < 0) {
      const double shift = std::clamp(0.5 * (a - c) / den, -0.5, 0.5);
      r.k_c += shift / (P * lx);
      r.S_m = b - 0.25 * (a - c) * shift;
    }
  }
  return r;
}

StructureFactorResult StructureFactor::compute(std::span<const double> counts, std::size_t t0, std::size_t t1,
                                               double n_particles, double k_max) {
  return compute_blocks(counts, t0, t1, n_particles, k_max, 0).front();
}

std::vector<StructureFactorResult> StructureFactor::compute_blocks(std::span<const double> counts, std::size_t t0,
                                                                   std::size_t t1, double n_particles,
                                                                   double k_max, std::size_t blocks) {
  if (counts.size() % nx_ != 0 || t1 * nx_ > counts.size() || t0 >= t1)
    throw std::invalid_argument("StructureFactor: bad sample range");
  if (blocks > t1 - t0) throw std::invalid_argument("StructureFactor: more blocks than samples");
  prepare(k_max);
  double* in = fft_->f.real();
  std::fill(in, in + fft_->f.size(), 0.0);
  const double* ref = counts.data() + t0 * nx_;
  Sums total(bins_.size());
  std::vector<StructureFactorResult> out(1);
  const std::size_t n = t1 - t0, B = std::max<std::size_t>(blocks, 1);
  for (std::size_t p = 0; p < B; ++p) {
    Sums part(bins_.size());
    accumulate(counts, t0 + p * n / B, t0 + (p + 1) * n / B, ref, part);
    if (blocks > 0) out.push_back(finish(part, n_particles, k_max));
    total += part;
  }
  out[0] = finish(total, n_particles, k_max);
  return out;
}

}  // namespace lf::granular::analysis
