#include "continuum/sh/run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "common/error.hpp"
#include "common/h5.hpp"
#include "common/interrupt.hpp"
#include "common/progress.hpp"
#include "common/histogram.hpp"
#include "common/provenance.hpp"
#include "continuum/sh/solver.hpp"
#include "continuum/stationary/stationary.hpp"

namespace lf::sh {

RunSummary run_scene(const lf::Scene& sc, const std::filesystem::path& out, std::uint64_t seed,
                     bool quiet) {
  const std::string origin = sc.origin();
  SolverOptions o;
  o.grid.L = sc.real("grid.L");
  o.grid.N = static_cast<std::size_t>(sc.integer("grid.N"));
  if (o.grid.N % 2 != 0)
    throw InputError(fmt::format("{}: grid.N = {} must be even (allowed: even integers in [4, {}])",
                                 origin, o.grid.N, 1 << 24));
  o.dealias = dealias_from_name(sc.str("grid.dealias"));
  o.planner = planner_from_name(sc.str("fft.planner"));
  o.scheme = sc.str("run.scheme");
  o.dt = sc.real("run.dt");
  o.seed = seed;
  const double T = sc.real("run.time"), burn = sc.real("run.burn_in");
  const auto stride = static_cast<std::uint64_t>(sc.integer("output.stride"));
  const auto a_stride = static_cast<std::uint64_t>(sc.integer("output.a_stride"));
  const auto nsteps = static_cast<std::uint64_t>(std::llround(T / o.dt));
  const std::uint64_t nsnap = stride ? nsteps / stride + 1 : 0;
  if (nsnap * o.grid.N > 200'000'000ull)
    throw InputError(fmt::format("{}: output.stride = {} stores {} snapshots of {} points (> 2e8 "
                                 "values); raise output.stride",
                                 origin, stride, nsnap, o.grid.N));
  if (nsteps / a_stride > 100'000'000ull)
    throw InputError(fmt::format("{}: output.a_stride = {} stores more than 1e8 samples of a(t); "
                                 "raise output.a_stride",
                                 origin, a_stride));

  SwiftHohenberg model(sc.real("model.eps"), sc.real("model.kc"), sc.real("model.eta_prime"),
                       sc.real("model.g"));
  Solver solver(model, o);
  const std::size_t mc = o.grid.nearest_mode(model.kc());
  const double kgrid = o.grid.k(mc);
  if (std::abs(kgrid - model.kc()) > 1e-9 * model.kc())
    spdlog::warn("k_c = {} is not a grid wavenumber of L = {}; a(t) uses the nearest mode k = {}",
                 model.kc(), o.grid.L, kgrid);
  if (mc == 0 || mc >= o.grid.N / 2)
    throw InputError(fmt::format("{}: k_c = {} maps to mode {} of grid.N = {}, grid.L = {}: need "
                                 "0 < k_c L/(2 pi) < N/2",
                                 origin, model.kc(), mc, o.grid.N, o.grid.L));
  const std::string init = sc.str("run.init");
  if (init == "random") solver.set_random_state(sc.real("run.init_amplitude"));
  if (init == "pattern") solver.spectrum()[mc] = std::sqrt(std::max(model.eps(), 0.0) / 3.0);

  // The writer exists from the start: an interrupt or blow-up leaves a *.partial file.
  H5Writer h5(out);
  write_provenance(h5, Provenance::now(seed), &sc);

  std::vector<double> wx, tsnap, ta, are, aim, rabs;
  wx.reserve(nsnap * o.grid.N);  // reserved up front: the step loop allocates nothing
  const std::size_t nsamples = nsteps / a_stride + 1;
  for (auto* v : {&ta, &are, &aim, &rabs}) v->reserve(nsamples);
  tsnap.reserve(nsnap);
  std::vector<double> buf(o.grid.N);
  auto snapshot = [&] {
    solver.real_state(buf.data());
    wx.insert(wx.end(), buf.begin(), buf.end());
    tsnap.push_back(solver.time());
  };
  auto sample_a = [&] {
    const cplx a = std::sqrt(3.0) * solver.spectrum()[mc];
    ta.push_back(solver.time());
    are.push_back(a.real());
    aim.push_back(a.imag());
    if (solver.time() >= burn) rabs.push_back(std::abs(a));
  };
  if (stride) snapshot();
  sample_a();

  Progress progress("continuum sh", T, quiet);
  std::string failure;
  bool interrupted_run = false;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    for (std::uint64_t i = 1; i <= nsteps; ++i) {
      solver.step();
      if (i % a_stride == 0) sample_a();
      if (stride && i % stride == 0) snapshot();
      if ((i & 1023u) == 0) {
        progress.update(solver.time());
        if (lf::interrupted()) {
          interrupted_run = true;
          break;
        }
      }
    }
  } catch (const RunError& e) {
    failure = e.what();
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  progress.finish();

  RunSummary s;
  s.scheme = o.scheme;
  s.dt = o.dt;
  s.steps = solver.steps();
  s.wall_seconds = wall;
  s.steps_per_second = wall > 0 ? s.steps / wall : 0.0;
  s.mode_index = mc;
  s.k_grid = kgrid;
  s.eta = 3.0 * model.noise_intensity() / (2.0 * o.grid.L);
  s.stable_dt = solver.scheme().stable_dt();
  s.output = out.string();
  s.samples = rabs.size();
  if (!rabs.empty()) {
    double m = 0, v = 0;
    for (double r : rabs) m += r;
    m /= rabs.size();
    for (double r : rabs) v += (r - m) * (r - m);
    s.a_abs_mean = m;
    s.a_abs_std = rabs.size() > 1 ? std::sqrt(v / (rabs.size() - 1)) : 0.0;
  }
  const Histogram hist = histogram_from_zero(rabs, static_cast<std::size_t>(sc.integer("output.hist_bins")));
  const std::vector<double> centres = hist.centres(), density = hist.density();
  if (!rabs.empty())
    s.a_abs_mode = centres[std::max_element(hist.counts.begin(), hist.counts.end()) - hist.counts.begin()];

  // ---- HDF5: dimension scales x, t, t_a, r; data attached to them ----
  std::vector<double> x(o.grid.N);
  for (std::size_t j = 0; j < o.grid.N; ++j) x[j] = o.grid.x(j);
  h5.scale("x", x, "length", "grid points x_j = j L / N");
  if (stride) {
    h5.scale("t", tsnap, "time", "times of the w(x,t) snapshots");
    h5.dataset("w", wx, {"t", "x"}, "1", "the field w(x,t) of eq. (normalform)");
  }
  h5.scale("t_a", ta, "time", "times of the a(t) samples");
  h5.dataset("a_re", are, {"t_a"}, "1", "Re a(t), a = sqrt(3) w^(k_c, t) (eq. solution)");
  h5.dataset("a_im", aim, {"t_a"}, "1", "Im a(t), a = sqrt(3) w^(k_c, t) (eq. solution)");
  h5.scale("r", centres, "1", "bin centres of the |a| histogram (after run.burn_in)");
  h5.dimension("r_edge", hist.edges.size());
  h5.dataset("hist_edges", hist.edges, {"r_edge"}, "1", "bin edges of the |a| histogram (common/histogram.hpp)");
  h5.dataset("a_abs_counts", hist.counts, {"r"}, "1", "histogram of |a|: counts per bin");
  h5.dataset("a_abs_pdf", density, {"r"}, "1", "histogram of |a| normalised to a density");
  if (s.eta > 0 && s.eta <= 1.0 && std::abs(model.eps()) <= 1.0) {
    // The amplitude equation's prediction (docs/swift-hohenberg.md): cubic P_s, eta = 3 eta'/(2L).
    const stationary::Distribution d(stationary::Model::Cubic, model.eps(), s.eta);
    std::vector<double> p;
    for (double r : centres) p.push_back(d.pdf(r));
    h5.dataset("ps_cubic", p, {"r"}, "1",
               "cubic P_s(|a|; eps, eta = 3 eta'/(2L)) of the single-mode amplitude equation");
  }
  for (auto [k, v] : {std::pair{"dt", o.dt}, {"eta_amplitude", s.eta}, {"k_c_grid", kgrid},
                      {"wall_seconds", wall}, {"a_abs_mean", s.a_abs_mean},
                      {"a_abs_mode", s.a_abs_mode}, {"stable_dt", s.stable_dt}})
    h5.attr("/", k, v);
  h5.attr("/", "scheme", o.scheme);
  h5.attr("/", "steps", static_cast<std::int64_t>(s.steps));

  if (!failure.empty()) throw RunError(failure + fmt::format(" (data so far in {})", h5.partial_path().string()));
  if (interrupted_run)
    throw RunError(fmt::format("interrupted at t = {} (step {}); data so far in {}", solver.time(),
                               solver.steps(), h5.partial_path().string()));
  h5.commit();
  return s;
}

}  // namespace lf::sh
