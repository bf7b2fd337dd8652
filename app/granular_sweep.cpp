// `leidenfrost granular sweep SWEEP.toml [--out DIR] [--workers N] [--json] [--dry-run]`
// `mpirun -n K leidenfrost granular sweep SWEEP.toml`: points spread over the K ranks.
// A thin layer over granular/sweep/ (plan, workers, resume, summary).
#include <cstdlib>
#include <memory>
#include <thread>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "app/commands.hpp"
#include "app/mpi_ranks.hpp"
#include "common/error.hpp"
#include "granular/sweep/sweep_runner.hpp"

namespace lf::app {

namespace {

struct SweepCliOptions {
  CommonOptions common;
  std::string file;
  std::string out;
  int workers = 0;
  bool dry_run = false;
  bool summary_only = false;
};

void sweep(const SweepCliOptions& o) {
  granular::sweep::Plan plan = granular::sweep::load_plan(o.file, o.common.sets);
  if (!o.out.empty()) plan.out_dir = o.out;
  if (o.workers < 0) throw InputError("--workers must be >= 0 (0: every core)");
  if (o.dry_run) {
    nlohmann::json pts = nlohmann::json::array();
    auto duration = [&](const granular::sweep::Point& p) {
      return plan.scene_of(p).real("run.duration");
    };
    for (const auto& p : plan.points) {
      nlohmann::json axes = nlohmann::json::object();
      for (const auto& a : p.axes) axes[a.key] = a.value;
      pts.push_back({{"name", p.name}, {"omega", p.omega}, {"boundary", p.boundary}, {"branch", p.branch()},
                     {"axes", axes}, {"seed", p.seed}, {"duration", duration(p)}, {"start_from", p.start_from}});
    }
    if (o.common.json) emit_json({{"points", pts}, {"out", plan.out_dir.string()}});
    else
      for (const auto& p : plan.points) {
        std::string axes;
        for (const auto& a : p.axes) axes += fmt::format(" {}={}", a.key, a.text);
        fmt::print("{} omega={} boundary={}{} seed={} duration={}{}\n", p.name, p.omega, p.boundary, axes, p.seed,
                   duration(p), p.start_from.empty() ? "" : " from=" + p.start_from);
      }
    return;
  }
  if (o.summary_only) {  // nothing to summarise is an input error, and leaves no file behind
    std::size_t done = 0;
    for (const auto& p : plan.points) {
      std::error_code ec;
      if (std::filesystem::exists(plan.out_dir / p.name / "result.json", ec)) ++done;
    }
    if (done == 0)
      throw InputError(fmt::format("--summary-only: none of the {} points of {} has finished in {} (no "
                                   "<point>/result.json there)",
                                   plan.points.size(), o.file, plan.out_dir.string()));
  }
  granular::sweep::SweepOptions so;
  so.tuning = engine_tuning_from_environment();
  so.workers = o.workers;
  so.quiet = o.common.quiet;
  so.summary_only = o.summary_only;
  // app/main.cpp initialises MPI when launched by mpirun (and finalises it)
  const MpiRanks mr = mpi_ranks();
  so.rank = mr.rank;
  so.ranks = mr.ranks;
  so.barrier = mr.barrier;
  if (so.workers == 0 && plan.workers == 0) so.workers = mr.default_workers;
  const granular::sweep::SweepOutcome res = granular::sweep::run_sweep(plan, so);
  if (res.interrupted)
    throw RunError(fmt::format("sweep interrupted; the points' checkpoints are in {}; run the same command "
                               "again to resume",
                               plan.out_dir.string()));
  if (so.rank != 0) return;
  nlohmann::json j = res.summary;
  j["ranks"] = so.ranks;
  j["run_here"] = res.run_here;
  j["skipped_here"] = res.skipped_here;
  j["resumed_here"] = res.resumed_here;
  spdlog::info("sweep: {} of {} points finished; summary in {}", j["finished"].get<std::size_t>(),
               j["points"].get<std::size_t>(), j["summary_csv"].get<std::string>());
  if (o.common.json) {
    emit_json(j);
  } else {
    for (const auto& [b, t] : j["transitions"].items()) {
      for (const char* reading : {"field", "time"})
        fmt::print("{} <C>_t read as {}: {} omega_c = {} (omega_1 = {}, omega_2 = {}, delta_omega {} {}); "
                   "<C>_t = A omega at {}\n",
                   b, reading, t[reading].value("step", false) ? "step" : "two-line", t[reading]["omega_c_lines"].dump(), t[reading]["omega_1"].dump(),
                   t[reading]["omega_2"].dump(), t[reading].value("step", false) ? "<=" : "=", t[reading]["delta_omega"].dump(), t[reading]["omega_cross"].dump());
      fmt::print("{}: eps from the {} omega_c = {}\n", b, t["eps_from"].get<std::string>(), t["omega_c_eps"].dump());
    }
    if (j.contains("continuation")) {
      const auto& c = j["continuation"];
      fmt::print("continuation {}: {} of {} points started from their neighbour's final state, discarding {} time "
                 "units each instead of {}: {} simulated time units fewer than fresh starts for the same "
                 "statistics\n",
                 c["direction"].get<std::string>(), c["continued_points"].get<std::size_t>(),
                 j["points"].get<std::size_t>(), c["transient_continued"].dump(), c["transient_fresh"].dump(),
                 c["time_units_saved"].dump());
    }
  }
}

}  // namespace

void register_granular_sweep(CLI::App& granular) {
  auto o = std::make_shared<SweepCliOptions>();
  auto* cmd = granular.add_subcommand("sweep", "run a sweep of scenes (sweep.axes x boundaries x omega x seeds)");
  cmd->add_option("sweep", o->file, "sweep file (TOML), e.g. configs/sweeps/narrow_ebc.toml")->required()
      ->type_name("SWEEP.toml");
  cmd->add_option("--out", o->out, "output directory (overrides sweep.out)")->type_name("DIR");
  cmd->add_option("--workers", o->workers, "points run at once on this machine (0: every core)");
  cmd->add_flag("--dry-run", o->dry_run, "list the points and their seeds, run nothing");
  cmd->add_flag("--summary-only", o->summary_only,
                "run nothing: summarise the points finished so far (the rest count as missing)");
  add_common_options(cmd, o->common, true);
  cmd->callback([o] { sweep(*o); });
}

}  // namespace lf::app
