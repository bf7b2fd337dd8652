#pragma once
// The pair test of the scan (pair_prediction.cpp): the earliest contact, by (time, partner
// index), of one sphere with a batch of candidates. Internal to the engine.
//
// Candidates are compared by (time, partner index), a total order, so the result does not
// depend on the candidates' order, and each contact time is the same double as
// pair_contact() gives, whichever kernel runs.
#include <cstdint>

#include "granular/engine_tuning.hpp"
#include "granular/state.hpp"

namespace lf::granular {

// Which vector instructions the scan uses: the best the CPU has, or lower where the
// engine's tuning asks (EngineTuning::scan: "avx2" = AVX2 test with the plain gather,
// "scalar" = plain loops); every level gives the same trajectory
// (tests/granular/engine_tuning_test.cpp).
enum class ScanLevel { Scalar, Avx2, Avx512 };
ScanLevel scan_level(EngineTuning::Scan wanted);

// What the candidate test needs of the scanning sphere and the box: the sphere, gravity
// and the wrap descriptor of each axis (minimum image only where the stencil wraps).
struct ScanFrame {
  Sphere me;
  double tn, g, hg;
  bool px, py, pz;  // minimum image along x, y, z
  double Lx, Ly, Lz, hx, hy, hz;  // periodic lengths and their halves
  ScanLevel level;
};

// Fold candidates cand[0..nc) (no -1, not the scanning sphere; repeats allowed) into the
// running earliest (best_t, best_j); best_j = -1 means "nothing yet". cand[nc .. nc + 3)
// must exist: they are overwritten with padding.
void test_candidates(const Sphere* __restrict P, std::int32_t* cand, int nc,
                     const ScanFrame& f, double& best_t, std::int32_t& best_j);

}  // namespace lf::granular
