#pragma once
// Running a sweep plan: points spread over MPI ranks (point i on rank i mod K) and, within
// a rank, over worker threads (one point -- one Simulation -- per worker at a time).
// Each point lives in OUT/<name>/: RUN.h5 (granular/runner.hpp), RUN.analysis.h5 and
// result.json (its summary row, written last and atomically: a point with result.json is
// finished). Started again, a sweep skips finished points, analyses complete runs that
// lack result.json, and resumes the others from their checkpoints (resume_run): nothing
// computed is lost. When every rank is done, rank 0 writes OUT/summary.csv,
// OUT/summary.h5 and OUT/transition.csv (see summary.hpp), and for a continuation sweep
// OUT/continuation.json (the simulated time its chains saved against fresh starts).
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "granular/engine_tuning.hpp"
#include "granular/sweep/sweep_plan.hpp"

namespace lf::granular::sweep {

struct SweepOptions {
  int workers = 0;  // 0: the plan's sweep.workers, and if that is 0 every core
  int rank = 0, ranks = 1;
  std::function<void()> barrier;  // MPI_Barrier under MPI; nothing otherwise
  bool quiet = true;
  EngineTuning tuning;  // every point's (granular/engine_tuning.hpp)
  // Run nothing: only the summary and transition table of the points finished so far (a
  // sweep still running elsewhere, or one stopped early). Unfinished points count as missing.
  bool summary_only = false;
};

struct SweepOutcome {
  std::size_t points = 0, run_here = 0, skipped_here = 0, resumed_here = 0, failed_here = 0;
  bool interrupted = false;
  nlohmann::json summary;  // rank 0: the summary (rows, transitions, files)
};

SweepOutcome run_sweep(const Plan& plan, const SweepOptions& opt);

// One point, as a worker does it (exposed for tests). Returns its result row.
nlohmann::json run_point(const Plan& plan, const Point& p, bool* interrupted = nullptr, bool* resumed = nullptr,
                         bool* skipped = nullptr, const EngineTuning& tuning = {});

}  // namespace lf::granular::sweep
