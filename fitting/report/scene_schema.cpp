#include "fitting/report/scene_schema.hpp"

// GCC 12 warns -Wrestrict inside std::string for string literals at -O3 (GCC bug 105329, a
// false positive); nothing in this file copies overlapping memory.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic ignored "-Wrestrict"
#endif

namespace lf::fitting::report {

const SceneSchema& report_schema() {
  static const SceneSchema s = [] {
    SceneSchema s("report");
    s.string("report.title", "From the granular Leidenfrost state to convection: comparison",
             "title of the page");
    s.string("report.python", "/usr/bin/python3",
             "Python with matplotlib (Debian's python3-matplotlib) that draws the figures");
    s.string("report.script", "",
             "figure script; empty: scripts/report_figures.py found next to the program");
    s.string("report.note", "", "a line the page shows under its title (e.g. that the runs are short)");
    // Inputs (any list may be empty: its sections then say so).
    s.string_list("inputs.sweeps", {}, {},
                  "granular sweep summaries (CSV or HDF5, one row per sweep point: omega, eps, "
                  "boundary, C_mean, C_star, tau_v, k_c, S_m, A_c_mean, ... with _err columns)");
    s.string_list("inputs.structure", {}, {},
                  "per-run analysis files (HDF5) holding S(k): datasets k and S_k (or S)");
    s.string_list("inputs.particle_samples", {}, {},
                  "raw samples of the particles' A_c(t): FILE.h5:DATASET or FILE.csv[:COLUMN]; "
                  "histogrammed and fitted by maximum likelihood");
    s.string_list("inputs.amplitude", {}, {},
                  "Langevin amplitude-equation outputs (HDF5: hist_edges, hist_density)");
    s.string_list("inputs.sh", {}, {},
                  "stochastic Swift-Hohenberg outputs (HDF5: a histogram of the modulus of a)");
    s.string_list("inputs.fields", {}, {},
                  "granular run files (RUN.h5) whose time-averaged fields n, T, v are drawn (the paper's Fig. "
                  "fig:2dfields: Leidenfrost and convective)");
    s.string_list("inputs.autocorrelation", {}, {},
                  "granular analysis files (RUN.analysis.h5) whose F_v(tau) is drawn (Fig. fig:Correlation)");
    s.string_list("inputs.spacetime", {}, {},
                  "granular run files (RUN.h5) whose n(x,t) is drawn, one per box width (Fig. "
                  "fig:spatiotemporal)");
    s.real("report.spacetime_span", 200.0, 1.0, 1e9, "sqrt(d/g)", "time span of each n(x,t) drawn (its last part)");
    s.string("inputs.cost", "",
             "a paper pipeline's cost.json (the estimate before its work and what it spent); empty: none");
    // Fits of <A_c>(eps).
    s.choice("fit.model", "both", {"cubic", "quintic", "both"}, "amplitude models to fit");
    s.real("fit.omega_c", 0.0, 0.0, 1e4, "1/sqrt(d/g)",
           "fit in omega with this omega_c (0: fit the eps column as written)");
    s.boolean("fit.free_omega_c", false, "fit in omega with omega_c a free parameter");
    s.boolean("fit.free_scale", true,
              "also fit with a free amplitude scale s (a = s A_c) beside the paper's convention (s = 1)");
    s.integer("fit.bootstrap", 200, 0, 100000, "bootstrap replicates per fit (0: none)");
    s.integer("fit.seed", 1, 0, (std::int64_t{1} << 62), "seed of the bootstrap");
    s.real("fit.tau_eps_max", -0.005, -1.0, 0.0, "1",
           "the power-law fit omega tau_v ~ (-eps)^-xi uses points with eps below this");
    // Drive and the paper's values.
    s.real("drive.A", 0.1, 0.0, 10.0, "d", "drive amplitude A (for the A omega line)");
    s.real("paper.eta", 1e-4, 0.0, 1.0, "1", "paper's cubic noise intensity (fig. Amplitude)");
    s.real("paper.sigma_lo", 6e-4, 0.0, 1.0, "1", "paper's smallest quintic sigma (narrow EBC)");
    s.real("paper.sigma_hi", 1e-3, 0.0, 1.0, "1", "paper's largest quintic sigma (wide)");
    s.real("paper.sigma", 8e-4, 0.0, 1.0, "1", "paper's quintic sigma drawn in the figures");
    s.real("paper.omega_c", 33.4, 0.0, 1e4, "1/sqrt(d/g)", "paper's omega_c (narrow EBC/PBC)");
    s.real("paper.xi", 0.59, 0.0, 10.0, "1", "paper's exponent of tau_v (narrow)");
    s.choice("paper.box", "narrow", {"narrow", "wide"},
             "the paper's box the fidelity table compares a sweep with when its summary has no lx column "
             "(summaries written before it had one); with lx: l_x = 50 is narrow, 400 wide");
    // The exact P_s curves drawn when no input fixes their parameters (the demo).
    s.real_list("theory.eps", {-0.05, 0.0, 0.05}, -1.0, 1.0, "1",
                "eps values of the exact P_s curves drawn at the paper's eta and sigma");
    return s;
  }();
  return s;
}

}  // namespace lf::fitting::report
