// Work-precision of the fixed-step Swift-Hohenberg schemes, and the largest stable dt of
// each, for N = 256, 1024, 4096 (dx = pi/8: 16 points per roll wavelength, k_max = 8,
// max|lambda| = 3969). Deterministic problem (noise off), eps = 0.1, k_c = 1, smooth random
// data of rms 0.3 (|k| < 1.5), integrated to T = 10; error = relative L2 distance at T to the
// SUNDIALS CVODE reference (rtol 1e-12). Time = CPU seconds of the run (median of 3; the
// machine is shared, CPU time is the steadier measure), wall seconds alongside. A dt that
// does not divide T is shortened to T / ceil(T / dt), so every run ends exactly at T.
//   build/bin/sh_work_precision [OUTDIR]   -> OUTDIR/sh_work_precision.csv, sh_stable_dt.csv
// (not a Google Benchmark program: each point is a whole run with its own error.)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "common/rng.hpp"
#include "continuum/sh/reference.hpp"
#include "continuum/sh/solver.hpp"

namespace {
using namespace lf::sh;

constexpr double kT = 10.0;

double cpu_now() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

std::vector<double> initial(const Grid& g) {
  lf::Rng rng(2026, 7);
  Spectral sp(g.N, Planner::Estimate);
  std::vector<cplx> w(g.modes(), 0.0);
  for (std::size_t m = 1; m < g.modes(); ++m)
    if (g.k(m) < 1.5) w[m] = cplx(rng.normal(), rng.normal());
  std::vector<double> x(g.N);
  sp.backward(w.data(), x.data());
  double rms = 0;
  for (double v : x) rms += v * v;
  rms = std::sqrt(rms / g.N);
  for (double& v : x) v *= 0.3 / rms;
  return x;
}

struct Outcome {
  bool stable = true;
  double err = 0, cpu = 0, wall = 0;
  std::uint64_t steps = 0;
};

Outcome run(const Model& model, const Grid& g, const std::string& scheme, double dt, double T,
            const std::vector<double>& w0, const std::vector<double>* ref) {
  SolverOptions o;
  o.grid = g;
  o.scheme = scheme;
  o.dt = T / std::ceil(T / dt - 1e-9);
  o.planner = Planner::Measure;
  Solver s(model, o);
  s.set_state(w0);
  Outcome out;
  // whole steps that land exactly on T (dt is the caller's when it divides T)
  const auto n = static_cast<std::uint64_t>(std::ceil(T / dt - 1e-9));
  const double c0 = cpu_now();
  const auto t0 = std::chrono::steady_clock::now();
  try {
    s.advance(n);
  } catch (const lf::RunError&) {
    out.stable = false;
  }
  out.cpu = cpu_now() - c0;
  out.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.steps = s.steps();
  if (out.stable && ref) {
    const auto w = s.real_state();
    double e = 0, r = 0;
    for (std::size_t j = 0; j < g.N; ++j) {
      e += (w[j] - (*ref)[j]) * (w[j] - (*ref)[j]);
      r += (*ref)[j] * (*ref)[j];
    }
    out.err = std::sqrt(e / r);
  }
  return out;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 2 || (argc == 2 && argv[1][0] == '-')) {  // not a Google Benchmark program: no flags
    std::fprintf(stderr, "usage: %s [OUT_DIR]   (writes sh_work_precision.csv and sh_stable_dt.csv; default bench/results)\n",
                 argv[0]);
    return 2;
  }
  const std::filesystem::path dir = argc > 1 ? argv[1] : "bench/results";
  std::filesystem::create_directories(dir);
  std::ofstream wp(dir / "sh_work_precision.csv"), sd(dir / "sh_stable_dt.csv");
  wp << "N,L,scheme,dt,steps,rel_error,cpu_s,wall_s,stable\n";
  sd << "N,L,scheme,largest_stable_dt,linear_limit_dt,rel_error_at_that_dt\n";
  SwiftHohenberg model(0.1, 1.0, 0.0);
  const std::vector<std::pair<std::string, std::vector<double>>> plan = {
      {"etdrk4", {1.0, 0.5, 0.25, 0.125, 0.0625, 0.03125, 0.015625}},
      {"rk4", {6.9e-4, 6.25e-4, 5e-4, 4e-4, 2.5e-4}},
      {"etd1", {0.5, 0.2, 0.1, 0.05, 0.02, 0.01, 0.005, 0.002, 0.001}},
      {"imex_euler", {0.5, 0.2, 0.1, 0.05, 0.02, 0.01, 0.005, 0.002, 0.001}},
  };
  for (std::size_t N : {256u, 1024u, 4096u}) {
    Grid g{N * std::numbers::pi / 8, N};
    const auto w0 = initial(g);
    lf::sh::ReferenceStats st;
    const double c0 = cpu_now();
    lf::sh::ReferenceOptions ro;
    ro.rtol = 1e-12;
    ro.atol = 1e-14;
    const auto ref = reference_solve(model, g, Dealias::None, w0, kT, ro, &st);
    std::fprintf(stderr, "N=%zu: CVODE reference %ld steps, %ld rhs, %.2f s CPU\n", N, st.steps,
                 st.rhs_evals, cpu_now() - c0);
    for (const auto& [scheme, dts] : plan) {
      for (double dt : dts) {
        std::vector<double> cpu, wall;
        Outcome o;
        // at least 3 runs and 0.2 s of CPU in all, so that short runs are timed well too
        double total = 0;
        for (int rep = 0; rep < 500 && (rep < 3 || total < 0.2); ++rep) {
          o = run(model, g, scheme, dt, kT, w0, &ref);
          cpu.push_back(o.cpu);
          wall.push_back(o.wall);
          total += o.cpu;
          if (!o.stable) break;
        }
        wp << N << ',' << g.L << ',' << scheme << ',' << dt << ',' << o.steps << ','
           << (o.stable ? o.err : std::numeric_limits<double>::quiet_NaN()) << ',' << median(cpu) << ','
           << median(wall) << ',' << (o.stable ? 1 : 0) << '\n';
        std::fprintf(stderr, "  %-10s dt %-9g err %.3e cpu %.4f s%s\n", scheme.c_str(), dt, o.err,
                     median(cpu), o.stable ? "" : "  UNSTABLE");
      }
      // largest stable dt: bisection in log dt; stable = no blow-up over max(20, 100 dt)
      double lo = 1e-5, hi = 1e3;
      auto stable = [&](double dt) {
        return run(model, g, scheme, dt, std::max(20.0, 100 * dt), w0, nullptr).stable;
      };
      if (stable(hi)) lo = hi;
      while (hi / lo > 1.005 && lo < hi) {
        const double mid = std::sqrt(lo * hi);
        (stable(mid) ? lo : hi) = mid;
      }
      const Outcome at = run(model, g, scheme, lo, kT, w0, &ref);
      Semilinear p(model, g, Dealias::None, Planner::Estimate);
      const double lin = make_scheme(scheme, p, 0.1)->stable_dt();
      sd << N << ',' << g.L << ',' << scheme << ',' << lo << ',' << lin << ',' << at.err << '\n';
      std::fprintf(stderr, "  %-10s largest stable dt %.4g (linear limit %g), error there %.3e\n",
                   scheme.c_str(), lo, lin, at.err);
      wp.flush();
      sd.flush();
    }
  }
  return 0;
}
