// The pair test: contact times of one sphere with a batch of candidates, without
// data-dependent branches (about half the candidates approach: unpredictable), in a plain
// loop or four candidates at a time with AVX2.
#include "granular/pair_test.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string_view>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__x86_64__)
#include <immintrin.h>
#define LF_PAIR_AVX2 1
#endif

#include "granular/roots.hpp"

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

// The earliest of the candidates, by (time, index): better() is the lexicographic order,
// with "nothing yet" (bj < 0) after everything at the same time.
inline bool better(double tp, std::int32_t j, double bt, std::int32_t bj) {
  return tp < bt || (tp == bt && bj >= 0 && j < bj);
}

// The plain loop: one candidate at a time.
template <bool Wrap>
void test_scalar(const Sphere* __restrict P, std::int32_t* cand, int nc,
                 const ScanFrame& f, double& best_t, std::int32_t& best_j) {
  const Sphere& me = f.me;
  double bt = best_t;
  std::int32_t bj = best_j;
  for (int q = 0; q < nc; ++q) {
    const std::int32_t j = cand[q];
    const Sphere& o = P[j];
    const double dt = f.tn - o.t;
    double rx = me.x - (o.x + o.vx * dt);
    double ry = me.y - (o.y + o.vy * dt);
    double rz = me.z - (o.z + dt * (o.vz - f.hg * dt));
    if (Wrap) {
      if (f.px) rx = rx > f.hx ? rx - f.Lx : (rx < -f.hx ? rx + f.Lx : rx);
      if (f.py) ry = ry > f.hy ? ry - f.Ly : (ry < -f.hy ? ry + f.Ly : ry);
      if (f.pz) rz = rz > f.hz ? rz - f.Lz : (rz < -f.hz ? rz + f.Lz : rz);
    }
    const double wx = me.vx - o.vx, wy = me.vy - o.vy, wz = me.vz - (o.vz - f.g * dt);
    const double bb = rx * wx + ry * wy + rz * wz;
    const double c = rx * rx + ry * ry + rz * rz - 1.0;
    const double disc = bb * bb - (wx * wx + wy * wy + wz * wz) * c;
    const double tp = contact_time_or_never(f.tn, bb, c, disc);
    const bool b = better(tp, j, bt, bj);
    bt = b ? tp : bt;
    bj = b ? j : bj;
  }
  best_t = bt;
  best_j = bj;
}

#if defined(LF_PAIR_AVX2)
// Minimum image along a periodic dimension: the scalar rule r > h ? r - L : r < -h ? r + L : r.
__attribute__((target("avx2"))) inline __m256d wrap_avx2(__m256d r, double h, double L) {
  const __m256d H = _mm256_set1_pd(h), LL = _mm256_set1_pd(L);
  const __m256d up = _mm256_cmp_pd(r, H, _CMP_GT_OQ);
  const __m256d dn = _mm256_cmp_pd(r, _mm256_sub_pd(_mm256_setzero_pd(), H), _CMP_LT_OQ);
  const __m256d lo = _mm256_blendv_pd(r, _mm256_add_pd(r, LL), dn);
  return _mm256_blendv_pd(lo, _mm256_sub_pd(r, LL), up);
}

// Four candidates at a time, each lane keeping its own earliest (no chain of dependent
// compares from one candidate to the next); the lanes are merged in the same order at the
// end, so the result is the one of test_scalar. Every operation is the scalar one, in the same
// order, without FMA (not enabled here): each lane's contact time is the same double.
// The records (64 B each) are loaded as two 4 x 4 blocks and transposed.
template <bool Wrap>
__attribute__((target("avx2"))) void test_avx2(const Sphere* __restrict P,
                                               std::int32_t* cand, int nc,
                                               const ScanFrame& f, double& best_t,
                                               std::int32_t& best_j) {
  const Sphere& me = f.me;
  const __m256d tn = _mm256_set1_pd(f.tn), hg = _mm256_set1_pd(f.hg), g = _mm256_set1_pd(f.g);
  const __m256d mx = _mm256_set1_pd(me.x), my = _mm256_set1_pd(me.y), mz = _mm256_set1_pd(me.z);
  const __m256d mvx = _mm256_set1_pd(me.vx), mvy = _mm256_set1_pd(me.vy),
                mvz = _mm256_set1_pd(me.vz);
  const __m256d one = _mm256_set1_pd(1.0), zero = _mm256_setzero_pd(),
                never = _mm256_set1_pd(kNever);
  __m256d bt = _mm256_set1_pd(best_t);
  __m256d bj = _mm256_set1_pd(static_cast<double>(best_j));  // indices are exact doubles
  // a short last group is padded with the first candidate (a repeat cannot change the
  // earliest): no conditional loads in the loop
  cand[nc] = cand[nc + 1] = cand[nc + 2] = cand[0];
  for (int q = 0; q < nc; q += 4) {
    const std::int32_t j0 = cand[q], j1 = cand[q + 1], j2 = cand[q + 2], j3 = cand[q + 3];
    const __m256d a0 = _mm256_load_pd(&P[j0].x), a1 = _mm256_load_pd(&P[j1].x);
    const __m256d a2 = _mm256_load_pd(&P[j2].x), a3 = _mm256_load_pd(&P[j3].x);
    const __m256d b0 = _mm256_load_pd(&P[j0].vy), b1 = _mm256_load_pd(&P[j1].vy);
    const __m256d b2 = _mm256_load_pd(&P[j2].vy), b3 = _mm256_load_pd(&P[j3].vy);
    const __m256d s0 = _mm256_unpacklo_pd(a0, a1), s1 = _mm256_unpackhi_pd(a0, a1);
    const __m256d s2 = _mm256_unpacklo_pd(a2, a3), s3 = _mm256_unpackhi_pd(a2, a3);
    const __m256d ox = _mm256_permute2f128_pd(s0, s2, 0x20);
    const __m256d oz = _mm256_permute2f128_pd(s0, s2, 0x31);
    const __m256d oy = _mm256_permute2f128_pd(s1, s3, 0x20);
    const __m256d ovx = _mm256_permute2f128_pd(s1, s3, 0x31);
    const __m256d u0 = _mm256_unpacklo_pd(b0, b1), u1 = _mm256_unpackhi_pd(b0, b1);
    const __m256d u2 = _mm256_unpacklo_pd(b2, b3), u3 = _mm256_unpackhi_pd(b2, b3);
    const __m256d ovy = _mm256_permute2f128_pd(u0, u2, 0x20);
    const __m256d ot = _mm256_permute2f128_pd(u0, u2, 0x31);
    const __m256d ovz = _mm256_permute2f128_pd(u1, u3, 0x20);

    const __m256d dt = _mm256_sub_pd(tn, ot);
    __m256d rx = _mm256_sub_pd(mx, _mm256_add_pd(ox, _mm256_mul_pd(ovx, dt)));
    __m256d ry = _mm256_sub_pd(my, _mm256_add_pd(oy, _mm256_mul_pd(ovy, dt)));
    __m256d rz = _mm256_sub_pd(
        mz, _mm256_add_pd(oz, _mm256_mul_pd(dt, _mm256_sub_pd(ovz, _mm256_mul_pd(hg, dt)))));
    if (Wrap) {
      if (f.px) rx = wrap_avx2(rx, f.hx, f.Lx);
      if (f.py) ry = wrap_avx2(ry, f.hy, f.Ly);
      if (f.pz) rz = wrap_avx2(rz, f.hz, f.Lz);
    }
    const __m256d wx = _mm256_sub_pd(mvx, ovx), wy = _mm256_sub_pd(mvy, ovy);
    const __m256d wz = _mm256_sub_pd(mvz, _mm256_sub_pd(ovz, _mm256_mul_pd(g, dt)));
    const __m256d bb = _mm256_add_pd(
        _mm256_add_pd(_mm256_mul_pd(rx, wx), _mm256_mul_pd(ry, wy)), _mm256_mul_pd(rz, wz));
    const __m256d c = _mm256_sub_pd(
        _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(rx, rx), _mm256_mul_pd(ry, ry)),
                      _mm256_mul_pd(rz, rz)),
        one);
    const __m256d w2 = _mm256_add_pd(
        _mm256_add_pd(_mm256_mul_pd(wx, wx), _mm256_mul_pd(wy, wy)), _mm256_mul_pd(wz, wz));
    const __m256d disc = _mm256_sub_pd(_mm256_mul_pd(bb, bb), _mm256_mul_pd(w2, c));
    // contact_time_or_never(): max(disc, 0) and max(c, 0) with maxsd's operand order
    const __m256d root = _mm256_sqrt_pd(_mm256_max_pd(disc, zero));
    const __m256d cp = _mm256_max_pd(c, zero);
    const __m256d t = _mm256_add_pd(tn, _mm256_div_pd(cp, _mm256_sub_pd(root, bb)));
    const __m256d hit =
        _mm256_and_pd(_mm256_cmp_pd(bb, zero, _CMP_LT_OQ), _mm256_cmp_pd(disc, zero, _CMP_GE_OQ));
    const __m256d tp = _mm256_blendv_pd(never, t, hit);

    const __m256d jj = _mm256_cvtepi32_pd(_mm_set_epi32(j3, j2, j1, j0));
    const __m256d tie = _mm256_and_pd(
        _mm256_cmp_pd(tp, bt, _CMP_EQ_OQ),
        _mm256_and_pd(_mm256_cmp_pd(bj, zero, _CMP_GE_OQ), _mm256_cmp_pd(jj, bj, _CMP_LT_OQ)));
    const __m256d win = _mm256_or_pd(_mm256_cmp_pd(tp, bt, _CMP_LT_OQ), tie);
    bt = _mm256_blendv_pd(bt, tp, win);
    bj = _mm256_blendv_pd(bj, jj, win);
  }
  // Merge the lanes without branches (which lane wins is unpredictable): by (time, index),
  // a lane with nothing (index -1) after every index; two halving steps leave the earliest
  // in lane 0.
  const __m256d none = _mm256_set1_pd(2147483648.0);  // 2^31: after every index
  __m256d key = _mm256_blendv_pd(bj, none, _mm256_cmp_pd(bj, zero, _CMP_LT_OQ));
  auto fold = [&](__m256d t2, __m256d k2) __attribute__((target("avx2"))) {
    const __m256d win = _mm256_or_pd(
        _mm256_cmp_pd(t2, bt, _CMP_LT_OQ),
        _mm256_and_pd(_mm256_cmp_pd(t2, bt, _CMP_EQ_OQ), _mm256_cmp_pd(k2, key, _CMP_LT_OQ)));
    bt = _mm256_blendv_pd(bt, t2, win);
    key = _mm256_blendv_pd(key, k2, win);
  };
  fold(_mm256_permute2f128_pd(bt, bt, 1), _mm256_permute2f128_pd(key, key, 1));
  fold(_mm256_permute_pd(bt, 0x5), _mm256_permute_pd(key, 0x5));
  const double k0 = _mm256_cvtsd_f64(key);
  best_t = _mm256_cvtsd_f64(bt);
  best_j = k0 < 2147483648.0 ? static_cast<std::int32_t>(k0) : -1;
}

#endif

}  // namespace

ScanLevel scan_level(EngineTuning::Scan wanted) {
#if defined(LF_PAIR_AVX2)
  static const ScanLevel best = [] {  // what the CPU has (it does not change)
    __builtin_cpu_init();  // may run during static initialisation: do not rely on libgcc's order
    if (!__builtin_cpu_supports("avx2")) return ScanLevel::Scalar;
    if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
        __builtin_cpu_supports("avx512bw"))
      return ScanLevel::Avx512;
    return ScanLevel::Avx2;
  }();
  if (wanted == EngineTuning::Scan::Scalar) return ScanLevel::Scalar;
  if (wanted == EngineTuning::Scan::Avx2) return std::min(best, ScanLevel::Avx2);
  return best;
#else
  (void)wanted;
  return ScanLevel::Scalar;
#endif
}

void test_candidates(const Sphere* __restrict P, std::int32_t* cand, int nc,
                     const ScanFrame& f, double& best_t, std::int32_t& best_j) {
  if (nc <= 0) return;
  // most scans do not wrap (Wrap = false: no minimum-image code in the loop)
  const bool wrap = f.px || f.py || f.pz;
#if defined(LF_PAIR_AVX2)
  if (f.level != ScanLevel::Scalar) {
    (wrap ? test_avx2<true> : test_avx2<false>)(P, cand, nc, f, best_t, best_j);
    return;
  }
#endif
  (wrap ? test_scalar<true> : test_scalar<false>)(P, cand, nc, f, best_t, best_j);
}

}  // namespace lf::granular
