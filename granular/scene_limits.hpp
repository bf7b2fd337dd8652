#pragma once
// Validate before work: every size a granular scene implies (spheres, cells, field and
// window bins, columns, memory, output bytes per time unit) is estimated from the scene
// alone, before anything is allocated, and checked against a stated limit. A scene over
// a limit is refused with InputError (exit 2) stating the estimate and the limit, in
// microseconds rather than after the work of building it.
#include <cstdint>
#include <string>
#include <vector>

#include "common/scene.hpp"

namespace lf::granular {

struct SceneSizes {
  double spheres = 0;
  double cells = 0;
  double field_bins = 0;   // (x, z) bins of the time-averaged fields and blocks
  double window_bins = 0;  // bins of one short-time window
  double columns = 0;
  double memory_bytes = 0;           // engine + observers, estimated
  double output_bytes_per_time = 0;  // RUN.h5 growth per time unit before compression
};

struct SceneLimits {
  double spheres = 1e8;      // the engine's own bound (int32 sphere indices with headroom)
  double cells = 2e8;        // as the cell grid checks (granular/init.cpp)
  double field_bins = 1e7;   // five double fields per bin in memory, twice over with blocks
  double window_bins = 1e6;  // one window row is appended per window
  double columns = 1e6;
  double memory_bytes = 0;   // 0: this machine's physical memory
  double output_bytes_per_time = 1e8;  // 100 MB per time unit: 10 TB for a paper-length run
};

SceneSizes estimate_scene_sizes(const Scene& scene);
// Throws InputError listing every estimate over its limit.
void check_scene_limits(const Scene& scene, SceneLimits limits = {});

}  // namespace lf::granular
