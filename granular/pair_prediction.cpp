// Pair prediction: the earliest contact of a sphere with the spheres of the 27 cells
// around it (cells have edges >= 1 d, so no possible partner is farther).
//
// Candidates are compared by (time, partner index), a total order, so the result does not
// depend on the order of the cell lists (checkpoints rebuild them in index order), and it
// is the same double as pair_contact() gives: the trajectory is the same event for event
// as with the plain loop over the lists that this replaces.
#include <algorithm>
#include <cmath>
#include <limits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "granular/roots.hpp"
#include "granular/simulation_impl.hpp"

namespace lf::granular {

namespace {

// tn + pair_contact() for a candidate with b = bb, |dr|^2 - 1 = c and discriminant disc,
// without a branch on the outcome (about half the candidates approach: unpredictable):
// approaching (bb < 0) and meeting (disc >= 0, always so when overlapping by round-off,
// c <= 0, where the contact is now: tau = 0), else kNever. For a contact it is the same
// expression as pair_contact(), so the same double. SSE2 (the x86-64 baseline) gives a
// square root without the errno branch of std::sqrt, and a select by mask.
inline double contact_time_or_never(double tn, double bb, double c, double disc) {
#if defined(__SSE2__)
  const __m128d zero = _mm_setzero_pd();
  const __m128d d = _mm_max_sd(_mm_set_sd(disc), zero);
  const double root = _mm_cvtsd_f64(_mm_sqrt_sd(d, d));
  const double cp = _mm_cvtsd_f64(_mm_max_sd(_mm_set_sd(c), zero));
  const __m128d t = _mm_set_sd(tn + cp / (root - bb));
  const __m128d hit =
      _mm_and_pd(_mm_cmplt_sd(_mm_set_sd(bb), zero), _mm_cmpge_sd(_mm_set_sd(disc), zero));
  return _mm_cvtsd_f64(_mm_or_pd(_mm_and_pd(hit, t), _mm_andnot_pd(hit, _mm_set_sd(kNever))));
#else
  return bb < 0.0 && disc >= 0.0 ? tn + std::max(c, 0.0) / (std::sqrt(disc) - bb) : kNever;
#endif
}

}  // namespace

void Simulation::Impl::scan_pairs(std::int32_t i, double tn, double cut, double& best_t,
                                  std::int32_t& best_j) const {
  const Sphere* __restrict P = s.p.data();
  const Sphere me = P[i];
  const bool px = grid.periodic[0], py = grid.periodic[1], pz = grid.periodic[2];
  const double Lx = grid.length[0], Ly = grid.length[1], Lz = box.lz;
  const double hx = 0.5 * Lx, hy = 0.5 * Ly, hz = 0.5 * Lz;
  const double hg = 0.5 * g;
  // neighbour cell coordinates per dimension, wrapped where periodic (walls: dropped)
  int nb[3][3], nn[3];
  for (int d = 0; d < 3; ++d) {
    nn[d] = 0;
    const int ci = grid.c[d][i];
    for (int o = -1; o <= 1; ++o) {
      int c = ci + o;
      if (c < 0 || c >= grid.n[d]) {
        if (!grid.periodic[d]) continue;
        c = (c + grid.n[d]) % grid.n[d];
      }
      nb[d][nn[d]++] = c;
    }
  }
  // Gather the candidates first (the cell lists are small arrays, cheap to walk), then test
  // them in a loop without unpredictable branches: the loads of the candidates' records are
  // independent.
  constexpr int kBatch = 64;
  std::int32_t cand[kBatch];
  int nc = 0;
  double bt = cut;  // pairs at or after the sphere's other events do not count
  std::int32_t bj = -1;
  auto test = [&] {
    for (int q = 0; q < nc; ++q) {
      const std::int32_t j = cand[q];
      const Sphere& o = P[j];
      const double dt = tn - o.t;
      double rx = me.x - (o.x + o.vx * dt);
      double ry = me.y - (o.y + o.vy * dt);
      double rz = me.z - (o.z + dt * (o.vz - hg * dt));
      if (px) rx = rx > hx ? rx - Lx : (rx < -hx ? rx + Lx : rx);
      if (py) ry = ry > hy ? ry - Ly : (ry < -hy ? ry + Ly : ry);
      if (pz) rz = rz > hz ? rz - Lz : (rz < -hz ? rz + Lz : rz);
      const double wx = me.vx - o.vx, wy = me.vy - o.vy, wz = me.vz - (o.vz - g * dt);
      const double bb = rx * wx + ry * wy + rz * wz;
      const double c = rx * rx + ry * ry + rz * rz - 1.0;
      const double disc = bb * bb - (wx * wx + wy * wy + wz * wz) * c;
      const double tp = contact_time_or_never(tn, bb, c, disc);
      const bool better = tp < bt || (tp == bt && bj >= 0 && j < bj);
      bt = better ? tp : bt;
      bj = better ? j : bj;
    }
    nc = 0;
  };
  // The lists are walked two steps ahead without branching (next()[-1] == -1; a step to
  // "none" or to i itself is stored but not counted): most cells hold 0-2 spheres, so the
  // loop below rarely takes its data-dependent branch.
  const std::int32_t* __restrict head = grid.head.data();
  const std::int32_t* __restrict next = grid.next();
  for (int a = 0; a < nn[2]; ++a) {
    for (int b = 0; b < nn[1]; ++b) {
      const int row = (nb[2][a] * grid.n[1] + nb[1][b]) * grid.n[0];
      for (int c = 0; c < nn[0]; ++c) {
        const std::int32_t j0 = head[row + nb[0][c]];
        const std::int32_t j1 = next[j0];
        // ask for the records early (the wide bed's records do not fit the L2 cache)
        __builtin_prefetch(P + std::max(j0, 0));
        __builtin_prefetch(P + std::max(j1, 0));
        cand[nc] = j0;
        nc += (j0 >= 0) & (j0 != i);
        cand[nc] = j1;
        nc += (j1 >= 0) & (j1 != i);
        for (std::int32_t j = next[j1]; j >= 0; j = next[j]) {
          cand[nc] = j;
          nc += j != i;
          if (nc > kBatch - 3) test();
        }
        if (nc > kBatch - 3) test();
      }
    }
  }
  test();
  best_t = bt;
  best_j = bj;
}

}  // namespace lf::granular
