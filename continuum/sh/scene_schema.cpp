#include "continuum/sh/scene_schema.hpp"

#include <numbers>

#include "continuum/sh/schemes/scheme.hpp"

namespace lf::sh {

const lf::SceneSchema& scene_schema() {
  static const lf::SceneSchema s = [] {
    lf::SceneSchema k("continuum-sh");
    // paper eq. (normalform): d_t w = eps w - w^3 - (d_xx + k_c^2)^2 w + sqrt(eta') zeta
    k.real("model.eps", 0.1, -100.0, 100.0, "1", "bifurcation parameter eps (eps' of eq. normalform)");
    k.real("model.kc", 1.0, 1e-6, 1e6, "1/length", "critical wavenumber k_c");
    k.real("model.eta_prime", 1e-4, 0.0, 1e6, "length/time",
           "noise intensity eta': <zeta(x,t) zeta(x',t')> = delta(x-x') delta(t-t')");
    k.real("model.g", 1.0, 0.0, 1e6, "1", "coefficient of the cubic term -g w^3 (0: linear problem)");
    k.real("grid.L", 8.0 * std::numbers::pi, 1e-9, 1e12, "length", "periodic domain length L");
    k.integer("grid.N", 64, 4, 1 << 24, "grid points N (even)");
    k.choice("grid.dealias", "none", {"none", "two_thirds", "half"},
             "dealiasing of the cubic term: none, modes m < N/3 kept, or m < N/4 (alias-free for a cubic)");
    k.choice("run.scheme", "etdrk4", scheme_names(), "time-stepping scheme");
    k.real("run.dt", 0.05, 1e-12, 1e6, "time", "fixed time step");
    k.real("run.time", 1000.0, 0.0, 1e12, "time", "duration of the run");
    k.real("run.burn_in", 100.0, 0.0, 1e12, "time",
           "time discarded before the statistics of abs(a) (histogram, mean, mode) start");
    k.integer("run.seed", 1, 0, std::int64_t{1} << 53, "seed of the noise (stream 0) and initial data (stream 1)");
    k.choice("run.init", "random", {"random", "zero", "pattern"},
             "initial data: iid Gaussian, zero, or the roll sqrt(max(eps,0)/3) cos(k_c x)");
    k.real("run.init_amplitude", 1e-3, 0.0, 1e6, "1", "standard deviation of random initial data");
    k.choice("fft.planner", "measure", {"measure", "estimate"},
             "FFTW planning: measure (wisdom cached between runs) or estimate (instant)");
    k.integer("output.stride", 100, 0, std::int64_t{1} << 53, "steps between stored w(x,t) snapshots (0: none)");
    k.integer("output.a_stride", 1, 1, std::int64_t{1} << 53, "steps between stored samples of a(t)");
    k.integer("output.hist_bins", 80, 2, 100000, "bins of the histogram of abs(a)");
    return k;
  }();
  return s;
}

}  // namespace lf::sh
