#include "pipeline/paper_pipeline.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <thread>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "common/block_average.hpp"
#include "common/error.hpp"
#include "common/interrupt.hpp"
#include "common/json_file.hpp"
#include "common/provenance.hpp"
#include "common/text_file.hpp"
#include "continuum/langevin/run.hpp"
#include "continuum/langevin/scene_schema.hpp"
#include "continuum/sh/run.hpp"
#include "fitting/data_table.hpp"
#include "fitting/fit_summary.hpp"
#include "fitting/report/report.hpp"
#include "fitting/report/scene_schema.hpp"
#include "fitting/samples.hpp"
#include "granular/sweep/sweep_runner.hpp"
#include "pipeline/cost.hpp"

namespace lf::pipeline {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// A finished sweep point, with what its sweep's summary says of it.
struct Finished {
  std::string sweep, name, branch, boundary;
  fs::path dir;
  double omega = 0, eps = 0, lx = 0, t_end = 0;
  std::size_t branch_points = 0;  // finished points of its branch
  bool eps_proxy = false;         // eps from the branch's median omega: the sweep found no omega_c
};

std::string point_key(const std::string& branch, double omega, int seed_index) {
  return fmt::format("{}|{:.9g}|{}", branch, omega, seed_index);
}

// The finished points of a sweep, matched to the summary.csv rows rank 0 wrote.
std::vector<Finished> finished_points(const SweepStage& s) {
  const fs::path csv = s.plan.out_dir / "summary.csv";
  std::error_code ec;
  if (!fs::exists(csv, ec)) return {};
  const auto t = fitting::DataTable::load(csv);
  std::map<std::string, const granular::sweep::Point*> by_key;
  for (const auto& p : s.plan.points) by_key[point_key(p.branch(), p.omega, p.seed_index)] = &p;
  const char* bkey = t.has_text("branch") ? "branch" : "boundary";
  std::vector<Finished> out;
  const auto omega = t.col("omega"), eps = t.col_or_nan("eps"), seed = t.col_or_nan("seed_index"),
             lx = t.col_or_nan("lx"), tend = t.col_or_nan("t");
  for (std::size_t i = 0; i < t.rows(); ++i) {
    const std::string br = t.text(bkey)[i];
    const int si = std::isfinite(seed[i]) ? static_cast<int>(seed[i]) : 0;
    const auto it = by_key.find(point_key(br, omega[i], si));
    if (it == by_key.end()) continue;  // a row of a point this profile does not have
    Finished f{.sweep = s.name, .name = it->second->name, .branch = br, .boundary = it->second->boundary,
               .dir = s.plan.out_dir / it->second->name, .omega = omega[i], .eps = eps[i],
               .lx = std::isfinite(lx[i]) ? lx[i] : s.plan.scene_of(*it->second).real("box.lx"),
               .t_end = tend[i]};
    out.push_back(f);
  }
  std::map<std::string, std::vector<double>> omegas, finite_eps;
  for (const auto& f : out) {
    omegas[f.branch].push_back(f.omega);
    if (std::isfinite(f.eps)) finite_eps[f.branch].push_back(f.eps);
  }
  for (auto& f : out) {
    f.branch_points = omegas[f.branch].size();
    // A branch whose transition was not found (too short, or all on one side) still gets its
    // points chosen: by the distance from its median omega, and the choice says so.
    if (finite_eps[f.branch].empty()) {
      auto w = omegas[f.branch];
      std::sort(w.begin(), w.end());
      const double mid = w[w.size() / 2];
      f.eps = (f.omega - mid) / mid;
      f.eps_proxy = true;
    }
  }
  return out;
}

std::string list_literal(const std::vector<std::string>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + toml_string(v[i]);
  return s + "]";
}

// One continuum run, done by one rank: skipped when its output exists (each is written as
// OUT.partial and renamed when complete) and holds the scene this job would run: a changed
// scene (the SH file edited, a P_s point's samples re-analysed and so another MLE) runs again
// over it instead of being reported from the old parameters.
struct ContinuumJob {
  std::string kind, label;
  fs::path out;
  std::function<void()> run;
  std::string scene_toml;  // the resolved scene (Scene::to_toml) the output must hold
};

// A resolved scene without its `threads = ...` lines: the thread count does not change a
// run's result (every run gives the same output whatever the thread count), so a restart
// with other workers does not make an output stale.
std::string without_threads(const std::string& toml) {
  std::string out, line;
  for (std::size_t i = 0; i < toml.size();) {
    const std::size_t e = std::min(toml.find('\n', i), toml.size());
    line = toml.substr(i, e - i);
    if (line.rfind("threads = ", 0) != 0) out += line + "\n";
    i = e + 1;
  }
  return out;
}

// "done", "stale" (exists with another scene, or unreadable) or "absent"
std::string continuum_state(const ContinuumJob& j) {
  std::error_code ec;
  if (!fs::exists(j.out, ec)) return "absent";
  try {
    return without_threads(read_scene_text(j.out.string())) == without_threads(j.scene_toml) ? "done" : "stale";
  } catch (const std::exception&) {
    return "stale";
  }
}

// The Langevin ensemble at a P_s point's maximum-likelihood parameters, or why there is none.
// The MLE (eps', D') belongs to the raw A_c; the ensemble runs it in units of the fit's own
// scale s (quintic eps'/s^4, sigma'/s^6; cubic eps'/s^2, eta'/s^4: the families are closed
// under r = s r', fitting/likelihood.hpp), with the model the likelihood prefers.
std::optional<std::vector<std::string>> langevin_sets(const Finished& f, const PaperPlan& plan, int threads,
                                                      std::string* why) {
  fitting::SampleFits fits;
  try {
    const auto samples = fitting::load_samples({(f.dir / "RUN.analysis.h5").string(), "A_c"});
    fits = fitting::fit_sample_models(samples, {stationary::Model::Cubic, stationary::Model::Quintic}, f.name,
                                      effective_samples(samples));
  } catch (const InputError& e) {
    *why = e.what();
    return std::nullopt;
  }
  const auto it = std::find_if(fits.fits.begin(), fits.fits.end(),
                               [&](const auto& x) { return stationary::name(x.model) == fits.preferred; });
  if (fits.preferred.empty() || it == fits.fits.end()) {
    *why = "no maximum-likelihood fit of its A_c samples";
    return std::nullopt;
  }
  const int m = it->model == stationary::Model::Quintic ? 2 : 1;
  const double eps = it->eps / std::pow(it->scale, 2 * m), D = it->D / std::pow(it->scale, 2 * m + 2);
  if (!(std::abs(eps) <= 1.0) || !(D >= 1e-10 && D <= 1.0)) {
    *why = fmt::format("its MLE in the fit's units (eps = {:.3g}, D = {:.3g}) is outside the ensemble's range", eps, D);
    return std::nullopt;
  }
  const Scene& ps = plan.scene;
  return std::vector<std::string>{
      "model.name=" + toml_string(fits.preferred),
      "model.eps=" + toml_real(eps),
      "model.D=" + toml_real(D),
      "run.scheme=\"split\"",
      "run.dt=" + toml_real(ps.real("langevin.dt")),
      "run.time=" + toml_real(plan.langevin_time),
      fmt::format("run.realisations={}", plan.langevin_realisations),
      fmt::format("run.seed={}", ps.integer("langevin.seed")),
      fmt::format("run.threads={}", std::max(1, threads))};
}

}  // namespace

std::vector<std::size_t> nearest_by_eps(const std::vector<double>& eps, const std::vector<std::string>& branch,
                                        const std::vector<double>& targets) {
  std::vector<std::size_t> out;
  std::set<std::string> branches(branch.begin(), branch.end());
  for (const auto& b : branches) {
    std::set<std::size_t> taken;
    for (double target : targets) {
      std::size_t best = eps.size();
      for (std::size_t i = 0; i < eps.size(); ++i) {
        if (branch[i] != b || !std::isfinite(eps[i]) || taken.count(i)) continue;
        if (best == eps.size() || std::abs(eps[i] - target) < std::abs(eps[best] - target)) best = i;
      }
      if (best < eps.size()) {
        taken.insert(best);
        out.push_back(best);
      }
    }
  }
  return out;
}

PipelineOutcome run_paper(const PaperPlan& plan, const PipelineOptions& opt) {
  PipelineOutcome outcome;
  const auto barrier = [&] {
    if (opt.barrier) opt.barrier();
  };
  int workers = opt.workers > 0 ? opt.workers : static_cast<int>(plan.scene.integer("plan.workers"));
  if (workers <= 0) workers = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const fs::path out = plan.out_dir;

  // the estimate, before any work (rank 0 records it; the first one is kept)
  const json estimate = estimate_cost(plan, workers * opt.ranks);
  // an unfinished sweep is refused before anything is written
  for (std::size_t i = 0; i < plan.sweeps.size() && !opt.run; ++i) {
    const auto& s = plan.sweeps[i];
    const auto remaining = estimate["sweeps"][i]["remaining"].get<std::size_t>();
    const auto finished = estimate["sweeps"][i]["finished"].get<std::size_t>();
    if (remaining > 0 && (!opt.partial || finished == 0))
      throw InputError(fmt::format("{}: sweep '{}' ({}) has {} of its {} points unfinished in {}: give --run to "
                                   "run them{}",
                                   plan.file.string(), s.name, s.file.string(), remaining, s.plan.points.size(),
                                   s.plan.out_dir.string(),
                                   finished > 0 ? ", or --partial to report on the finished ones" : ""));
  }
  fs::create_directories(out);
  json cost = try_read_json_file(out / "cost.json").value_or(json::object());
  if (opt.rank == 0) {
    if (!cost.contains("first_estimate")) cost["first_estimate"] = estimate;
    cost["estimate"] = estimate;
    write_text_atomic(out / "cost.json", cost.dump(2) + "\n");
    spdlog::info("paper ({} profile): {} sweep(s), {:.3g} events left, {:.3g} CPU-hours, about {:.3g} h on {} "
                 "worker(s)",
                 plan.profile, plan.sweeps.size(), estimate["events"].get<double>(),
                 estimate["cpu_hours"].get<double>(), estimate["wall_hours"].get<double>(), workers * opt.ranks);
  }

  // 1. the sweeps
  for (std::size_t i = 0; i < plan.sweeps.size(); ++i) {
    const auto& s = plan.sweeps[i];
    const auto& es = estimate["sweeps"][i];
    const auto remaining = es["remaining"].get<std::size_t>(), finished = es["finished"].get<std::size_t>();
    granular::sweep::SweepOptions so;
    so.workers = workers;
    so.rank = opt.rank;
    so.ranks = opt.ranks;
    so.barrier = opt.barrier;
    so.quiet = opt.quiet;
    so.tuning = opt.tuning;
    if (remaining > 0 && !opt.run) so.summary_only = true;  // --partial (refused above otherwise)
    if (remaining == 0) so.summary_only = true;  // only its summary, written again
    if (opt.rank == 0)
      spdlog::info("paper: sweep {} ({} points, {} finished){}", s.name, s.plan.points.size(), finished,
                   so.summary_only ? "" : ": running the rest");
    const auto res = granular::sweep::run_sweep(s.plan, so);
    if (res.interrupted) {
      throw RunError(fmt::format("paper: interrupted in sweep '{}'; the finished points and the checkpoints are "
                                 "in {}: the same command resumes",
                                 s.name, s.plan.out_dir.string()));
    }
  }
  barrier();  // rank 0 has written every summary

  // 2. the points the figures show
  const Scene& ps = plan.scene;
  std::vector<Finished> all;
  for (const auto& s : plan.sweeps) {
    auto f = finished_points(s);
    all.insert(all.end(), f.begin(), f.end());
  }
  // a branch of two points or more is a sweep; a single run (the n(x,t) widths) is not
  std::vector<const Finished*> swept;
  for (const auto& f : all)
    if (f.branch_points >= 2) swept.push_back(&f);
  // first_only: from the plan's first sweep and its first branch only (the paper draws the
  // fields and F_v "in the narrow system", "for several omega and EBC in the narrow container")
  auto choose = [&](const std::vector<double>& targets, bool first_only = false) {
    const std::string first = swept.empty() ? "" : swept.front()->sweep + "/" + swept.front()->branch;
    std::vector<const Finished*> pool;
    std::vector<double> eps;
    std::vector<std::string> br;
    for (const auto* f : swept) {
      const std::string b = f->sweep + "/" + f->branch;
      if (first_only && b != first) continue;
      pool.push_back(f);
      eps.push_back(f->eps);
      br.push_back(b);
    }
    std::vector<const Finished*> c;
    for (auto i : nearest_by_eps(eps, br, targets)) c.push_back(pool[i]);
    return c;
  };
  const auto ps_points = choose(ps.real_list("report.ps_eps"));
  const auto structure_points = choose(ps.real_list("report.structure_eps"));
  const auto field_points = choose(ps.real_list("report.fields_eps"), true);
  const auto acf_points = choose(ps.real_list("report.autocorrelation_eps"), true);
  std::map<double, const Finished*> by_width;  // one run per box width: the longest
  for (const auto& f : all)
    if (std::abs(f.omega - ps.real("report.spacetime_omega")) < 1e-9 && f.boundary == ps.str("report.spacetime_boundary"))
      if (!by_width.count(f.lx) || f.t_end > by_width[f.lx]->t_end) by_width[f.lx] = &f;

  // 3. the continuum runs, round-robin over the ranks
  const int threads = workers;
  std::vector<ContinuumJob> jobs;
  for (const auto& s : plan.sh)
    jobs.push_back({"sh", s.name, s.out,
                    [&s] { sh::run_scene(s.scene, s.out, static_cast<std::uint64_t>(s.scene.integer("run.seed")), true); },
                    s.scene.to_toml()});
  json no_ensemble = json::array();
  std::vector<fs::path> amplitude_files;
  for (const auto* f : ps_points) {
    std::string why;
    auto sets = langevin_sets(*f, plan, threads, &why);
    if (!sets) {
      no_ensemble.push_back({{"point", f->sweep + "/" + f->name}, {"why", why}});
      continue;
    }
    const fs::path o = plan.continuum_dir() / fmt::format("amplitude_{}_{}.h5", f->sweep, f->name);
    amplitude_files.push_back(o);
    const Scene ls = Scene::defaults(langevin::scene_schema(), *sets);
    jobs.push_back({"langevin", f->name, o, [o, ls] { langevin::run_scene(ls, o, true); }, ls.to_toml()});
  }
  fs::create_directories(plan.continuum_dir());
  json continuum = json::array();
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    const std::string state = continuum_state(jobs[j]);
    const bool done = state == "done";
    continuum.push_back({{"kind", jobs[j].kind}, {"label", jobs[j].label}, {"out", jobs[j].out.string()},
                         {"rank", static_cast<int>(j % static_cast<std::size_t>(opt.ranks))}, {"existed", done},
                         {"stale", state == "stale"}});
    if (done || static_cast<int>(j % static_cast<std::size_t>(opt.ranks)) != opt.rank) continue;
    if (state == "stale")
      spdlog::info("paper: {} holds another scene than this plan's {} {}: run again", jobs[j].out.string(),
                   jobs[j].kind, jobs[j].label);
    if (interrupted()) throw RunError("paper: interrupted before the continuum runs; the same command resumes");
    // the continuum runs take minutes: they run without --run too (only sweeps need it)
    spdlog::info("paper: continuum {} {} -> {}", jobs[j].kind, jobs[j].label, jobs[j].out.string());
    const auto t0 = std::chrono::steady_clock::now();
    jobs[j].run();
    continuum.back()["wall_seconds"] =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  barrier();
  if (opt.rank != 0) return outcome;

  // 4. the report
  cost["spent"] = spent_cost(plan);
  write_text_atomic(out / "cost.json", cost.dump(2) + "\n");
  auto files = [](const std::vector<const Finished*>& v, const std::string& file, const std::string& suffix = "") {
    std::vector<std::string> s;
    for (const auto* f : v) s.push_back((f->dir / file).string() + suffix);
    return s;
  };
  std::vector<std::string> sweeps_in;
  std::set<std::string> swept_names;
  for (const auto* f : swept) swept_names.insert(f->sweep);
  for (const auto& s : plan.sweeps)
    if (swept_names.count(s.name)) sweeps_in.push_back((s.plan.out_dir / "summary.csv").string());
  std::vector<const Finished*> widths;
  for (const auto& [lx, f] : by_width) widths.push_back(f);
  std::vector<std::string> amp, shs;
  for (const auto& a : amplitude_files) amp.push_back(a.string());
  for (const auto& s : plan.sh) shs.push_back(s.out.string());
  std::string note = plan.note;
  if (plan.profile == "quick" && note.empty()) note = "quick profile: every run is short";
  // a --partial report says what it lacks
  std::string unfinished;
  for (std::size_t i = 0; i < plan.sweeps.size(); ++i)
    if (!opt.run && estimate["sweeps"][i]["remaining"].get<std::size_t>() > 0)
      unfinished += fmt::format("{}{} ({} of {} points finished)", unfinished.empty() ? "" : ", ",
                                plan.sweeps[i].name, estimate["sweeps"][i]["finished"].get<std::size_t>(),
                                plan.sweeps[i].plan.points.size());
  if (!unfinished.empty())
    note += std::string(note.empty() ? "" : " ") + "Partial (--partial): drawn from the finished points of " +
            unfinished + ".";
  std::vector<std::string> rs = {
      "report.title=" + toml_string(ps.str("plan.title")),
      "report.note=" + toml_string(note),
      "inputs.sweeps=" + list_literal(sweeps_in),
      "inputs.structure=" + list_literal(files(structure_points, "RUN.analysis.h5")),
      "inputs.particle_samples=" + list_literal(files(ps_points, "RUN.analysis.h5", ":A_c")),
      "inputs.amplitude=" + list_literal(amp),
      "inputs.sh=" + list_literal(shs),
      "inputs.fields=" + list_literal(files(field_points, "RUN.h5")),
      "inputs.autocorrelation=" + list_literal(files(acf_points, "RUN.analysis.h5")),
      "inputs.spacetime=" + list_literal(files(widths, "RUN.h5")),
      "inputs.cost=" + toml_string((out / "cost.json").string()),
      fmt::format("fit.bootstrap={}", plan.bootstrap),
      fmt::format("fit.seed={}", ps.integer("report.seed")),
      "report.spacetime_span=" + toml_real(ps.real("report.spacetime_span")),
      "drive.A=" + toml_real(plan.sweeps.front().plan.amplitude)};
  const Scene report_scene = Scene::defaults(fitting::report::report_schema(), rs);
  write_text_atomic(out / "report.toml", "# the report file `leidenfrost paper` built (compare can rebuild it)\n" +
                                              report_scene.to_toml());
  const auto r = fitting::report::build_report(report_scene, out / "report", plan.file.string());
  auto names = [](const std::vector<const Finished*>& v) {
    json a = json::array();
    for (const auto* f : v)
      a.push_back({{"sweep", f->sweep}, {"point", f->name}, {"eps", f->eps}, {"lx", f->lx},
                   {"eps_from", f->eps_proxy ? "the branch's median omega (no omega_c found)" : "its sweep's omega_c"}});
    return a;
  };
  json& sm = outcome.summary;
  sm["plan"] = plan.file.string();
  sm["profile"] = plan.profile;
  sm["out"] = out.string();
  sm["report"] = r.html.string();
  sm["report_toml"] = (out / "report.toml").string();
  sm["figures"] = r.figures;
  sm["missing"] = r.data.value("missing", json::array());
  sm["chosen"] = {{"ps", names(ps_points)}, {"structure", names(structure_points)}, {"fields", names(field_points)},
                  {"autocorrelation", names(acf_points)}, {"spacetime", names(widths)}};
  sm["continuum"] = continuum;
  sm["no_ensemble"] = no_ensemble;
  sm["cost"] = cost;
  write_text_atomic(out / "paper.json", sm.dump(2) + "\n");
  return outcome;
}

}  // namespace lf::pipeline
