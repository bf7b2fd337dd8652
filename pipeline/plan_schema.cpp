#include "pipeline/plan_schema.hpp"

#include <cstdint>

// GCC 12 warns -Wrestrict inside std::string for string literals at -O3 (GCC bug 105329, a
// false positive); nothing in this file copies overlapping memory.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic ignored "-Wrestrict"
#endif

namespace lf::pipeline {

namespace {

// The keys both profiles have; 0 (or an empty list) keeps what the sweep or scene file says.
void profile_keys(SceneSchema& s, const std::string& p) {
  s.real(p + ".duration", 0.0, 0.0, 1e12, "sqrt(d/g)", "run.duration of every sweep point (0: as the sweep file)");
  s.real(p + ".transient", 0.0, 0.0, 1e12, "sqrt(d/g)",
         "observe.transient of every sweep point (0: as the sweep file); must stay below the duration");
  s.integer(p + ".seeds", 0, 0, 100000, "at most this many seeds per (boundary, omega) (0: as the sweep file)");
  s.integer(p + ".omega_stride", 1, 1, 1000,
            "keep every this-many-th frequency of each sweep's omega and near-omega lists (1: all), always "
            "keeping the first and last");
  s.integer(p + ".langevin_realisations", 0, 0, 10'000'000, "realisations of each Langevin ensemble (0: [langevin])");
  s.real(p + ".langevin_time", 0.0, 0.0, 1e12, "1", "end time of each Langevin realisation (0: [langevin])");
  s.real(p + ".sh_time", 0.0, 0.0, 1e12, "1", "run.time of each Swift-Hohenberg scene (0: as its file)");
  s.integer(p + ".bootstrap", -1, -1, 100000, "bootstrap replicates of each fit (-1: [report])");
  s.string(p + ".note", "", "what the page says about this profile (e.g. that its runs are short)");
}

}  // namespace

const SceneSchema& paper_plan_schema() {
  static const SceneSchema s = [] {
    SceneSchema s("paper");
    s.string("plan.title", "From the granular Leidenfrost state to buoyancy-driven convection: leidenfrost's runs",
             "title of the report page");
    s.string_list("plan.sweeps", {}, {},
                  "granular sweep files (relative to the plan file), run in this order; each runs into "
                  "OUT/sweeps/<its file name without .toml>");
    s.string_list("plan.sh", {}, {},
                  "Swift-Hohenberg scene files (relative to the plan file), each run once into "
                  "OUT/continuum/sh_<name>.h5");
    s.choice("plan.profile", "quick", {"quick", "full"}, "profile when --profile is not given");
    s.integer("plan.workers", 0, 0, 4096, "points run at once on each rank (0: every core, shared among the ranks)");
    // What the report shows, chosen by eps among each branch's finished points.
    s.real_list("report.ps_eps", {-0.08, 0.0, 0.05, 0.1, 0.2}, -1.0, 10.0, "1",
                "eps of the points whose A_c(t) samples are histogrammed, fitted by maximum likelihood and "
                "matched by a Langevin ensemble (the nearest finished point of each branch)");
    s.real_list("report.structure_eps", {-0.1, -0.03, 0.0, 0.05, 0.15}, -1.0, 10.0, "1",
                "eps of the points whose S(k) is drawn");
    s.real_list("report.fields_eps", {-0.1, 0.1}, -1.0, 10.0, "1",
                "eps of the points whose time-averaged fields n, T, v are drawn (Leidenfrost, convective), from "
                "the first branch of the plan's first sweep");
    s.real_list("report.autocorrelation_eps", {-0.3, -0.15, -0.08, -0.03}, -1.0, 0.0, "1",
                "eps of the points whose F_v(tau) is drawn (below threshold), from the first branch of the plan's "
                "first sweep");
    s.real("report.spacetime_omega", 35.0, 0.0, 1e4, "sqrt(g/d)",
           "omega of the n(x,t) figure: the point at this omega of each box width (the paper's Fig. "
           "fig:spatiotemporal: omega = 35, EBC)");
    s.choice("report.spacetime_boundary", "ebc", {"pbc", "ebc", "dbc"}, "x boundary of the n(x,t) figure");
    s.real("report.spacetime_span", 200.0, 1.0, 1e9, "sqrt(d/g)", "time span of n(x,t) drawn");
    s.integer("report.bootstrap", 200, 0, 100000, "bootstrap replicates of each fit of <A_c>(eps)");
    s.integer("report.seed", 1, 0, (std::int64_t{1} << 62), "seed of the bootstraps");
    // The Langevin ensembles beside the particles' P_s.
    s.real("langevin.dt", 0.05, 1e-6, 10.0, "1", "time step (split scheme)");
    s.real("langevin.time", 4000.0, 1.0, 1e12, "1", "end time of every realisation");
    s.integer("langevin.realisations", 2000, 1, 10'000'000, "realisations per ensemble");
    s.integer("langevin.seed", 1, 0, (std::int64_t{1} << 62), "seed of every ensemble");
    // The estimate before any work: the engine's measured rates (their source in the plan file).
    s.real("cost.events_per_sphere_time", 16.0, 0.01, 1e6, "1/sqrt(d/g)",
           "events per sphere per time unit, where a sweep has no finished point to measure it from");
    s.real("cost.events_per_second", 1.2e6, 1.0, 1e12, "1/s",
           "the engine's events per second on one core, where a sweep has no finished point to measure it "
           "from");
    profile_keys(s, "quick");
    profile_keys(s, "full");
    return s;
  }();
  return s;
}

}  // namespace lf::pipeline
