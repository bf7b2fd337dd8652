#include "granular/sweep/sweep_plan.hpp"

#include <bit>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <algorithm>
#include <map>
#include <unordered_set>

#include <fmt/format.h>

#include "common/error.hpp"
#include "common/rng.hpp"
#include "granular/scene_schema.hpp"
#include "granular/sweep/sweep_axes.hpp"

namespace lf::granular::sweep {

namespace {
SceneSchema build() {
  SceneSchema s("sweep");
  s.string("sweep.scene", "", "base granular scene file (relative paths: to the sweep file's directory)");
  s.real_list("sweep.omega", {}, 0.0, 1e4, "sqrt(g/d)", "drive frequencies omega of the points");
  s.string_list("sweep.boundaries", {}, {"pbc", "ebc", "dbc"},
                "x boundaries of the points (empty: the base scene's box.x_boundary)");
  s.integer("sweep.seeds", 1, 1, 100000, "independent seeds per (boundary, omega)");
  s.integer("sweep.seed", 1, 0, 9223372036854775807LL, "base seed: each point's run.seed derives from it");
  s.real("sweep.duration", 0.0, 0.0, 1e12, "sqrt(d/g)", "run.duration of every point (0: the scene's)");
  s.real_list("sweep.near.omega", {}, 0.0, 1e4, "sqrt(g/d)",
              "further frequencies, near the threshold, whose points run longer and with more seeds");
  s.real("sweep.near.duration", 0.0, 0.0, 1e12, "sqrt(d/g)", "run.duration of the near points (0: sweep.duration)");
  s.integer("sweep.near.seeds", 0, 0, 100000, "seeds per (boundary, omega) of the near points (0: sweep.seeds)");
  s.string_list("sweep.set", {}, {}, "extra key=value settings applied to every point's scene");
  s.string_list("sweep.axes", {}, {},
                "further axes, each \"KEY = [VALUE, ...]\" over one scalar scene key: the points are their "
                "product with the boundaries, frequencies and seeds; one branch (omega_c, delta omega) per "
                "combination and boundary");
  s.choice("sweep.continuation", "none", {"none", "up", "down", "both"},
           "each point starts from the final state of its neighbour in omega: up (from the next lower omega), "
           "down (from the next higher), both (two chains); none: every point from run.init");
  s.real("sweep.continued_transient", -1.0, -1.0, 1e12, "sqrt(d/g)",
         "observe.transient of a point that starts from its neighbour's final state (-1: the scene's)");
  s.string("sweep.out", "sweep", "output directory (relative: to the working directory)");
  s.integer("sweep.workers", 0, 0, 4096, "simultaneous points on this machine (0: every core)");
  s.real("analysis.min_occupancy", 0.1, 0.0, 1e6, "1",
         "bins used by C and F_v: mean particles per bin and sample >= this");
  s.integer("analysis.blocks", 5, 1, 1000, "blocks for the errors of C, tau_v, k_c, S_m");
  s.real("analysis.fit_hi", 0.5, 1e-6, 1.0, "1", "tau_v fit window starts where F_v drops below this");
  s.real("analysis.fit_lo", 0.005, 1e-6, 1.0, "1",
         "tau_v fit window ends before F_v drops below this (or below noise_sigmas x its noise)");
  s.real("analysis.tail_excess", 0.1, 0.0, 10.0, "1",
         "tau_v fit window skips the quick initial decay: lags where F_v exceeds the fitted tail by this fraction");
  s.real("analysis.noise_sigmas", 3.0, 0.0, 100.0, "1",
         "tau_v fit window ends where F_v falls below this many noise rms (of its upper half of lags)");
  s.real("analysis.k_max", 0.1, 0.0, 1e3, "1/d", "k_c is searched in 0 < k <= k_max (0: every mode)");
  s.real("analysis.k_min", 0.0, 0.0, 1e3, "1/d",
         "k_c is searched from k_min (0: 1/(4 l_x)); the paper's k_c is the position of \"a narrow peak at k ~ "
         "0.02\", which a slower, longer mode can outgrow in a wide box");
  s.integer("analysis.hist_bins", 40, 1, 100000, "bins of the A_c histogram");
  s.real("analysis.c_window_periods", 5.0, 0.0, 1e6, "periods",
         "C(t) is taken on short-time fields of this many drive periods (the stored windows merged; the paper's "
         "Fig. fig:FluctuatingConvection: 5)");
  s.choice("analysis.states_by", "boundary", {"boundary", "C_star", "S_m"},
           "the order parameter that tells a run with rolls from one without (transition.hpp): boundary: C* with "
           "walls, S_m with periodic x (where narrow rolls drift); C_star or S_m for every branch");
  s.choice("analysis.velocity_field", "column_mean", {"column_mean", "flux", "height"},
           "which v_z(x, t) A_c reads: column means, column flux n v_z / (N/N_x), or the short-time field at "
           "the height of C (docs/observables.md)");
  return s;
}

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  if (!in) throw InputError(fmt::format("cannot read scene file '{}'", p.string()));
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
}  // namespace

const SceneSchema& sweep_schema() {
  static const SceneSchema s = build();
  return s;
}

std::uint64_t point_seed(std::uint64_t base, const std::string& boundary, double omega, int seed_index,
                         const std::vector<AxisValue>& axes, const std::string& direction) {
  std::uint64_t h = base;
  std::uint64_t x = Rng::splitmix64(h);
  auto mix = [&](const std::string& s) {
    for (char c : s) {
      h = x ^ static_cast<unsigned char>(c);
      x = Rng::splitmix64(h);
    }
  };
  mix(boundary);
  if (!direction.empty()) mix("\x1e" + direction);  // none: the hash of a sweep without continuation
  // each axis as "key=literal", separated so that ("a", "bc") and ("ab", "c") differ
  for (const auto& a : axes) mix("\x1f" + a.key + "=" + a.literal);
  h = x ^ std::bit_cast<std::uint64_t>(omega);
  x = Rng::splitmix64(h);
  h = x ^ static_cast<std::uint64_t>(seed_index);
  x = Rng::splitmix64(h);
  return x >> 1;  // run.seed is a non-negative int64
}

Plan load_plan(const std::filesystem::path& file, const std::vector<std::string>& sets) {
  if (std::error_code ec; !std::filesystem::exists(file, ec)) throw InputError(fmt::format("no such sweep file '{}'", file.string()));
  const Scene s = Scene::load(sweep_schema(), file, sets);
  Plan p;
  p.sweep_file = file;
  const std::string sc = s.str("sweep.scene");
  if (sc.empty()) throw InputError(fmt::format("{}: sweep.scene (the base granular scene file) is required", file.string()));
  p.base_scene_file = std::filesystem::path(sc).is_absolute() ? std::filesystem::path(sc) : file.parent_path() / sc;
  if (std::error_code ec; !std::filesystem::exists(p.base_scene_file, ec))
    throw InputError(fmt::format("{}: sweep.scene = '{}': no such file '{}'", file.string(), sc,
                                 p.base_scene_file.string()));
  p.base_scene_text = read_text(p.base_scene_file);
  p.sets = s.string_list("sweep.set");
  p.duration = s.real("sweep.duration");
  p.out_dir = s.str("sweep.out");
  p.workers = static_cast<int>(s.integer("sweep.workers"));
  p.analysis.min_occupancy = s.real("analysis.min_occupancy");
  p.analysis.blocks = static_cast<int>(s.integer("analysis.blocks"));
  p.analysis.fit_hi = s.real("analysis.fit_hi");
  p.analysis.fit_lo = s.real("analysis.fit_lo");
  p.analysis.tail_excess = s.real("analysis.tail_excess");
  p.analysis.noise_sigmas = s.real("analysis.noise_sigmas");
  p.analysis.k_max = s.real("analysis.k_max");
  p.analysis.k_min = s.real("analysis.k_min");
  p.states_by = s.str("analysis.states_by");
  if (p.analysis.k_max > 0 && !(p.analysis.k_min < p.analysis.k_max))
    throw InputError(fmt::format("{}: analysis.k_min = {} must be below analysis.k_max = {}", file.string(),
                                 p.analysis.k_min, p.analysis.k_max));
  p.analysis.hist_bins = static_cast<int>(s.integer("analysis.hist_bins"));
  p.analysis.velocity_field = analysis::velocity_field_from_name(s.str("analysis.velocity_field"));
  p.analysis.c_window_periods = s.real("analysis.c_window_periods");
  if (!(p.analysis.fit_lo < p.analysis.fit_hi))
    throw InputError(fmt::format("{}: analysis.fit_lo must be below analysis.fit_hi", file.string()));
  // validate the base scene with the sets once (names the bad key early)
  const Scene base = Scene::parse(granular_schema(), p.base_scene_text, p.base_scene_file.string(), p.sets);
  p.amplitude = base.real("drive.amplitude");
  std::vector<std::string> bcs = s.string_list("sweep.boundaries");
  if (bcs.empty()) bcs.push_back(base.str("box.x_boundary"));
  const std::vector<Axis> axes = parse_axes(s.string_list("sweep.axes"), p.sets, file.string());
  double combinations = 1;
  for (const auto& a : axes) {
    p.axis_keys.push_back(a.key);
    combinations *= static_cast<double>(a.values.size());
  }
  const auto& omegas = s.real_list("sweep.omega");
  const auto& near = s.real_list("sweep.near.omega");
  if (omegas.empty() && near.empty())
    throw InputError(fmt::format("{}: sweep.omega must list at least one frequency", file.string()));
  const int nseeds = static_cast<int>(s.integer("sweep.seeds"));
  const int near_seeds = s.integer("sweep.near.seeds") > 0 ? static_cast<int>(s.integer("sweep.near.seeds")) : nseeds;
  const double near_duration = s.real("sweep.near.duration");
  const auto base_seed = static_cast<std::uint64_t>(s.integer("sweep.seed"));
  // The size is checked before any point is made (the plans fuzz target found 7720 seeds at 9
  // frequencies, 69 480 points, taking over a minute in the quadratic duplicate check that was
  // here; 1e5 seeds at a few hundred frequencies would be 1e8 points). A million points is far
  // beyond any sweep this program could run: the paper's take about a hundred.
  constexpr double kMaxPoints = 1e6;
  const double points = combinations * static_cast<double>(bcs.size()) *
                        (static_cast<double>(omegas.size()) * nseeds + static_cast<double>(near.size()) * near_seeds);
  if (points > kMaxPoints)
    throw InputError(fmt::format("{}: the sweep has {:.0f} points ({:.0f} axes combinations x {} boundaries x ({} omega "
                                 "x {} seeds + {} near omega x {} seeds)), more than the limit of {:.0f}",
                                 file.string(), points, combinations, bcs.size(), omegas.size(), nseeds, near.size(),
                                 near_seeds, kMaxPoints));
  p.points.reserve(static_cast<std::size_t>(points));
  // Near points differ only in duration and seed count: their seeds come from the same hash,
  // so moving a frequency between the lists keeps its trajectories.
  p.continuation = s.str("sweep.continuation");
  p.continued_transient = s.real("sweep.continued_transient");
  std::vector<std::string> directions{""};
  if (p.continuation == "up" || p.continuation == "down") directions = {p.continuation};
  if (p.continuation == "both") directions = {"up", "down"};
  constexpr std::size_t kMaxName = 240;
  auto add = [&](const std::vector<AxisValue>& combo, const std::string& b, const std::string& dir, double w,
                 int seeds, double duration) {
    std::string prefix;
    for (const auto& a : combo) prefix += fmt::format("{}-{}_", a.key, a.text);
    for (int k = 0; k < seeds; ++k) {
      Point pt;
      pt.index = p.points.size();
      pt.axes = combo;
      pt.boundary = b;
      pt.direction = dir;
      pt.omega = w;
      pt.seed_index = k;
      pt.seed = point_seed(base_seed, b, w, k, combo, dir);
      pt.duration = duration;
      pt.name = fmt::format("{}{}{}_w{:.4f}_s{}", prefix, b, dir.empty() ? "" : "_" + dir, w, k);
      // a file name has at most 255 bytes on the usual file systems; refuse here, not when
      // the point's directory cannot be made
      if (pt.name.size() > kMaxName)
        throw InputError(fmt::format("{}: point directory '{}' is {} bytes long, more than the limit of {}: give "
                                     "fewer or shorter sweep.axes values",
                                     file.string(), pt.name, pt.name.size(), kMaxName));
      p.points.push_back(pt);
    }
  };
  const double n_dirs = static_cast<double>(directions.size());
  if (points * n_dirs > kMaxPoints)
    throw InputError(fmt::format("{}: the sweep has {:.0f} points with its {} continuation chains, more than the "
                                 "limit of {:.0f}",
                                 file.string(), points * n_dirs, p.continuation, kMaxPoints));
  for (const auto& combo : axis_combinations(axes))
    for (const auto& b : bcs)
      for (const auto& dir : directions) {
        const std::size_t first = p.points.size();
        for (double w : omegas) add(combo, b, dir, w, nseeds, 0.0);
        for (double w : near) add(combo, b, dir, w, near_seeds, near_duration);
        if (dir.empty()) {
          for (std::size_t i = first; i < p.points.size(); ++i) p.points[i].chain = p.chains++;
          continue;
        }
        // one chain per seed index, in omega order (down: from the top); each point starts
        // from the one before it in its chain
        std::map<int, std::vector<std::size_t>> by_seed;
        for (std::size_t i = first; i < p.points.size(); ++i) by_seed[p.points[i].seed_index].push_back(i);
        for (auto& [k, idx] : by_seed) {
          std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t c) {
            return dir == "up" ? p.points[a].omega < p.points[c].omega : p.points[a].omega > p.points[c].omega;
          });
          for (std::size_t j = 0; j < idx.size(); ++j) {
            p.points[idx[j]].chain = p.chains;
            p.points[idx[j]].step = j;
            if (j > 0) p.points[idx[j]].start_from = p.points[idx[j - 1]].name;
          }
          ++p.chains;
        }
      }
  std::unordered_set<std::string> names;
  names.reserve(p.points.size());
  for (const auto& pt : p.points)
    if (!names.insert(pt.name).second)
      throw InputError(fmt::format("{}: point '{}' appears twice (an omega repeated, or in both sweep.omega and "
                                   "sweep.near.omega?)",
                                   file.string(), pt.name));
  return p;
}

std::string Point::branch() const {
  std::string b = boundary + (direction.empty() ? "" : " " + direction);
  for (const auto& a : axes) b += fmt::format(" {}={}", a.key, a.text);
  return b;
}

Scene Plan::scene_of(const Point& pt) const {
  std::vector<std::string> all = sets;
  for (const auto& a : pt.axes) all.push_back(a.key + "=" + a.literal);
  all.push_back(fmt::format("box.x_boundary=\"{}\"", pt.boundary));
  all.push_back("drive.omega=" + toml_real(pt.omega));
  all.push_back(fmt::format("run.seed={}", pt.seed));
  const double d = pt.duration > 0 ? pt.duration : duration;
  if (d > 0) all.push_back("run.duration=" + toml_real(d));
  if (!pt.start_from.empty() && continued_transient >= 0)
    all.push_back("observe.transient=" + toml_real(continued_transient));
  return Scene::parse(granular_schema(), base_scene_text, base_scene_file.string(), all);
}

}  // namespace lf::granular::sweep
