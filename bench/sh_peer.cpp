// Our side of the XMDS2 comparison (bench/peers/xmds2_sh.sh): the same stochastic
// Swift-Hohenberg problem as the generated XMDS2 scripts (L = N pi/8, eps = 0.1, k_c = 1,
// w0 = 0.3 cos x + 0.2 sin(x/2) + 0.1 cos(1.25 x + 0.3)), timed over the stepping loop only
// (like XMDS2's <benchmark/>, planning excluded), plus the deterministic error at T
// against the CVODE reference, which it also writes out for the XMDS2 side.
//   sh_peer N DT T ETA_PRIME SCHEME [REFERENCE_OUT.txt]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <numbers>
#include <string>

#include "continuum/sh/reference.hpp"
#include "continuum/sh/solver.hpp"

using namespace lf::sh;

namespace {
double cpu_now() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 6) {
    std::fprintf(stderr, "usage: sh_peer N DT T ETA_PRIME SCHEME [REFERENCE_OUT]\n");
    return 2;
  }
  const std::size_t N = std::strtoul(argv[1], nullptr, 10);
  const double dt = std::atof(argv[2]), T = std::atof(argv[3]), etap = std::atof(argv[4]);
  const std::string scheme = argv[5];
  Grid g{N * std::numbers::pi / 8, N};
  std::vector<double> w0(N);
  for (std::size_t j = 0; j < N; ++j) {
    const double x = g.x(j);
    w0[j] = 0.3 * std::cos(x) + 0.2 * std::sin(0.5 * x) + 0.1 * std::cos(1.25 * x + 0.3);
  }
  const auto steps = static_cast<std::size_t>(std::llround(T / dt));
  SolverOptions o;
  o.grid = g;
  o.scheme = scheme;
  o.dt = dt;
  o.planner = Planner::Measure;
  o.seed = 1;

  SwiftHohenberg noisy(0.1, 1.0, etap);
  Solver s(noisy, o);
  s.set_state(w0);
  const double c0 = cpu_now();
  const auto t0 = std::chrono::steady_clock::now();
  s.advance(steps);
  const double cpu = cpu_now() - c0;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  double err = NAN;
  if (argc > 6) {
    SwiftHohenberg det(0.1, 1.0, 0.0);
    ReferenceOptions ro;
    ro.rtol = 1e-12;
    ro.atol = 1e-14;
    const auto ref = reference_solve(det, g, Dealias::None, w0, T, ro);
    std::ofstream f(argv[6]);
    f.precision(17);
    for (double v : ref) f << v << '\n';
    Solver d(det, o);
    d.set_state(w0);
    d.advance(steps);
    const auto w = d.real_state();
    double e = 0, r = 0;
    for (std::size_t j = 0; j < N; ++j) {
      e += (w[j] - ref[j]) * (w[j] - ref[j]);
      r += ref[j] * ref[j];
    }
    err = std::sqrt(e / r);
  }
  std::printf("scheme=%s N=%zu dt=%g steps=%zu wall_s=%.6f cpu_s=%.6f us_per_step_cpu=%.4f "
              "us_per_step_wall=%.4f det_rel_error=%.6e\n",
              scheme.c_str(), N, dt, steps, wall, cpu, 1e6 * cpu / steps, 1e6 * wall / steps, err);
  return 0;
}
