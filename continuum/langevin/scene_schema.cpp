#include "continuum/langevin/scene_schema.hpp"

#include <cstdint>

namespace lf::langevin {

const SceneSchema& scene_schema() {
  static const SceneSchema s = [] {
    SceneSchema k("amplitude");
    k.choice("model.name", "cubic", {"cubic", "quintic", "linear"},
             "cubic (m = 1, D = eta), quintic (m = 2, D = sigma), or linear (no nonlinearity, OU; eps < 0)");
    k.real("model.eps", 0.0, -1.0, 1.0, "1", "bifurcation parameter eps");
    k.real("model.D", 1e-3, 1e-10, 1.0, "1", "noise intensity D (eta for cubic, sigma for quintic)");
    k.choice("run.scheme", "split", {"em", "heun", "tamed", "split", "sra1"},
             "integrator: Euler-Maruyama, stochastic Heun, tamed Euler, Strang splitting (exact OU + exact radial "
             "flow), Roessler SRA1");
    k.real("run.dt", 0.01, 1e-9, 1e4, "1", "time step");
    k.real("run.time", 100.0, 1e-9, 1e12, "1", "end time of every realisation");
    k.integer("run.realisations", 1000, 1, 10'000'000'000, "number of independent realisations M");
    k.integer("run.seed", 1, 0, INT64_MAX, "seed; realisation i uses the stream Rng(seed, i)");
    k.real("run.burn_in", -1.0, -1.0, 1e12, "1",
           "time discarded before sampling; -1: min(10 relaxation times, time/2)");
    k.real("run.sample_dt", -1.0, -1.0, 1e12, "1",
           "interval between samples of |a| (rounded to whole steps); -1: half a relaxation time");
    k.choice("run.init", "mode", {"zero", "mode", "stationary"},
             "initial |a|: 0, the exact most probable |a| (random phase), or drawn from the exact P_s");
    k.integer("run.threads", 1, 1, 1024, "worker threads (the result does not depend on it)");
    k.integer("output.bins", 64, 2, 100000, "bins of the |a| histogram");
    k.integer("output.phase_bins", 64, 1, 100000, "bins of the phase histogram");
    k.real("output.r_min", -1.0, -1.0, 1e6, "1", "histogram lower edge; -1: from the exact quantiles");
    k.real("output.r_max", -1.0, -1.0, 1e6, "1", "histogram upper edge; -1: from the exact quantiles");
    k.integer("output.acf_realisations", 16, 0, 100000,
              "realisations whose |a|(t) series give the autocorrelation time");
    return k;
  }();
  return s;
}

EnsembleConfig config_from_scene(const Scene& sc) {
  EnsembleConfig c;
  c.eq.model = model_from_name(sc.str("model.name"));
  c.eq.eps = sc.real("model.eps");
  c.eq.D = sc.real("model.D");
  c.scheme = scheme_from_name(sc.str("run.scheme"));
  c.dt = sc.real("run.dt");
  c.t_end = sc.real("run.time");
  c.realisations = static_cast<std::uint64_t>(sc.integer("run.realisations"));
  c.seed = static_cast<std::uint64_t>(sc.integer("run.seed"));
  c.t_burn = sc.real("run.burn_in");
  c.t_sample = sc.real("run.sample_dt");
  c.init = init_from_name(sc.str("run.init"));
  c.threads = static_cast<int>(sc.integer("run.threads"));
  c.bins = static_cast<int>(sc.integer("output.bins"));
  c.phase_bins = static_cast<int>(sc.integer("output.phase_bins"));
  c.r_min = sc.real("output.r_min");
  c.r_max = sc.real("output.r_max");
  c.acf_realisations = static_cast<int>(sc.integer("output.acf_realisations"));
  return c;
}

}  // namespace lf::langevin
