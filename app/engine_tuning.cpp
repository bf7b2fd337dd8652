// The engine's tuning from the environment: the one place the program reads it.
//   LF_PREGATHER = on | off | auto   early loads of an event's data (default auto)
//   LF_PAIR_SCAN = best | avx2 | scalar   the pair scan's highest instruction set
// Each value gives the same trajectory bit for bit (tests/cli/granular_simd.sh); they
// exist for benchmarks and for that check.
#include <cstdlib>
#include <string_view>

#include <fmt/format.h>

#include "app/commands.hpp"
#include "common/error.hpp"

namespace lf::app {

granular::EngineTuning engine_tuning_from_environment() {
  granular::EngineTuning t;
  auto value = [](const char* name) -> std::string_view {
    const char* e = std::getenv(name);
    return e ? e : "";
  };
  const std::string_view pg = value("LF_PREGATHER"), scan = value("LF_PAIR_SCAN");
  if (pg == "on") t.prefetch = granular::EngineTuning::Prefetch::On;
  else if (pg == "off") t.prefetch = granular::EngineTuning::Prefetch::Off;
  else if (!pg.empty() && pg != "auto")
    throw InputError(fmt::format("LF_PREGATHER: '{}' is not on, off or auto", pg));
  if (scan == "scalar") t.scan = granular::EngineTuning::Scan::Scalar;
  else if (scan == "avx2") t.scan = granular::EngineTuning::Scan::Avx2;
  else if (!scan.empty() && scan != "best")
    throw InputError(fmt::format("LF_PAIR_SCAN: '{}' is not best, avx2 or scalar", scan));
  return t;
}

}  // namespace lf::app
