#pragma once
// How the engine runs, never what it computes: each choice gives the same trajectory bit
// for bit (tests/granular/engine_tuning_test.cpp compares them in process). The program
// sets it from the environment (app/engine_tuning.cpp: LF_PREGATHER, LF_PAIR_SCAN); the
// library reads no environment.
#include <cstdint>

namespace lf::granular {

struct EngineTuning {
  // Early loads of an event's data (granular/prefetcher.hpp): Auto turns them on where the
  // engine's data exceed a core's L2 cache, where they pay.
  enum class Prefetch : std::uint8_t { Auto, On, Off };
  Prefetch prefetch = Prefetch::Auto;
  // The highest instruction set the pair scan may use: Best = what the CPU has (AVX-512
  // gather, AVX2 test), Avx2 = AVX2 test with the plain gather, Scalar = plain loops.
  enum class Scan : std::uint8_t { Best, Avx2, Scalar };
  Scan scan = Scan::Best;
};

}  // namespace lf::granular
