#pragma once
// One whole run as `leidenfrost granular run` does it, reusable by sweeps: build (or
// resume) the Simulation, attach the standard observers (standard_observers.hpp) and the
// caller's, run with a checkpoint every run.checkpoint_every time units and on
// SIGINT/SIGTERM, write OUT_DIR/RUN.h5 and return the JSON summary.
//
// RUN.h5 stays open for the run; each checkpoint (and the end) appends what the
// observers measured since the last one and writes the engine state, so its cost does
// not grow with the run's length:
//   /scene (resolved TOML), root attributes (provenance, "complete" = 0 or 1, "t"),
//   /events (counts by kind), /energy (series: t, kinetic, potential, floor_work,
//   dissipated), /final (state synchronised to the end: x y z vx vy vz, floor),
//   /<observer name> (each observer's flush(): series appended, fields overwritten),
//   /checkpoint (the whole engine state, format_version 2; /checkpoint/observers/<name>
//   each observer's save(); series_rows: each series' length at the checkpoint) and
//   /checkpoint_previous (the one before it).
// Every dataset carries the Fletcher32 checksum: a damaged checkpoint is refused on
// resume (InputError naming file and dataset), with word of an earlier good one.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/scene.hpp"
#include "granular/engine_tuning.hpp"
#include "granular/observer.hpp"

namespace lf::granular {

struct RunOptions {
  std::filesystem::path out_dir = ".";
  std::string file_name = "RUN.h5";
  std::optional<double> duration;  // end time of the run (overrides run.duration)
  bool quiet = true;               // no progress line
  bool check = false;              // force the checking mode on (else run.check)
  bool standard_observers = true;  // attach make_standard_observers(scene)
  EngineTuning tuning;             // how the engine runs (the same trajectory whatever it is)
  std::string checkpoint = "latest";  // resume_run: "latest" or "previous"
  // run_scene: start from the final state (/final) of this run file instead of run.init,
  // every sphere's height shifted by the difference of the two floors' heights (a
  // continuation sweep's point starts from its neighbour's end: sweep_plan.hpp). The file's
  // sphere count must be the scene's. Recorded in RUN.h5 as the root attributes
  // started_from and started_from_t.
  std::filesystem::path start_from;
};

struct RunResult {
  nlohmann::json summary;  // the --json summary (see docs/granular-engine.md)
  std::filesystem::path run_file;
  bool interrupted = false;  // stopped by SIGINT/SIGTERM; RUN.h5 holds a checkpoint
};

// A fresh run. `extra` observers are attached after the standard ones (not owned).
RunResult run_scene(const Scene& scene, const RunOptions& opt,
                    const std::vector<Observer*>& extra = {});
// Continue the run stored in `run_file` (a checkpoint written by run_scene) until
// opt.duration (or the stored run.duration), writing to opt.out_dir/opt.file_name
// (by default the same file). `sets` may change only run.* keys.
RunResult resume_run(const std::filesystem::path& run_file, const RunOptions& opt,
                     const std::vector<std::string>& sets = {},
                     const std::vector<Observer*>& extra = {});

// The summary of a Simulation in its current state (fields as in the --json output).
nlohmann::json run_summary(const class Simulation& sim, double wall_seconds, double t_start);

}  // namespace lf::granular
