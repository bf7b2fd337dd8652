// leidenfrost continuum amplitude: Langevin ensembles of the cubic / quintic amplitude
// equation (continuum/langevin). Thin layer: scene + flags -> run_ensemble -> HDF5 + JSON.
#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "app/commands.hpp"
#include "common/error.hpp"
#include "common/h5.hpp"
#include "common/histogram.hpp"
#include "common/interrupt.hpp"
#include "common/progress.hpp"
#include "common/provenance.hpp"
#include "common/scene.hpp"
#include "continuum/langevin/ensemble.hpp"
#include "continuum/langevin/reference.hpp"
#include "continuum/langevin/scene_schema.hpp"
#include "continuum/langevin/statistics.hpp"

namespace lf::app {

namespace {

struct AmplitudeArgs {
  CommonOptions common;
  std::string scene, out;
  std::optional<std::string> model, scheme, init;
  std::optional<double> eps, eta, sigma, dt, time, burn_in, sample_dt;
  std::optional<std::uint64_t> realisations;
  std::optional<int> threads, bins;
};

std::vector<std::string> flag_sets(const AmplitudeArgs& a) {
  std::vector<std::string> s = a.common.sets;
  auto num = [](double v) { return fmt::format("{:.17g}", v); };
  if (a.model) s.push_back("model.name=\"" + *a.model + "\"");
  if (a.eps) s.push_back("model.eps=" + num(*a.eps));
  if (a.eta && a.sigma) throw InputError("give either --eta (cubic) or --sigma (quintic), not both");
  if (a.eta) s.push_back("model.D=" + num(*a.eta));
  if (a.sigma) s.push_back("model.D=" + num(*a.sigma));
  if (a.scheme) s.push_back("run.scheme=\"" + *a.scheme + "\"");
  if (a.dt) s.push_back("run.dt=" + num(*a.dt));
  if (a.time) s.push_back("run.time=" + num(*a.time));
  if (a.realisations) s.push_back("run.realisations=" + std::to_string(*a.realisations));
  if (a.common.seed) s.push_back("run.seed=" + std::to_string(*a.common.seed));
  if (a.burn_in) s.push_back("run.burn_in=" + num(*a.burn_in));
  if (a.sample_dt) s.push_back("run.sample_dt=" + num(*a.sample_dt));
  if (a.init) s.push_back("run.init=\"" + *a.init + "\"");
  if (a.threads) s.push_back("run.threads=" + std::to_string(*a.threads));
  if (a.bins) s.push_back("output.bins=" + std::to_string(*a.bins));
  return s;
}

void write_output(const std::string& path, const Scene& sc, const langevin::EnsembleResult& r,
                  const nlohmann::json& summary, const langevin::RadialReference& ref) {
  H5Writer w(path);
  write_provenance(w, Provenance::now(r.config.seed), &sc);
  const auto& e = r.edges;
  const int nb = static_cast<int>(r.counts.size());
  std::vector<double> centre(nb), exact(nb);
  for (int i = 0; i < nb; ++i) {
    centre[i] = 0.5 * (e[i] + e[i + 1]);
    exact[i] = (ref.cdf(e[i + 1]) - ref.cdf(e[i])) / (e[i + 1] - e[i]);
  }
  w.scale("r", centre, "1", "bin centre of the amplitude |a|");
  w.dimension("r_edge", e.size());
  w.dataset("hist_edges", e, {"r_edge"}, "1", "bin edges of the |a| histogram");
  w.dataset("hist_density", lf::histogram_density(r.counts, e, r.below, r.above), {"r"}, "1",
            "sampled density of |a| after burn-in, survivors only (common/histogram.hpp: integrates to "
            "the fraction of samples inside the edges, as exact_density does)");
  w.dataset("hist_counts", std::vector<std::int64_t>(r.counts.begin(), r.counts.end()), {"r"}, "1",
            "samples per bin");
  w.dataset("exact_density", exact, {"r"}, "1", "exact P_s averaged over each bin");
  const int np = static_cast<int>(r.phase_counts.size());
  std::vector<double> pc(np), pe(np + 1);
  for (int i = 0; i <= np; ++i) pe[i] = -M_PI + 2 * M_PI * i / np;
  for (int i = 0; i < np; ++i) pc[i] = 0.5 * (pe[i] + pe[i + 1]);
  w.scale("phase", pc, "rad", "bin centre of arg(a)");
  w.dataset("phase_density", lf::histogram_density(r.phase_counts, pe), {"phase"}, "1/rad",
            "sampled density of arg(a) (uniform for the exact process)");
  w.scale("t", r.trace_t, "1", "time");
  w.dataset("mean_abs_t", r.trace_mean_abs, {"t"}, "1", "ensemble mean of |a| vs time (survivors)");
  w.dataset("mean_abs2_t", r.trace_mean_abs2, {"t"}, "1", "ensemble mean of |a|^2 vs time (survivors)");
  w.string_dataset("summary", summary.dump(2), "the JSON summary of this run");
  for (const auto& [k, v] : summary.items()) {
    if (v.is_number_float()) w.attr("/", k, v.get<double>());
    else if (v.is_number_integer()) w.attr("/", k, static_cast<std::int64_t>(v.get<std::int64_t>()));
    else if (v.is_boolean()) w.attr("/", k, static_cast<std::int64_t>(v.get<bool>()));
    else if (v.is_string()) w.attr("/", k, v.get<std::string>());
  }
  w.commit();
}

void run(const AmplitudeArgs& a) {
  CommonOptions o = a.common;
  o.sets = flag_sets(a);
  const Scene sc = load_scene(langevin::scene_schema(), a.scene, o);
  const langevin::EnsembleConfig cfg = langevin::resolve(langevin::config_from_scene(sc));
  if (a.out.empty()) throw InputError("continuum amplitude: --out FILE.h5 is required");
  const auto model = cfg.eq.model;
  if (model == langevin::Model::Cubic && a.sigma)
    throw InputError("--sigma belongs to the quintic model; the cubic one takes --eta");
  if (model == langevin::Model::Quintic && a.eta)
    throw InputError("--eta belongs to the cubic model; the quintic one takes --sigma");
  const langevin::RadialReference ref(cfg.eq);

  spdlog::info("{} model, eps = {}, D = {}: {} realisations, scheme {}, dt = {}, time = {} (burn-in {:.4g}, "
               "sample every {:.4g}; relaxation time {:.3g})",
               langevin::name(model), cfg.eq.eps, cfg.eq.D, cfg.realisations, langevin::name(cfg.scheme),
               cfg.dt, cfg.t_end, cfg.t_burn,
               cfg.dt * static_cast<double>(std::max<long long>(1, std::llround(cfg.t_sample / cfg.dt))),
               cfg.eq.relaxation_time());
  Progress progress("amplitude", 1.0, o.quiet || global_quiet());
  langevin::EnsembleHooks hooks;
  hooks.progress = [&](double f) { progress.update(f); };
  hooks.stop = [] { return interrupted(); };
  const auto r = langevin::run_ensemble(cfg, hooks);
  progress.finish();
  if (r.interrupted) throw RunError("continuum amplitude: interrupted; no output written");

  const double ts = r.sample_every * cfg.dt;
  bool acf_ok = false;
  const double tau = langevin::autocorrelation_time(r.series, ts, &acf_ok);
  const double n_eff = std::isfinite(tau) ? r.samples * std::min(1.0, ts / (2 * tau)) : double(r.samples);
  const double l1 = langevin::l1_to_exact(r.counts, r.below, r.above, r.edges, ref);
  auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  nlohmann::json j = {
      {"model", langevin::name(model)},
      {"eps", cfg.eq.eps},
      {"D", cfg.eq.D},
      {"scheme", langevin::name(cfg.scheme)},
      {"dt", cfg.dt},
      {"time", static_cast<double>(r.steps) * cfg.dt},  // whole sampling intervals
      {"burn_in", r.burn_steps * cfg.dt},
      {"sample_dt", ts},
      {"realisations", cfg.realisations},
      {"seed", cfg.seed},
      {"samples", r.samples},
      {"a_abs_mean", num(r.mean_abs)},
      {"a_abs2_mean", num(r.mean_abs2)},
      {"a_abs_mode", num(langevin::kde_mode(r.fine_counts, r.edges.front(), r.edges.back()))},
      {"a_abs_mean_exact", ref.mean()},
      {"a_abs2_mean_exact", ref.mean_abs2()},
      {"a_abs_mode_exact", ref.mode()},
      {"l1_to_exact", num(l1)},
      {"l1_noise_floor", num(langevin::l1_noise_floor(r.edges, ref, std::max(1.0, n_eff)))},
      {"phase_l1_to_uniform", num(langevin::phase_l1_to_uniform(r.phase_counts))},
      {"autocorrelation_time", num(tau)},
      {"autocorrelation_resolved", acf_ok},
      {"steps_per_second", r.steps_per_second()},
      {"wall_seconds", r.wall_seconds},
      {"threads", cfg.threads},
      {"diverged", r.diverged > 0},
      {"diverged_realisations", r.diverged},
      {"first_divergence_time", num(r.first_divergence_time)},
      {"out", a.out},
  };
  write_output(a.out, sc, r, j, ref);
  if (o.json) emit_json(j);
  spdlog::info("<|a|> = {:.6g} (exact {:.6g}), mode {:.6g} (exact {:.6g}), L1 to P_s = {:.4g} (noise floor "
               "{:.2g}); {:.3g} realisation-steps/s; wrote {}",
               r.mean_abs, ref.mean(), j["a_abs_mode"].is_null() ? NAN : j["a_abs_mode"].get<double>(), ref.mode(),
               l1, j["l1_noise_floor"].is_null() ? NAN : j["l1_noise_floor"].get<double>(), r.steps_per_second(),
               a.out);
  if (!acf_ok)
    spdlog::warn("the autocorrelation time of |a| is not resolved by the run (series too short for the "
                 "window); raise --time or lower --sample-dt");
  if (r.diverged)
    throw RunError(fmt::format(
        "{} of {} realisations diverged (|a| > {:.3g} or NaN) with scheme {} at dt = {}; the first at t = {} "
        "(realisation {}). They are excluded from every statistic in {}; lower --dt or use --scheme split or tamed",
        r.diverged, cfg.realisations, cfg.divergence_radius, langevin::name(cfg.scheme), cfg.dt,
        r.first_divergence_time, r.first_divergence_realisation, a.out));
}

}  // namespace

void register_continuum_amplitude(CLI::App& continuum) {
  auto a = std::make_shared<AmplitudeArgs>();
  auto* cmd = continuum.add_subcommand(
      "amplitude", "Langevin ensembles of da/dt = eps a - |a|^(2m) a + sqrt(D) zeta: histograms vs exact P_s");
  add_common_options(cmd, a->common, /*scene=*/true);
  cmd->add_option("scene", a->scene, "scene file (TOML, optional); keys: docs/amplitude-equations.md");
  cmd->add_option("--model", a->model, "cubic | quintic | linear (no nonlinearity, eps < 0)");
  cmd->add_option("--eps", a->eps, "bifurcation parameter eps, in [-1, 1]");
  cmd->add_option("--eta", a->eta, "cubic noise intensity eta (= D)");
  cmd->add_option("--sigma", a->sigma, "quintic noise intensity sigma (= D)");
  cmd->add_option("--scheme", a->scheme, "em | heun | tamed | split | sra1");
  cmd->add_option("--dt", a->dt, "time step");
  cmd->add_option("--time", a->time, "end time of every realisation");
  cmd->add_option("--realisations,-M", a->realisations, "number of realisations");
  cmd->add_option("--seed", a->common.seed, "seed (overrides run.seed)");
  cmd->add_option("--burn-in", a->burn_in, "time discarded before sampling");
  cmd->add_option("--sample-dt", a->sample_dt, "interval between samples of |a|");
  cmd->add_option("--init", a->init, "zero | mode | stationary");
  cmd->add_option("--threads", a->threads, "worker threads (results do not depend on it)");
  cmd->add_option("--bins", a->bins, "bins of the |a| histogram");
  cmd->add_option("--out", a->out, "output file")->type_name("FILE.h5");
  cmd->callback([a] { run(*a); });
}

}  // namespace lf::app
