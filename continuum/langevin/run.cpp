// A Langevin ensemble run from its scene to its file (run.hpp).
#include "continuum/langevin/run.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "common/error.hpp"
#include "common/h5.hpp"
#include "common/histogram.hpp"
#include "common/interrupt.hpp"
#include "common/progress.hpp"
#include "common/provenance.hpp"
#include "continuum/langevin/scene_schema.hpp"
#include "continuum/langevin/statistics.hpp"

namespace lf::langevin {

nlohmann::json summarise(const EnsembleResult& r, const RadialReference& ref, const std::filesystem::path& out) {
  const EnsembleConfig& cfg = r.config;
  const double ts = static_cast<double>(r.sample_every) * cfg.dt;
  bool acf_ok = false;
  const double tau = autocorrelation_time(r.series, ts, &acf_ok);
  const double n_eff = std::isfinite(tau) ? static_cast<double>(r.samples) * std::min(1.0, ts / (2 * tau))
                                          : static_cast<double>(r.samples);
  const double l1 = l1_to_exact(r.counts, r.below, r.above, r.edges, ref);
  auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  return {
      {"model", name(cfg.eq.model)},
      {"eps", cfg.eq.eps},
      {"D", cfg.eq.D},
      {"scheme", name(cfg.scheme)},
      {"dt", cfg.dt},
      {"time", static_cast<double>(r.steps) * cfg.dt},  // whole sampling intervals
      {"burn_in", static_cast<double>(r.burn_steps) * cfg.dt},
      {"sample_dt", ts},
      {"realisations", cfg.realisations},
      {"seed", cfg.seed},
      {"samples", r.samples},
      {"a_abs_mean", num(r.mean_abs)},
      {"a_abs2_mean", num(r.mean_abs2)},
      {"a_abs_mode", num(kde_mode(r.fine_counts, r.edges.front(), r.edges.back()))},
      {"a_abs_mean_exact", ref.mean()},
      {"a_abs2_mean_exact", ref.mean_abs2()},
      {"a_abs_mode_exact", ref.mode()},
      {"l1_to_exact", num(l1)},
      {"l1_noise_floor", num(l1_noise_floor(r.edges, ref, std::max(1.0, n_eff)))},
      {"phase_l1_to_uniform", num(phase_l1_to_uniform(r.phase_counts))},
      {"autocorrelation_time", num(tau)},
      {"autocorrelation_resolved", acf_ok},
      {"steps_per_second", r.steps_per_second()},
      {"wall_seconds", r.wall_seconds},
      {"threads", cfg.threads},
      {"diverged", r.diverged > 0},
      {"diverged_realisations", r.diverged},
      {"first_divergence_time", num(r.first_divergence_time)},
      {"out", out.string()},
  };
}

void write_output(const std::filesystem::path& out, const Scene& scene, const EnsembleResult& r,
                  const nlohmann::json& summary, const RadialReference& ref) {
  H5Writer w(out);
  write_provenance(w, Provenance::now(r.config.seed), &scene);
  const auto& e = r.edges;
  const std::size_t nb = r.counts.size();
  std::vector<double> centre(nb), exact(nb);
  for (std::size_t i = 0; i < nb; ++i) {
    centre[i] = 0.5 * (e[i] + e[i + 1]);
    exact[i] = (ref.cdf(e[i + 1]) - ref.cdf(e[i])) / (e[i + 1] - e[i]);
  }
  w.scale("r", centre, "1", "bin centre of the amplitude |a|");
  w.dimension("r_edge", e.size());
  w.dataset("hist_edges", e, {"r_edge"}, "1", "bin edges of the |a| histogram");
  w.dataset("hist_density", histogram_density(r.counts, e, r.below, r.above), {"r"}, "1",
            "sampled density of |a| after burn-in, survivors only (common/histogram.hpp: integrates to "
            "the fraction of samples inside the edges, as exact_density does)");
  w.dataset("hist_counts", std::vector<std::int64_t>(r.counts.begin(), r.counts.end()), {"r"}, "1",
            "samples per bin");
  w.dataset("exact_density", exact, {"r"}, "1", "exact P_s averaged over each bin");
  const std::size_t np = r.phase_counts.size();
  std::vector<double> pc(np), pe(np + 1);
  for (std::size_t i = 0; i <= np; ++i)
    pe[i] = -std::numbers::pi + 2 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(np);
  for (std::size_t i = 0; i < np; ++i) pc[i] = 0.5 * (pe[i] + pe[i + 1]);
  w.scale("phase", pc, "rad", "bin centre of arg(a)");
  w.dataset("phase_density", histogram_density(r.phase_counts, pe), {"phase"}, "1/rad",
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

RunOutcome run_scene(const Scene& scene, const std::filesystem::path& out, bool quiet) {
  const EnsembleConfig cfg = resolve(config_from_scene(scene));
  if (out.empty()) throw InputError("continuum amplitude: the output file is not named (--out FILE.h5)");
  const RadialReference ref(cfg.eq);
  spdlog::info("{} model, eps = {}, D = {}: {} realisations, scheme {}, dt = {}, time = {} (burn-in {:.4g}, "
               "sample every {:.4g}; relaxation time {:.3g})",
               name(cfg.eq.model), cfg.eq.eps, cfg.eq.D, cfg.realisations, name(cfg.scheme), cfg.dt, cfg.t_end,
               cfg.t_burn,
               cfg.dt * static_cast<double>(std::max<long long>(1, std::llround(cfg.t_sample / cfg.dt))),
               cfg.eq.relaxation_time());
  Progress progress("amplitude", 1.0, quiet);
  EnsembleHooks hooks;
  hooks.progress = [&](double f) { progress.update(f); };
  hooks.stop = [] { return interrupted(); };
  RunOutcome o{run_ensemble(cfg, hooks), {}};
  progress.finish();
  if (o.result.interrupted) throw RunError("continuum amplitude: interrupted; no output written");
  o.summary = summarise(o.result, ref, out);
  write_output(out, scene, o.result, o.summary, ref);
  return o;
}

}  // namespace lf::langevin
