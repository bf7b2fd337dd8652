// `leidenfrost paper PLAN.toml [--profile quick|full] [--out DIR] [--run] [--dry-run --json]`:
// regenerate the paper's figures and the fidelity table from leidenfrost's own runs.
// `mpirun -n K leidenfrost paper PLAN.toml --run`: the sweep points spread over the K ranks.
// A thin layer over pipeline/ (plan, estimate, stages, report).
#include <memory>
#include <thread>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "app/commands.hpp"
#include "app/mpi_ranks.hpp"
#include "common/error.hpp"
#include "pipeline/cost.hpp"
#include "pipeline/paper_pipeline.hpp"

namespace lf::app {

namespace {

struct PaperCli {
  CommonOptions common;
  std::string file, profile, out;
  int workers = 0;
  bool run = false, partial = false, dry_run = false;
};

void paper(const PaperCli& o) {
  if (o.workers < 0) throw InputError("--workers must be >= 0 (0: the plan's plan.workers, else every core)");
  const pipeline::PaperPlan plan = pipeline::load_paper_plan(o.file, o.profile, o.common.sets, o.out);
  const MpiRanks mr = mpi_ranks();
  pipeline::PipelineOptions po;
  po.run = o.run;
  po.partial = o.partial;
  po.workers = o.workers > 0 ? o.workers : static_cast<int>(plan.scene.integer("plan.workers"));
  if (po.workers == 0) po.workers = mr.default_workers;
  po.rank = mr.rank;
  po.ranks = mr.ranks;
  po.barrier = mr.barrier;
  po.quiet = o.common.quiet;
  po.tuning = engine_tuning_from_environment();
  if (o.dry_run) {
    if (mr.rank != 0) return;
    const int w = (po.workers > 0 ? po.workers : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()))) *
                  mr.ranks;
    nlohmann::json j = pipeline::estimate_cost(plan, w);
    j["plan"] = plan.file.string();
    j["out"] = plan.out_dir.string();
    j["points"] = nlohmann::json::array();
    for (const auto& s : plan.sweeps)
      for (const auto& p : s.plan.points)
        j["points"].push_back({{"sweep", s.name}, {"name", p.name}, {"omega", p.omega}, {"boundary", p.boundary},
                               {"branch", p.branch()}, {"duration", s.plan.scene_of(p).real("run.duration")}});
    j["sh"] = nlohmann::json::array();
    for (const auto& s : plan.sh) j["sh"].push_back({{"name", s.name}, {"out", s.out.string()}});
    if (o.common.json) {
      emit_json(j);
      return;
    }
    for (const auto& s : j["sweeps"])
      fmt::print("{:24s} {:4d} points ({} finished), {:.3g} events, {:.3g} CPU-hours (rates from {})\n",
                 s["name"].get<std::string>(), s["points"].get<int>(), s["finished"].get<int>(),
                 s["events"].get<double>(), s["cpu_hours"].get<double>(), s["rates_from"].get<std::string>());
    fmt::print("total: {:.3g} events, {:.3g} CPU-hours, about {:.3g} h on {} worker(s); out {}\n",
               j["events"].get<double>(), j["cpu_hours"].get<double>(), j["wall_hours"].get<double>(), w,
               plan.out_dir.string());
    return;
  }
  const auto r = pipeline::run_paper(plan, po);
  if (mr.rank != 0) return;
  if (o.common.json) emit_json(r.summary);
  else fmt::print("{}\n", r.summary["report"].get<std::string>());
}

}  // namespace

void register_paper(CLI::App& app) {
  auto o = std::make_shared<PaperCli>();
  auto* cmd = app.add_subcommand(
      "paper", "regenerate the paper: every sweep a plan names, the continuum runs at the fitted parameters, "
               "and the report with its fidelity table");
  cmd->add_option("plan", o->file, "paper plan (configs/paper/*.toml)")->type_name("PLAN.toml")->required();
  cmd->add_option("--profile", o->profile, "quick (short runs, every figure) or full (default: plan.profile)")
      ->check(CLI::IsMember({"quick", "full"}));
  cmd->add_option("--out", o->out, "output directory (default out/paper/<profile>)")->type_name("DIR");
  cmd->add_flag("--run", o->run, "run the sweeps' unfinished points (without it an unfinished sweep is refused)");
  cmd->add_flag("--partial", o->partial, "without --run: report on the finished points of unfinished sweeps");
  cmd->add_flag("--dry-run", o->dry_run,
                "print the plan and its estimate (points, events, CPU-hours, wall hours) and do nothing");
  cmd->add_option("--workers", o->workers, "points at once on each rank (0: plan.workers, else every core)");
  cmd->add_option("--set", o->common.sets, "override a plan key: section.key=value (repeatable)")
      ->type_name("KEY=VALUE");
  add_common_options(cmd, o->common, /*scene=*/false);
  cmd->callback([o] { paper(*o); });
}

}  // namespace lf::app
