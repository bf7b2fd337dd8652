#pragma once
// A sweep: one base granular scene, run at every (boundary, omega, seed) point.
//
//   [sweep]
//   scene = "../granular/narrow_ebc.toml"   # relative to the sweep file
//   omega = [30.0, 31.0, 32.0]
//   boundaries = ["ebc"]                    # box.x_boundary of each point (empty: the scene's)
//   seeds = 1                               # seeds per (boundary, omega)
//   seed = 1                                # base seed: point seeds derive from it
//   duration = 2000.0                       # run.duration of each point (0: the scene's)
//   set = ["observe.column_dt=0.1"]         # extra settings for every point
//   out = "sweeps/narrow_ebc"               # output directory (relative to the working dir)
//   workers = 0                             # 0: every core
//   [sweep.near]                            # optional: points near the threshold
//   omega = [33.8, 33.85]                   # further frequencies (not in sweep.omega)
//   duration = 5000.0                       # their run.duration (0: sweep.duration)
//   seeds = 2                               # their seeds per (boundary, omega) (0: sweep.seeds)
//   [analysis]  min_occupancy, blocks, fit_hi, fit_lo, fast_ratio, noise_sigmas, hist_bins (as `granular analyze`)
//
// Point seeds: run.seed = SplitMix64 hash of (seed, boundary, omega, seed index), so a
// point's trajectory does not depend on the order, the number of workers or of MPI ranks.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "common/scene.hpp"
#include "granular/analysis/run_analysis.hpp"

namespace lf::granular::sweep {

const SceneSchema& sweep_schema();

struct Point {
  std::size_t index = 0;
  std::string boundary;
  double omega = 0;
  int seed_index = 0;
  std::uint64_t seed = 0;
  double duration = 0;  // run.duration of this point (0: the plan's)
  std::string name;  // directory of the point: "<boundary>_w<omega>_s<seed index>"
};

struct Plan {
  std::filesystem::path sweep_file;
  std::filesystem::path base_scene_file;
  std::string base_scene_text;  // the base scene file's text
  std::vector<Point> points;
  std::vector<std::string> sets;  // every point's extra settings (before its own)
  double duration = 0;            // 0: the base scene's run.duration
  std::filesystem::path out_dir;
  int workers = 0;
  analysis::AnalysisOptions analysis;
  double amplitude = 0.1;  // drive.amplitude of the base scene (for omega_c)

  // The resolved scene of a point (base + sets + boundary, omega, seed, duration).
  Scene scene_of(const Point& p) const;
};

// Load and validate a sweep file; `sets` are --set overrides of sweep.* / analysis.* keys.
// Throws InputError naming the file and key.
Plan load_plan(const std::filesystem::path& sweep_file, const std::vector<std::string>& sets = {});

std::uint64_t point_seed(std::uint64_t base, const std::string& boundary, double omega, int seed_index);

}  // namespace lf::granular::sweep
