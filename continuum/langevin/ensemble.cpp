#include "continuum/langevin/ensemble.hpp"

#include <functional>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <string>
#include <thread>

#include "common/error.hpp"
#include "common/rng.hpp"
#include "continuum/langevin/normal.hpp"
#include "continuum/langevin/reference.hpp"
#include "continuum/langevin/schemes/euler_maruyama.hpp"
#include "continuum/langevin/schemes/heun.hpp"
#include "continuum/langevin/schemes/sra1.hpp"
#include "continuum/langevin/schemes/strang_split.hpp"
#include "continuum/langevin/schemes/tamed_euler.hpp"

namespace lf::langevin {

const char* name(Init i) {
  switch (i) {
    case Init::Zero: return "zero";
    case Init::Mode: return "mode";
    case Init::Stationary: return "stationary";
  }
  return "?";
}

Init init_from_name(const std::string& s) {
  if (s == "zero") return Init::Zero;
  if (s == "mode") return Init::Mode;
  if (s == "stationary") return Init::Stationary;
  throw InputError("initial condition '" + s + "' is not one of: zero, mode, stationary");
}

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw InputError(what);
}

// Everything the hot loop needs, fixed before it starts.
struct Plan {
  EnsembleConfig cfg;
  std::int64_t n_seg = 0, burn_seg = 0, every = 1;  // segments of `every` steps
  std::int64_t samples_per_real = 0;
  std::int64_t trace_stride = 1, n_trace = 0;
  std::uint64_t block_size = 64, n_blocks = 0;
  int n_fine = 0, fine_factor = 1;
  double lo = 0, inv_w_fine = 0, r2_div = 0;
  double mode = 0;
  RadialReference::Sampler sampler;
};

// Per-thread accumulators (integer counts: order does not matter) and scratch space.
struct Worker {
  std::vector<std::int64_t> fine, phase;
  std::int64_t below = 0, above = 0;
  std::vector<double> xy, tr;  // the current realisation's samples and trace
};

// Per-block sums (reduced in block order, so floating-point results are deterministic).
struct Block {
  double sum_abs = 0, sum_abs2 = 0;
  std::int64_t samples = 0, steps = 0;
  std::vector<double> tr_abs, tr_abs2;
  std::int64_t tr_count = 0;
  std::uint64_t diverged = 0;
  double first_div = std::numeric_limits<double>::infinity();
  std::uint64_t first_div_real = 0;
};

// Advance L realisations (lanes) n steps in lockstep: their dependency chains interleave,
// which hides the latency of the divisions and square roots. Each lane does exactly the
// arithmetic it would do alone, so the grouping never changes a result. A lane that left
// the divergence radius (or turned NaN) gets its step recorded in div_step (it keeps
// computing harmless inf/NaN until the group ends). Returns true while any lane is alive.
template <int L, class S>
inline bool integrate(const S& sch, Rng* rng, const ZigguratTables& zt, double* x, double* y,
                      std::int64_t n, double r2_div, std::int64_t step0, std::int64_t* div_step) {
  double n1[L], n2[L];
  auto draw = [&] {
    for (int l = 0; l < L; ++l) {
      n1[l] = ziggurat_normal(rng[l], zt);
      n2[l] = ziggurat_normal(rng[l], zt);
    }
  };
  auto check = [&](std::int64_t k) {
    for (int l = 0; l < L; ++l)
      if (!(x[l] * x[l] + y[l] * y[l] <= r2_div) && div_step[l] < 0) [[unlikely]]
        div_step[l] = step0 + k + 1;
  };
  if constexpr (requires { S::kFused; }) {
    for (int l = 0; l < L; ++l) sch.begin(x[l], y[l]);
    for (std::int64_t k = 0; k + 1 < n; ++k) {
      draw();
      for (int l = 0; l < L; ++l) sch.inner(x[l], y[l], n1[l], n2[l]);
      check(k);
    }
    draw();
    for (int l = 0; l < L; ++l) sch.last(x[l], y[l], n1[l], n2[l]);
    check(n - 1);
  } else if constexpr (requires { S::kFourNormals; }) {
    double n3[L], n4[L];
    for (std::int64_t k = 0; k < n; ++k) {
      draw();
      for (int l = 0; l < L; ++l) {
        n3[l] = ziggurat_normal(rng[l], zt);
        n4[l] = ziggurat_normal(rng[l], zt);
      }
      for (int l = 0; l < L; ++l) sch.step(x[l], y[l], n1[l], n2[l], n3[l], n4[l]);
      check(k);
    }
  } else {
    for (std::int64_t k = 0; k < n; ++k) {
      draw();
      for (int l = 0; l < L; ++l) sch.step(x[l], y[l], n1[l], n2[l]);
      check(k);
    }
  }
  for (int l = 0; l < L; ++l)
    if (div_step[l] < 0) return true;
  return false;
}

// Realisations i0 .. i0+L-1 from t = 0 to the end; their samples binned into the worker's
// histograms and the block's sums unless they diverged.
// `abort` is polled every 256 sampling segments so that a long trajectory answers SIGINT
// within a fraction of a second; an aborted group contributes nothing (the run is discarded).
using AbortPoll = std::function<bool()>;

template <int L, class S>
void run_group(const S& sch, const Plan& p, std::uint64_t i0, Worker& w, Block& blk,
               std::vector<std::vector<double>>& series, const AbortPoll& abort) {
  const ZigguratTables& zt = ziggurat_tables();
  const EnsembleConfig& c = p.cfg;
  const double two_pi = 2.0 * M_PI;
  Rng rng[L];
  double x[L], y[L];
  std::int64_t div_step[L];
  for (int l = 0; l < L; ++l) {
    rng[l].reseed(c.seed, i0 + l);
    x[l] = y[l] = 0.0;
    div_step[l] = -1;
    if (c.init != Init::Zero) {
      const double r = c.init == Init::Mode ? p.mode : p.sampler(rng[l].uniform());
      const double phi = two_pi * rng[l].uniform();
      x[l] = r * std::cos(phi);
      y[l] = r * std::sin(phi);
    }
  }
  // Scratch layout: lane l's samples at xy[2 (l S + k)], its trace at tr[2 (l T + k)].
  const std::int64_t S_ = p.samples_per_real, T_ = p.n_trace;
  auto trace = [&](std::int64_t k) {
    for (int l = 0; l < L; ++l) {
      const double r2 = x[l] * x[l] + y[l] * y[l];
      w.tr[2 * (l * T_ + k)] = std::sqrt(r2);
      w.tr[2 * (l * T_ + k) + 1] = r2;
    }
  };
  std::int64_t ns = 0, nt = 0, seg = 0;
  trace(nt++);
  for (seg = 1; seg <= p.n_seg; ++seg) {
    if ((seg & 255) == 0 && abort && abort()) return;
    const bool any = integrate<L>(sch, rng, zt, x, y, p.every, p.r2_div, (seg - 1) * p.every, div_step);
    if (!any) break;
    if (seg > p.burn_seg) {
      for (int l = 0; l < L; ++l) {
        w.xy[2 * (l * S_ + ns)] = x[l];
        w.xy[2 * (l * S_ + ns) + 1] = y[l];
      }
      ++ns;
    }
    if (seg % p.trace_stride == 0) trace(nt++);
  }
  const std::int64_t full_steps = p.n_seg * p.every;
  const double phase_scale = c.phase_bins / two_pi;
  for (int l = 0; l < L; ++l) {
    const std::uint64_t i = i0 + l;
    if (div_step[l] >= 0) {
      blk.steps += div_step[l];
      ++blk.diverged;
      const double t = static_cast<double>(div_step[l]) * c.dt;
      if (t < blk.first_div) {
        blk.first_div = t;
        blk.first_div_real = i;
      }
      continue;  // a diverged realisation contributes nothing
    }
    blk.steps += full_steps;
    std::vector<double>* ser = i < static_cast<std::uint64_t>(c.acf_realisations) ? &series[i] : nullptr;
    if (ser) ser->reserve(std::min<std::size_t>(ns, c.acf_max_samples));
    const double* xy = &w.xy[2 * l * S_];
    for (std::int64_t k = 0; k < ns; ++k) {
      const double sx = xy[2 * k], sy = xy[2 * k + 1];
      const double r2 = sx * sx + sy * sy, r = std::sqrt(r2);
      blk.sum_abs += r;
      blk.sum_abs2 += r2;
      const double f = (r - p.lo) * p.inv_w_fine;
      // common/histogram.hpp's rule: bins [e_i, e_i+1), the top bin closed
      if (f < 0) ++w.below;
      else if (f > p.n_fine) ++w.above;
      else ++w.fine[std::min(static_cast<std::size_t>(f), static_cast<std::size_t>(p.n_fine) - 1)];
      const int pb = static_cast<int>((std::atan2(sy, sx) + M_PI) * phase_scale);
      w.phase[std::clamp(pb, 0, c.phase_bins - 1)]++;
      if (ser && ser->size() < c.acf_max_samples) ser->push_back(r);
    }
    blk.samples += ns;
    const double* tr = &w.tr[2 * l * T_];
    for (std::int64_t k = 0; k < nt; ++k) {
      blk.tr_abs[k] += tr[2 * k];
      blk.tr_abs2[k] += tr[2 * k + 1];
    }
    ++blk.tr_count;
  }
}

constexpr int kLanes = 4;

template <class S>
void run_block(const S& sch, const Plan& p, std::uint64_t b, Worker& w, Block& blk,
               std::vector<std::vector<double>>& series, const AbortPoll& abort) {
  const EnsembleConfig& c = p.cfg;
  const std::uint64_t i0 = b * p.block_size, i1 = std::min(c.realisations, i0 + p.block_size);
  blk.tr_abs.assign(p.n_trace, 0.0);
  blk.tr_abs2.assign(p.n_trace, 0.0);
  std::uint64_t i = i0;
  if (c.interleave)
    for (; i + kLanes <= i1; i += kLanes) run_group<kLanes>(sch, p, i, w, blk, series, abort);
  for (; i < i1; ++i) run_group<1>(sch, p, i, w, blk, series, abort);
}

Plan make_plan(const EnsembleConfig& cfg) {
  Plan p;
  p.cfg = resolve(cfg);
  const EnsembleConfig& c = p.cfg;
  p.every = std::max<std::int64_t>(1, std::llround(c.t_sample / c.dt));
  const std::int64_t steps = std::llround(c.t_end / c.dt);
  p.n_seg = std::max<std::int64_t>(1, steps / p.every);
  p.burn_seg = static_cast<std::int64_t>(std::ceil(c.t_burn / (c.dt * p.every) - 1e-9));
  if (p.burn_seg >= p.n_seg)
    throw InputError("burn-in (" + std::to_string(c.t_burn) + ") leaves no sample before the end time " +
                     std::to_string(c.t_end) + "; lower --burn-in or raise --time");
  p.samples_per_real = p.n_seg - p.burn_seg;
  p.trace_stride = std::max<std::int64_t>(1, (p.n_seg + c.trace_points - 1) / c.trace_points);
  p.n_trace = p.n_seg / p.trace_stride + 1;
  p.block_size = std::max<std::uint64_t>(64, (c.realisations + 1023) / 1024);
  p.n_blocks = (c.realisations + p.block_size - 1) / p.block_size;
  p.fine_factor = std::max(1, 2048 / c.bins);
  p.n_fine = c.bins * p.fine_factor;
  p.lo = c.r_min;
  p.inv_w_fine = p.n_fine / (c.r_max - c.r_min);
  p.r2_div = c.divergence_radius * c.divergence_radius;
  p.mode = c.eq.mode();
  if (c.init == Init::Stationary) p.sampler = RadialReference(c.eq).sampler();
  return p;
}

template <class S>
EnsembleResult execute(const Plan& p, const EnsembleHooks& hooks) {
  const EnsembleConfig& c = p.cfg;
  const S sch(c.eq, c.dt);
  std::vector<Block> blocks(p.n_blocks);
  std::vector<std::vector<double>> series(
      std::min<std::uint64_t>(c.realisations, static_cast<std::uint64_t>(c.acf_realisations)));
  const int nthreads = std::max(1, std::min<int>(c.threads, static_cast<int>(p.n_blocks)));
  std::vector<Worker> workers(nthreads);
  for (auto& w : workers) {
    w.fine.assign(p.n_fine, 0);
    w.phase.assign(c.phase_bins, 0);
    w.xy.assign(2 * kLanes * p.samples_per_real, 0.0);
    w.tr.assign(2 * kLanes * p.n_trace, 0.0);
  }
  std::atomic<std::uint64_t> next{0}, finished{0};
  std::atomic<bool> stopped{false};
  std::mutex hook_mutex;
  const AbortPoll abort = [&]() -> bool {
    if (stopped) return true;
    if (hooks.stop) {
      std::lock_guard<std::mutex> lk(hook_mutex);
      if (hooks.stop()) stopped = true;
    }
    return stopped;
  };
  auto work = [&](int t) {
    for (;;) {
      if (abort()) return;
      const std::uint64_t b = next.fetch_add(1);
      if (b >= p.n_blocks) return;
      run_block(sch, p, b, workers[t], blocks[b], series, abort);
      const std::uint64_t f = ++finished;
      if (hooks.progress) {
        std::lock_guard<std::mutex> lk(hook_mutex);
        hooks.progress(static_cast<double>(f) / p.n_blocks);
      }
    }
  };
  const auto t0 = std::chrono::steady_clock::now();
  if (nthreads == 1) {
    work(0);
  } else {
    std::vector<std::thread> pool;
    for (int t = 0; t < nthreads; ++t) pool.emplace_back(work, t);
    for (auto& th : pool) th.join();
  }
  const auto t1 = std::chrono::steady_clock::now();

  EnsembleResult r;
  r.config = c;
  r.interrupted = stopped;
  r.wall_seconds = std::chrono::duration<double>(t1 - t0).count();
  r.steps = p.n_seg * p.every;
  r.burn_steps = p.burn_seg * p.every;
  r.sample_every = p.every;
  r.fine_factor = p.fine_factor;
  r.fine_counts.assign(p.n_fine, 0);
  r.phase_counts.assign(c.phase_bins, 0);
  for (const auto& w : workers) {
    for (int k = 0; k < p.n_fine; ++k) r.fine_counts[k] += w.fine[k];
    for (int k = 0; k < c.phase_bins; ++k) r.phase_counts[k] += w.phase[k];
    r.below += w.below;
    r.above += w.above;
  }
  r.counts.assign(c.bins, 0);
  for (int k = 0; k < p.n_fine; ++k) r.counts[k / p.fine_factor] += r.fine_counts[k];
  r.edges.resize(c.bins + 1);
  for (int k = 0; k <= c.bins; ++k) r.edges[k] = c.r_min + (c.r_max - c.r_min) * k / c.bins;

  double sa = 0, sa2 = 0;
  std::int64_t trc = 0;
  std::vector<double> ta(p.n_trace, 0.0), ta2(p.n_trace, 0.0);
  double first = std::numeric_limits<double>::infinity();
  for (std::uint64_t b = 0; b < p.n_blocks; ++b) {  // block order: deterministic
    const Block& k = blocks[b];
    sa += k.sum_abs;
    sa2 += k.sum_abs2;
    r.samples += k.samples;
    r.realisation_steps += static_cast<double>(k.steps);
    r.diverged += k.diverged;
    if (k.first_div < first) {
      first = k.first_div;
      r.first_divergence_realisation = k.first_div_real;
    }
    if (!k.tr_abs.empty()) {
      for (std::int64_t j = 0; j < p.n_trace; ++j) {
        ta[j] += k.tr_abs[j];
        ta2[j] += k.tr_abs2[j];
      }
      trc += k.tr_count;
    }
  }
  if (r.diverged) r.first_divergence_time = first;
  if (r.samples > 0) {
    r.mean_abs = sa / r.samples;
    r.mean_abs2 = sa2 / r.samples;
  } else {
    r.mean_abs = r.mean_abs2 = std::numeric_limits<double>::quiet_NaN();
  }
  r.trace_t.resize(p.n_trace);
  r.trace_mean_abs.resize(p.n_trace);
  r.trace_mean_abs2.resize(p.n_trace);
  for (std::int64_t j = 0; j < p.n_trace; ++j) {
    r.trace_t[j] = static_cast<double>(j * p.trace_stride * p.every) * c.dt;
    r.trace_mean_abs[j] = trc ? ta[j] / trc : std::numeric_limits<double>::quiet_NaN();
    r.trace_mean_abs2[j] = trc ? ta2[j] / trc : std::numeric_limits<double>::quiet_NaN();
  }
  for (auto& s : series)
    if (!s.empty()) r.series.push_back(std::move(s));
  return r;
}

template <int M>
EnsembleResult dispatch_scheme(const Plan& p, const EnsembleHooks& h) {
  switch (p.cfg.scheme) {
    case Scheme::EulerMaruyama: return execute<EulerMaruyama<Drift<M>>>(p, h);
    case Scheme::Heun: return execute<Heun<Drift<M>>>(p, h);
    case Scheme::Tamed: return execute<TamedEuler<Drift<M>>>(p, h);
    case Scheme::Split: return execute<StrangSplit<Drift<M>>>(p, h);
    case Scheme::SRA1: return execute<SRA1<Drift<M>>>(p, h);
  }
  throw InputError("unknown scheme");
}

}  // namespace

EnsembleConfig resolve(const EnsembleConfig& in) {
  EnsembleConfig c = in;
  c.eq.validate();
  require(std::isfinite(c.dt) && c.dt > 0, "dt must be > 0, got " + std::to_string(c.dt));
  require(std::isfinite(c.t_end) && c.t_end >= c.dt,
          "end time must be >= dt, got time = " + std::to_string(c.t_end));
  require(c.t_end / c.dt <= 1e13, "time/dt exceeds 1e13 steps");
  require(c.realisations >= 1 && c.realisations <= 10'000'000'000ull,
          "realisations must be in [1, 1e10], got " + std::to_string(c.realisations));
  require(c.bins >= 2 && c.bins <= 100000, "bins must be in [2, 100000]");
  require(c.phase_bins >= 1 && c.phase_bins <= 100000, "phase bins must be in [1, 100000]");
  require(c.threads >= 1 && c.threads <= 1024, "threads must be in [1, 1024]");
  require(c.acf_realisations >= 0, "acf realisations must be >= 0");
  require(c.trace_points >= 1, "trace points must be >= 1");
  // The exact OU sub-step of the splitting multiplies by e^(eps dt) and its noise by
  // e^(2 eps dt): beyond eps dt ~ 350 that overflows a double.
  require(!(c.scheme == Scheme::Split && c.eq.eps * c.dt > 300.0),
          "the split scheme needs eps * dt <= 300 (e^(2 eps dt) overflows beyond), got eps * dt = " +
              std::to_string(c.eq.eps * c.dt));
  const double tau = c.eq.relaxation_time();
  if (c.t_burn < 0) c.t_burn = std::min(10.0 * tau, 0.5 * c.t_end);
  require(c.t_burn < c.t_end, "burn-in must be shorter than the end time");
  if (c.t_sample < 0) c.t_sample = std::min(std::max(c.dt, 0.5 * tau), c.t_end - c.t_burn);
  require(c.t_sample >= c.dt * (1 - 1e-9) || c.t_sample <= 0,
          "sample interval must be >= dt, got " + std::to_string(c.t_sample));
  c.t_sample = std::max(c.t_sample, c.dt);
  if (c.r_min < 0 || c.r_max < 0) {
    const RadialReference ref(c.eq);
    const double q0 = ref.quantile(1e-7), q1 = ref.quantile(1.0 - 1e-7);
    const double span = q1 - q0;
    if (c.r_min < 0) c.r_min = (q0 - 0.1 * span < 0.25 * span) ? 0.0 : q0 - 0.1 * span;
    if (c.r_max < 0) c.r_max = q1 + 0.1 * span;
  }
  require(c.r_max > c.r_min, "histogram range must have r_max > r_min");
  if (c.divergence_radius < 0) c.divergence_radius = 1e3 * std::max(1.0, c.r_max);
  require(c.divergence_radius > c.r_max, "divergence radius must exceed the histogram range");
  return c;
}

EnsembleResult run_ensemble(const EnsembleConfig& cfg, const EnsembleHooks& hooks) {
  const Plan p = make_plan(cfg);
  switch (p.cfg.eq.model) {
    case Model::Linear: return dispatch_scheme<0>(p, hooks);
    case Model::Cubic: return dispatch_scheme<1>(p, hooks);
    case Model::Quintic: return dispatch_scheme<2>(p, hooks);
  }
  throw InputError("unknown model");
}

}  // namespace lf::langevin
