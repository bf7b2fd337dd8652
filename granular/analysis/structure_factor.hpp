#pragma once
// Static structure factor of the depth-averaged density (Sec. sec:StaticStructure):
//   S(k) = (1/N) < | n^(k, t) - < n^(k, t) >_t |^2 >_t,
//   n^(k, t) = sum_j n(x_j, t) e^(-2 pi i k x_j),  x_j = (j + 1/2) dx,  k = 1/lambda,
// with n(x_j, t) the number of particles in column j (so S = 1 for uncorrelated
// particles). (The paper's printed formula has n(x_j, t) in the exponent, a typo for x_j.)
// k is continuous: "We define the critical mode k_c by the position of this maximum, that
// is S_m = max(S(k)) = S(k_c)", and the paper's Fig. fig:StructureFactor marks "the 1/l_x
// point" on a curve in k, with k_c(eps) varying smoothly. So S(k) is evaluated on a fine
// uniform grid
//   k_i = i / (P l_x),  k_min <= k_i <= k_hi,   P = grid.per_harmonic (8),
// which holds the box's harmonics m / l_x as the points i = m P, and k_c, S_m are the
// maximum of that curve refined by the parabola through the grid maximum and its two
// neighbours (|shift| <= half a grid step). A maximum on the grid's first or last point is
// not refined (k_c_interior = false). With no fluctuation at any k (S = 0 to round-off)
// there is no maximum: k_c, S_m are then the harmonic ones (1 / l_x, 0). Away from the harmonics n^ of a static profile is
// not zero, and the time mean <n^>_t removes it, as the definition says.
//   k_hi = k_max (analysis default 0.1, lambda >= 10 d; 0: the columns' Nyquist 1/(2 dx)):
// the column counts approximate the density only for 1/k >> dx (the paper's remark), and
// S(k) of a dense bed rises again towards k ~ 1/d (the packing), so the search for the
// convective mode stops there.
//   k_min (default 1/(4 l_x)): below the single roll of a walled box, k = 1/(2 l_x) (the
// EBC half-mode), so that a maximum there is interior and refined; S(k) -> 0 as k -> 0
// since the number of particles is conserved, so nothing is missed below.
// Cost: one zero-padded r2c FFT of length P n_x per sample (FFTW, planned once in the
// constructor), whose bins are exactly n^ at k_i (the phase of x_j's half-column offset
// is common to all t and drops out of |n^ - <n^>|^2); per sample only the needed bins are
// accumulated, nothing is allocated. The first sample's profile is subtracted from every
// sample before the transform (it changes n^ by a constant, which the time mean removes;
// it keeps <|n^|^2> - |<n^>|^2 free of cancellation at small k).
// The result keeps the harmonic S(k_m), m = 1 .. n_x / 2, in k and S (as before), and the
// continuous curve in k_fine and S_fine; k_c and S_m are the continuous curve's maximum,
// k_c_harmonic and S_m_harmonic the largest harmonic in 0 < k <= k_max (the old k_c, S_m).
#include <cstddef>
#include <span>
#include <vector>

namespace lf::granular::analysis {

struct StructureFactorGrid {
  int per_harmonic = 8;  // P: fine grid points per harmonic spacing 1 / l_x (>= 1)
  double k_min = 0.0;    // lowest k of the fine grid (0: 1 / (4 l_x))
};

struct StructureFactorResult {
  std::vector<double> k, S;            // harmonics k_m = m / l_x, m = 1 .. n_x / 2
  std::vector<double> k_fine, S_fine;  // the continuous curve, k_fine[i] = (i0 + i) / (P l_x)
  double k_c = 0, S_m = 0;             // refined maximum of the continuous curve in [k_min, k_hi]
  std::size_t m_c = 0;                 // index in k of the largest harmonic in range (mode m_c + 1)
  double k_c_harmonic = 0, S_m_harmonic = 0;  // k[m_c], S[m_c]
  std::size_t i_c = 0;                 // index in k_fine of the grid maximum
  bool k_c_interior = false;           // the maximum is inside the grid (refined), not on its edge
};

class StructureFactor {
 public:
  StructureFactor(std::size_t nx, double dx, const StructureFactorGrid& grid = {});
  ~StructureFactor();
  StructureFactor(const StructureFactor&) = delete;
  StructureFactor& operator=(const StructureFactor&) = delete;
  // counts: [t][x] for samples t in [t0, t1); n_particles: N of the run.
  StructureFactorResult compute(std::span<const double> counts, std::size_t t0, std::size_t t1,
                                double n_particles, double k_max = 0.0);
  // The same over [t0, t1) and over its `blocks` equal parts [t0 + p n / B, t0 + (p + 1) n / B)
  // in one pass over the samples (block errors of k_c and S_m): element 0 is the whole range,
  // element p + 1 block p. The whole range's result equals compute()'s.
  std::vector<StructureFactorResult> compute_blocks(std::span<const double> counts, std::size_t t0,
                                                    std::size_t t1, double n_particles, double k_max,
                                                    std::size_t blocks);

 private:
  struct Sums;
  void prepare(double k_max);
  void accumulate(std::span<const double> counts, std::size_t t0, std::size_t t1, const double* ref, Sums& s);
  StructureFactorResult finish(const Sums& s, double n_particles, double k_max) const;
  std::size_t nx_;
  double dx_;
  StructureFactorGrid grid_;
  // FFT bins to accumulate: the fine grid [i_lo, i_hi] then the harmonics outside it
  std::vector<std::size_t> bins_;
  std::vector<std::size_t> harmonic_pos_;  // position in bins_ of harmonic m + 1
  std::size_t i_lo_ = 0, i_hi_ = 0;
  double prepared_k_max_ = -1;
  struct Fft;
  Fft* fft_;
};

}  // namespace lf::granular::analysis
