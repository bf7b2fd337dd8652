#pragma once
// A sweep: one base granular scene, run at every (axes, boundary, omega, seed) point.
//
//   [sweep]
//   scene = "../granular/narrow_ebc.toml"   # relative to the sweep file
//   omega = [30.0, 31.0, 32.0]
//   boundaries = ["ebc"]                    # box.x_boundary of each point (empty: the scene's)
//   seeds = 1                               # seeds per (boundary, omega)
//   seed = 1                                # base seed: point seeds derive from it
//   duration = 2000.0                       # run.duration of each point (0: the scene's)
//   set = ["observe.column_dt=0.1"]         # extra settings for every point
//   axes = ["drive.amplitude = [0.1, 0.2]"] # further axes: any scalar scene key, with its values
//   continuation = "none"                   # or "up", "down", "both": see below
//   continued_transient = -1.0              # observe.transient of a continued point (-1: the scene's)
//   out = "sweeps/narrow_ebc"               # output directory (relative to the working dir)
//   workers = 0                             # 0: every core
//   [sweep.near]                            # optional: points near the threshold
//   omega = [33.8, 33.85]                   # further frequencies (not in sweep.omega)
//   duration = 5000.0                       # their run.duration (0: sweep.duration)
//   seeds = 2                               # their seeds per (boundary, omega) (0: sweep.seeds)
//   [analysis]  min_occupancy, blocks, fit_hi, fit_lo, fast_ratio, noise_sigmas, hist_bins (as `granular analyze`)
//
// Point seeds: run.seed = SplitMix64 hash of (seed, boundary, axes, omega, seed index), so a
// point's trajectory does not depend on the order, the number of workers or of MPI ranks.
// A sweep without axes hashes as before axes existed, so its finished points stay finished.
//
// Axes. Every point is one combination of the axes' values (their product, in the order
// given) with a boundary, an omega and a seed. The sweep's own keys are not axes: drive.omega
// (sweep.omega), box.x_boundary (sweep.boundaries), run.seed (sweep.seed, sweep.seeds) and
// run.duration (sweep.duration). A key in sweep.set cannot be an axis too. The points of one
// axes combination and boundary form a branch: the transition (omega_c, delta omega) is found
// per branch, and eps of a point is taken from its branch's omega_c (summary.hpp).
//
// Continuation. With sweep.continuation = "up" each point starts from the final state of the
// point of the next lower omega (of the same axes, boundary and seed index; the lowest starts
// from run.init), so it needs a shorter transient (sweep.continued_transient); "down" goes
// from the highest omega down; "both" makes both chains. The direction is part of the point's
// name ("ebc_up_w33.0000_s0") and of its branch ("ebc up"), so each direction gets its own
// <C>_t(omega) and omega_c, and hysteresis or metastability shows as two branches that differ.
// The points of one chain run one after the other; chains run in parallel.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/scene.hpp"
#include "granular/analysis/run_analysis.hpp"

namespace lf::granular::sweep {

const SceneSchema& sweep_schema();

// One value of one axis: the key, its TOML literal (exact: what the point's scene is given),
// its short text (directory names, branch labels) and its JSON value (the summary's column).
struct AxisValue {
  std::string key;
  std::string literal;
  std::string text;
  nlohmann::json value;
};

struct Point {
  std::size_t index = 0;
  std::vector<AxisValue> axes;  // one per axis of the plan, in the plan's order
  std::string boundary;
  std::string direction;   // "up" or "down" in a continuation sweep, else empty
  std::string start_from;  // the point whose final state this one starts from (empty: run.init)
  std::size_t chain = 0;   // the points of one chain run in order (a plain sweep: one point each)
  std::size_t step = 0;    // this point's place in its chain (0: the first, which starts from run.init)
  double omega = 0;
  int seed_index = 0;
  std::uint64_t seed = 0;
  double duration = 0;  // run.duration of this point (0: the plan's)
  std::string name;  // directory of the point: "[<key>-<value>_...]<boundary>_w<omega>_s<seed index>"
  // The transition's group: the boundary, then each axis as key=value ("ebc drive.amplitude=0.2").
  std::string branch() const;
};

struct Plan {
  std::filesystem::path sweep_file;
  std::filesystem::path base_scene_file;
  std::string base_scene_text;  // the base scene file's text
  std::vector<Point> points;
  std::vector<std::string> axis_keys;  // sweep.axes's keys, in order
  std::string continuation = "none";   // sweep.continuation
  double continued_transient = -1;     // observe.transient of a point with start_from (< 0: the scene's)
  std::size_t chains = 0;              // number of chains (a plain sweep: one per point)
  std::vector<std::string> sets;  // every point's extra settings (before its own)
  double duration = 0;            // 0: the base scene's run.duration
  std::filesystem::path out_dir;
  int workers = 0;
  analysis::AnalysisOptions analysis;
  std::string states_by = "boundary";  // analysis.states_by (state_order_parameter)
  double amplitude = 0.1;  // drive.amplitude of the base scene (for omega_c; an axis gives each branch its own)

  // The resolved scene of a point (base + sets + boundary, omega, seed, duration).
  Scene scene_of(const Point& p) const;
};

// Load and validate a sweep file; `sets` are --set overrides of sweep.* / analysis.* keys.
// Throws InputError naming the file and key.
Plan load_plan(const std::filesystem::path& sweep_file, const std::vector<std::string>& sets = {});

// `axes`: the point's axis values (none: the hash of a sweep without axes).
std::uint64_t point_seed(std::uint64_t base, const std::string& boundary, double omega, int seed_index,
                         const std::vector<AxisValue>& axes = {}, const std::string& direction = "");

}  // namespace lf::granular::sweep
