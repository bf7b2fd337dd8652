#include "granular/sweep/sweep_runner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <fstream>
#include <map>
#include <mutex>
#include <thread>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "common/error.hpp"
#include "common/h5.hpp"
#include "common/interrupt.hpp"
#include "common/json_file.hpp"
#include "common/text_file.hpp"
#include "granular/analysis/run_analysis.hpp"
#include "granular/runner.hpp"
#include "granular/sweep/summary.hpp"

namespace lf::granular::sweep {

namespace fs = std::filesystem;

namespace {

// A run file that is complete and has reached the point's end time (a sweep started
// again with a longer sweep.duration extends its finished points from their checkpoints).
bool run_is_complete(const fs::path& run, double t_end) {
  try {
    H5Reader in(run);
    return in.attr_real("/", "complete") == 1.0 && in.attr_real("/", "t") >= t_end - 1e-9;
  } catch (const std::exception&) {
    return false;
  }
}

std::uint64_t total_events(const fs::path& run) {
  H5Reader in(run);
  std::uint64_t n = 0;
  for (const char* k : {"pair", "wall_x", "wall_y", "floor", "cell", "recheck"}) {
    const std::string p = std::string("/events/") + k;
    if (in.exists(p)) n += static_cast<std::uint64_t>(in.integer(p).at(0));
  }
  return n;
}

void write_json_atomic(const fs::path& p, const nlohmann::json& j) { write_text_atomic(p, j.dump(2) + "\n"); }

}  // namespace

nlohmann::json run_point(const Plan& plan, const Point& pt, bool* interrupted, bool* resumed, bool* skipped,
                         const EngineTuning& tuning) {
  const fs::path dir = plan.out_dir / pt.name;
  const fs::path run = dir / "RUN.h5", result = dir / "result.json";
  if (skipped) *skipped = false;
  if (resumed) *resumed = false;
  if (interrupted) *interrupted = false;
  Scene scene = plan.scene_of(pt);
  const double t_end = scene.real("run.duration");
  if (fs::exists(result)) {
    auto row = read_json_file(result);
    if (row.contains("t_end") && row["t_end"].is_number() && row["t_end"].get<double>() >= t_end - 1e-9) {
      if (skipped) *skipped = true;
      return row;
    }
    fs::remove(result);  // a shorter run than asked for now: extend it
  }
  fs::create_directories(dir);
  RunOptions ro;
  ro.out_dir = dir;
  ro.quiet = true;
  ro.tuning = tuning;
  double wall = 0;
  // wall time of earlier invocations (kept across resumes)
  const fs::path wall_file = dir / "wall_seconds";
  if (fs::exists(wall_file)) std::ifstream(wall_file) >> wall;
  if (!run_is_complete(run, t_end)) {
    RunResult res;
    if (scene.real("observe.xyz_every") > 0 && !scene.given("observe.xyz_file"))
      scene.set(fmt::format("observe.xyz_file=\"{}\"", (dir / "snapshots.xyz").string()));
    if (fs::exists(run)) {
      spdlog::info("sweep: {} resumes from its checkpoint", pt.name);
      ro.duration = t_end;
      try {
        res = resume_run(run, ro);
      } catch (const InputError& latest) {
        // An unattended sweep does not stop on a damaged newest checkpoint (a write killed
        // part-way can tear it, granular/runner.cpp): it goes back one interval when the
        // file's earlier checkpoint is whole, and stops with the first error when not.
        ro.checkpoint = "previous";
        try {
          res = resume_run(run, ro);
        } catch (const InputError&) {
          throw latest;
        }
        spdlog::warn("sweep: {}: {}; resumed from the previous checkpoint instead", pt.name, latest.what());
      }
      if (resumed) *resumed = true;
    } else if (!pt.start_from.empty()) {
      // a continuation: from the final state of the point before it in its chain, which the
      // chain's order has finished (run_sweep)
      const fs::path prev = plan.out_dir / pt.start_from / "RUN.h5";
      if (!fs::exists(plan.out_dir / pt.start_from / "result.json"))
        throw RunError(fmt::format("{} starts from {}, which has not finished", pt.name, pt.start_from));
      ro.start_from = prev;
      spdlog::info("sweep: {} starts from {}'s final state (omega = {}, {})", pt.name, pt.start_from, pt.omega,
                   pt.branch());
      res = run_scene(scene, ro);
    } else {
      spdlog::info("sweep: {} starts (omega = {}, {}, seed {})", pt.name, pt.omega, pt.branch(), pt.seed);
      res = run_scene(scene, ro);
    }
    wall += res.summary.value("wall_seconds", 0.0);
    std::ofstream(wall_file) << fmt::format("{:.17g}\n", wall);
    if (res.interrupted) {
      if (interrupted) *interrupted = true;
      return {};
    }
  }
  const auto a = analysis::analyze_run(run, plan.analysis);
  analysis::write_analysis(a, analysis::analysis_path_for(run));
  // the row: every scalar of the analysis (named as in common/summary_columns.hpp), then
  // the sweep's own bookkeeping
  nlohmann::json row = a.summary;
  row.update({{"omega", pt.omega},
              {"boundary", pt.boundary},
              {"seed", pt.seed},
              {"seed_index", pt.seed_index},
              {"name", pt.name},
              {"t_end", a.summary["t"]},
              {"wall_seconds", wall},
              {"events", total_events(run)}});
  // the point's axis values (summary.hpp: one column each) and its branch
  nlohmann::json axes = nlohmann::json::object();
  for (const auto& v : pt.axes) axes[v.key] = v.value;
  row["axes"] = axes;
  row["branch"] = pt.branch();
  row["direction"] = pt.direction;
  row["started_from"] = pt.start_from;
  write_json_atomic(result, row);
  return row;
}

SweepOutcome run_sweep(const Plan& plan, const SweepOptions& opt) {
  SweepOutcome out;
  out.points = plan.points.size();
  // the work is chains: a chain's points run in order, one after the other (a plain sweep
  // has one point per chain); chain c runs on rank c mod K
  std::map<std::size_t, std::vector<const Point*>> by_chain;
  for (const auto& p : plan.points)
    if (!opt.summary_only && static_cast<int>(p.chain % static_cast<std::size_t>(opt.ranks)) == opt.rank)
      by_chain[p.chain].push_back(&p);
  std::vector<std::vector<const Point*>> mine;
  for (auto& [c, pts] : by_chain) {
    // in the chain's order: each point after the one it starts from
    std::sort(pts.begin(), pts.end(), [](const Point* a, const Point* b) { return a->step < b->step; });
    mine.push_back(std::move(pts));
  }
  int workers = opt.workers > 0 ? opt.workers : plan.workers;
  if (workers <= 0) workers = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  workers = std::max(1, std::min<int>(workers, static_cast<int>(mine.size())));
  fs::create_directories(plan.out_dir);
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex m;
  std::vector<std::string> failures;
  auto work = [&] {
    while (!stop.load() && !interrupted()) {
      const std::size_t i = next.fetch_add(1);
      if (i >= mine.size()) return;
      for (const Point* pt : mine[i]) {
        if (stop.load() || interrupted()) return;
        bool intr = false, res = false, skip = false;
        try {
          run_point(plan, *pt, &intr, &res, &skip, opt.tuning);
          std::lock_guard lock(m);
          if (intr) {
            out.interrupted = true;
            stop = true;
          } else if (skip) {
            ++out.skipped_here;
          } else {
            ++out.run_here;
            if (res) ++out.resumed_here;
          }
        } catch (const std::exception& e) {
          std::lock_guard lock(m);
          ++out.failed_here;
          failures.push_back(fmt::format("{}: {}", pt->name, e.what()));
          spdlog::error("sweep: point {} failed: {}", pt->name, e.what());
          break;  // the rest of its chain starts from it
        }
        if (stop.load()) return;
      }
    }
  };
  std::size_t my_points = 0;
  for (const auto& c : mine) my_points += c.size();
  spdlog::info("sweep: rank {}/{} runs {} of {} points ({} chains) on {} workers", opt.rank, opt.ranks, my_points,
               plan.points.size(), mine.size(), workers);
  std::vector<std::thread> pool;
  for (int w = 1; w < workers; ++w) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  if (interrupted()) out.interrupted = true;
  if (opt.barrier) opt.barrier();
  if (opt.rank == 0) {
    std::vector<nlohmann::json> rows;
    std::size_t missing = 0;
    for (const auto& p : plan.points) {
      const fs::path r = plan.out_dir / p.name / "result.json";
      if (fs::exists(r)) rows.push_back(read_json_file(r));
      else ++missing;
    }
    out.summary = write_summary(rows, plan.amplitude, plan.out_dir, plan.states_by);
    // what continuation saves: each continued point discards continued_transient instead of
    // the scene's observe.transient
    if (plan.continuation != "none") {
      std::size_t continued = 0;
      double fresh = 0, saved = 0, cont = 0;
      for (const auto& p : plan.points) {
        const Scene sc = plan.scene_of(p);
        if (p.start_from.empty()) {
          fresh = sc.real("observe.transient");
          continue;
        }
        ++continued;
        cont = sc.real("observe.transient");
        Point as_fresh = p;
        as_fresh.start_from.clear();
        saved += plan.scene_of(as_fresh).real("observe.transient") - sc.real("observe.transient");
      }
      out.summary["continuation"] = {{"direction", plan.continuation},
                                     {"chains", plan.chains},
                                     {"continued_points", continued},
                                     {"transient_fresh", fresh},
                                     {"transient_continued", cont},
                                     {"time_units_saved", saved}};
      // beside the summary, for the report (which reads the summary's files, not this JSON)
      write_json_atomic(plan.out_dir / "continuation.json", out.summary["continuation"]);
    }
    out.summary["points"] = plan.points.size();
    out.summary["finished"] = rows.size();
    out.summary["missing"] = missing;
  }
  if (!failures.empty()) {
    std::string msg = "sweep: some points failed:";
    for (const auto& f : failures) msg += "\n  " + f;
    throw RunError(msg);
  }
  return out;
}

}  // namespace lf::granular::sweep
