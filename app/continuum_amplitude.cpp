// leidenfrost continuum amplitude: Langevin ensembles of the cubic / quintic amplitude
// equation (continuum/langevin). Thin layer: scene + flags -> langevin::run_scene (HDF5) -> JSON.
#include <cmath>
#include <memory>
#include <optional>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "app/commands.hpp"
#include "common/error.hpp"
#include "common/progress.hpp"
#include "common/scene.hpp"
#include "continuum/langevin/ensemble.hpp"
#include "continuum/langevin/run.hpp"
#include "continuum/langevin/scene_schema.hpp"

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

void run(const AmplitudeArgs& a) {
  CommonOptions o = a.common;
  o.sets = flag_sets(a);
  const Scene sc = load_scene(langevin::scene_schema(), a.scene, o);
  if (a.out.empty()) throw InputError("continuum amplitude: --out FILE.h5 is required");
  const auto model = langevin::config_from_scene(sc).eq.model;
  if (model == langevin::Model::Cubic && a.sigma)
    throw InputError("--sigma belongs to the quintic model; the cubic one takes --eta");
  if (model == langevin::Model::Quintic && a.eta)
    throw InputError("--eta belongs to the cubic model; the quintic one takes --sigma");
  const auto [r, j] = langevin::run_scene(sc, a.out, o.quiet || global_quiet());
  const langevin::EnsembleConfig& cfg = r.config;
  if (o.json) emit_json(j);
  const auto value = [&](const char* k) { return j[k].is_null() ? NAN : j[k].get<double>(); };
  spdlog::info("<|a|> = {:.6g} (exact {:.6g}), mode {:.6g} (exact {:.6g}), L1 to P_s = {:.4g} (noise floor "
               "{:.2g}); {:.3g} realisation-steps/s; wrote {}",
               r.mean_abs, value("a_abs_mean_exact"), value("a_abs_mode"), value("a_abs_mode_exact"),
               value("l1_to_exact"), value("l1_noise_floor"), r.steps_per_second(), a.out);
  if (!j["autocorrelation_resolved"].get<bool>())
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
