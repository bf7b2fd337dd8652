// Pair prediction: the earliest contact of a sphere with the spheres of the 27 cells
// around it (cells have edges >= 1 d, so no possible partner is farther).
//
// The candidates are gathered first and then tested in batches (pair_test.cpp), in a loop
// without data-dependent branches. The test's result does not depend on the candidates'
// order (a total order by time and index), so the gathers below, which list them in
// different orders, give the same trajectory bit for bit.
#include <algorithm>
#include <bit>

#if defined(__x86_64__)
#include <immintrin.h>
#define LF_GATHER_AVX512 1
#endif

#include "granular/pair_test.hpp"
#include "granular/simulation_impl.hpp"

namespace lf::granular {

namespace {

constexpr int kBatch = 64;  // candidates per test call; a gather step adds at most 8

// The cells around the scanning sphere (CellGrid::around of its coordinates).
struct Stencil {
  const CellGrid::Around *x, *y, *z;
};

Stencil stencil_of(const CellGrid& grid, const std::array<int, 3>& c) {
  return {&grid.around[0][c[0]], &grid.around[1][c[1]], &grid.around[2][c[2]]};
}

// Appends the members of a cell after its first two (cells with a third are rare).
template <class B>
void add_rest(B& b, const std::int32_t* __restrict next, std::int32_t second, std::int32_t i) {
  for (std::int32_t j = next[second]; j >= 0; j = next[j]) {
    b.cand[b.nc] = j;
    b.nc += j != i;
    b.flush_if_full();
  }
}

// Collects candidates and tests a batch when it is nearly full.
struct Batch {
  Batch(const Sphere* p, const ScanFrame& frame, double cut) : P(p), f(frame), bt(cut) {}
  const Sphere* __restrict P;
  const ScanFrame& f;
  double bt;  // pairs at or after `cut` (the sphere's other events) do not count
  std::int32_t bj = -1;
  int nc = 0;
  std::int32_t cand[kBatch + 8];
  void flush() {
    test_candidates(P, cand, nc, f, bt, bj);
    nc = 0;
  }
  void flush_if_full() {
    if (nc > kBatch - 8) flush();
  }
};

// Collects all candidates for a scan to come (Prefetcher::collect); gives up
// (overflow) where they would not fit, and the scan gathers them itself.
struct Collect {
  std::int32_t* cand;
  int nc = 0;
  bool overflow = false;
  void flush_if_full() {
    if (nc > Prefetcher::kMaxCandidates - 8) overflow = true, nc = 0;
  }
};

// One cell at a time: each cell's first two spheres come in one load (CellGrid::Head;
// -1 where fewer), stored without branching (a "none" or i itself is stored but not
// counted).
template <class B>
void gather_scalar(const CellGrid& grid, const Stencil& st, std::int32_t i, B& b) {
  const CellGrid::Head* __restrict head = grid.head.data();
  const std::uint8_t* __restrict more = grid.more.data();
  const std::int32_t* __restrict next = grid.next();
  for (int a = 0; a < st.z->n; ++a) {
    for (int r = 0; r < st.y->n; ++r) {
      const int row = (st.z->c[a] * grid.n[1] + st.y->c[r]) * grid.n[0];
      for (int c = 0; c < st.x->n; ++c) {
        const int id = row + st.x->c[c];
        const CellGrid::Head h = head[id];
        b.cand[b.nc] = h.first;
        b.nc += (h.first >= 0) & (h.first != i);
        b.cand[b.nc] = h.second;
        b.nc += (h.second >= 0) & (h.second != i);
        if (more[id]) add_rest(b, next, h.second, i);
        b.flush_if_full();
      }
    }
  }
}

#if defined(LF_GATHER_AVX512)
// A run of up to three consecutive cells at a time: their Heads (six indices) in one
// masked load, the valid ones (>= 0, not i) packed to the front in a register and stored
// whole (the buffer has room for eight). Nine rows of the stencil take nine to eighteen
// such steps where the plain gather takes 27 cells with two tests each.
template <class B>
__attribute__((target("avx512f,avx512vl,avx512bw"))) void gather_avx512(
    const CellGrid& grid, const Stencil& st, std::int32_t i, B& b) {
  const auto* __restrict head = reinterpret_cast<const std::int32_t*>(grid.head.data());
  const std::uint8_t* __restrict more = grid.more.data();
  const std::int32_t* __restrict next = grid.next();
  const __m256i me = _mm256_set1_epi32(i), zero = _mm256_setzero_si256();
  for (int a = 0; a < st.z->n; ++a) {
    for (int r = 0; r < st.y->n; ++r) {
      const int row = (st.z->c[a] * grid.n[1] + st.y->c[r]) * grid.n[0];
      for (int u = 0; u < st.x->runs; ++u) {
        const int id = row + st.x->run_start[u];
        const int len = st.x->run_len[u];
        const auto lanes = static_cast<__mmask8>((1u << (2 * len)) - 1u);
        const __m256i h = _mm256_maskz_loadu_epi32(lanes, head + 2 * id);
        const __mmask8 ok = _mm256_mask_cmpge_epi32_mask(lanes, h, zero) &
                            _mm256_mask_cmpneq_epi32_mask(lanes, h, me);
        _mm256_storeu_si256(reinterpret_cast<__m256i*>(b.cand + b.nc),
                           _mm256_maskz_compress_epi32(ok, h));
        b.nc += std::popcount(static_cast<unsigned>(ok));
        const __m128i m =
            _mm_maskz_loadu_epi8(static_cast<__mmask16>((1u << len) - 1u), more + id);
        if (_mm_test_epi8_mask(m, m)) {
          for (int k = 0; k < len; ++k)
            if (more[id + k]) add_rest(b, next, head[2 * (id + k) + 1], i);
        }
        b.flush_if_full();
      }
    }
  }
}
#endif

template <class B>
void gather(const CellGrid& grid, const Stencil& st, std::int32_t i, B& b, ScanLevel level) {
#if defined(LF_GATHER_AVX512)
  if (level == ScanLevel::Avx512) return gather_avx512(grid, st, i, b);
#endif
  (void)level;
  gather_scalar(grid, st, i, b);
}

}  // namespace

void Simulation::Impl::scan_pairs(std::int32_t i, const std::array<int, 3>& ci, double tn,
                                  double cut, double& best_t, std::int32_t& best_j) {
  ScanFrame f;
  f.me = s.p[i];
  f.tn = tn, f.g = cfg.g, f.hg = 0.5 * cfg.g;
  f.level = cfg.scan;
  // Minimum image only where the stencil wraps around (a sphere in the first or last cell
  // of a periodic dimension); elsewhere every candidate is within two cells and the
  // wrap would leave its separation as it is.
  auto wraps = [&](int d) {
    return cfg.wrap[d].periodic && (ci[d] == 0 || ci[d] == grid.n[d] - 1);
  };
  f.px = wraps(0), f.py = wraps(1), f.pz = wraps(2);
  f.Lx = cfg.wrap[0].length, f.Ly = cfg.wrap[1].length, f.Lz = cfg.wrap[2].length;
  f.hx = 0.5 * f.Lx, f.hy = 0.5 * f.Ly, f.hz = 0.5 * f.Lz;
  Batch b(s.p.data(), f, cut);
  if (Prefetcher::Gathered* got = prefetch.gathered(i, s.p[i].cell)) {
    test_candidates(s.p.data(), got->cand.data(), got->n, f, b.bt, b.bj);
  } else {
    gather(grid, stencil_of(grid, ci), i, b, cfg.scan);
    b.flush();
  }
  best_t = b.bt;
  best_j = b.bj;
}

void Prefetcher::collect(Gathered& slot, std::int32_t j, const State& s, const CellGrid& grid,
                        ScanLevel level) {
  Collect c{slot.cand.data()};
  gather(grid, stencil_of(grid, grid.coords(s.p[j].cell)), j, c, level);
  if (c.overflow) return;
  for (int k = 0; k < c.nc; ++k) __builtin_prefetch(&s.p[c.cand[k]]);
  slot.sphere = j;
  slot.cell = s.p[j].cell;
  slot.n = c.nc;
}

}  // namespace lf::granular
