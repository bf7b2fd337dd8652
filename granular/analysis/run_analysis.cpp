#include "granular/analysis/run_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "common/error.hpp"
#include "common/h5.hpp"
#include "common/provenance.hpp"
#include "common/scene.hpp"
#include "common/block_average.hpp"
#include "granular/analysis/convection_intensity.hpp"
#include "granular/scene_schema.hpp"

namespace lf::granular::analysis {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double attr_or(const H5Reader& in, const std::string& obj, const std::string& name, double def) {
  try {
    return in.attr_real(obj, name);
  } catch (const InputError&) {
    return def;
  }
}

// A run file's datasets are read together, so their shapes must agree; a damaged or foreign
// file is refused here, naming the dataset, instead of tripping the analysis' preconditions
// (found by the h5 fuzz target: /columns/n and /columns/vz of different lengths).
std::vector<std::size_t> dims(const H5Reader& in, const std::string& name, std::size_t rank) {
  auto d = in.shape(name);
  if (d.size() != rank)
    throw InputError(fmt::format("'{}': dataset '{}' has {} dimensions, {} expected", in.path().string(), name,
                                 d.size(), rank));
  return d;
}
std::vector<double> real_sized(const H5Reader& in, const std::string& name, std::size_t want, const std::string& like) {
  auto v = in.real(name);
  if (v.size() != want)
    throw InputError(fmt::format("'{}': dataset '{}' has {} values, {} expected from the shape of '{}'",
                                 in.path().string(), name, v.size(), want, like));
  return v;
}
// A stored step or count that the analysis divides by or steps with.
double attr_positive(const H5Reader& in, const std::string& obj, const std::string& name, bool zero_ok = false) {
  const double v = in.attr_real(obj, name);
  if (!std::isfinite(v) || v < 0 || (v == 0 && !zero_ok))
    throw InputError(fmt::format("'{}': attribute '{}' of '{}' is {}, a {} number expected", in.path().string(),
                                 name, obj, v, zero_ok ? "non-negative" : "positive"));
  return v;
}

// Time average of a series with its blocking error, NaN entries left out.
MeanError finite_mean(const std::vector<double>& x) {
  std::vector<double> f;
  for (double v : x)
    if (std::isfinite(v)) f.push_back(v);
  if (f.empty()) return {kNaN, kNaN, 0};
  return block_mean(f);
}

// Consecutive frames [f0, f1) of stored fields (mean v_z and particle-sample counts per bin,
// `per` bins a frame) merged into one: count-weighted means, counts and samples summed.
struct Frame {
  std::vector<double> vz, count;
  double samples = 0;
};
Frame merge_frames(const std::vector<double>& vz, const std::vector<double>& count, const std::vector<double>& samples,
                   std::size_t per, std::size_t f0, std::size_t f1) {
  Frame m{std::vector<double>(per, 0.0), std::vector<double>(per, 0.0), 0.0};
  for (std::size_t f = f0; f < f1; ++f) {
    m.samples += samples[f];
    for (std::size_t i = 0; i < per; ++i) {
      m.vz[i] += vz[f * per + i] * count[f * per + i];
      m.count[i] += count[f * per + i];
    }
  }
  for (std::size_t i = 0; i < per; ++i) m.vz[i] = m.count[i] > 0 ? m.vz[i] / m.count[i] : 0.0;
  return m;
}

void convection(const H5Reader& in, const AnalysisOptions& opt, nlohmann::json& j, AnalysisResult& r,
                double A_omega) {
  const auto shape = dims(in, "/fields/vz", 2);
  const std::size_t nz = shape[0], nx = shape[1], per = nz * nx;
  const double samples = attr_positive(in, "/fields", "samples", true);
  const auto ci = convection_intensity(in.real("/fields/vz"), real_sized(in, "/fields/count", per, "/fields/vz"), nz,
                                       nx, samples, opt.min_occupancy);
  // errors: C of each block of observe.block_dt, regrouped into opt.blocks parts
  const auto bs = in.real("/fields/block_samples");
  const std::size_t nb = bs.size();
  const auto bvz = real_sized(in, "/fields/block_vz", nb * per, "/fields/block_samples and /fields/vz");
  const auto bcnt = real_sized(in, "/fields/block_count", nb * per, "/fields/block_samples and /fields/vz");
  const std::size_t B = std::min<std::size_t>(static_cast<std::size_t>(opt.blocks), nb);
  for (std::size_t p = 0; p < B; ++p) {
    const Frame f = merge_frames(bvz, bcnt, bs, per, p * nb / B, (p + 1) * nb / B);
    r.C_blocks.push_back(convection_intensity(f.vz, f.count, nz, nx, f.samples, opt.min_occupancy).C);
  }
  const auto e = over_blocks(r.C_blocks);
  j["C_mean"] = ci.C;
  j["C_err"] = e.error;
  j["C_z"] = ci.row >= 0 ? real_sized(in, "/fields/z", nz, "/fields/vz")[static_cast<std::size_t>(ci.row)] : kNaN;
  j["C_star"] = ci.C / A_omega;
  j["C_star_err"] = e.error / A_omega;
  j["field_samples"] = samples;
  // The second reading: C(t) of short-time fields of opt.c_window_periods drive periods
  // (the paper's Fig. fig:FluctuatingConvection: "each averaged over 5 oscillation periods"),
  // made exactly from the stored windows (count-weighted means of consecutive windows), so
  // that the windows themselves can stay as short as F_v needs; then its time average.
  const auto ws = dims(in, "/fields/window_vz", 3);
  const std::size_t nw = ws[0], wper = ws[1] * ws[2];
  const double stored = attr_or(in, "/fields", "window_periods", 1.0);
  if (!(stored > 0) || !std::isfinite(stored))
    throw InputError(fmt::format("'{}': attribute 'window_periods' of '/fields' is {}, a positive number expected",
                                 in.path().string(), stored));
  const auto group = static_cast<std::size_t>(std::clamp(std::round(opt.c_window_periods / stored), 1.0, 1e9));
  const auto wt = real_sized(in, "/fields/window_t", nw, "/fields/window_vz"), wvz = in.real("/fields/window_vz"),
             wcnt = real_sized(in, "/fields/window_count", nw * wper, "/fields/window_vz"),
             wsmp = real_sized(in, "/fields/window_samples", nw, "/fields/window_vz");
  std::vector<double> gvz, gcnt, gsmp;
  r.t_windows.clear();
  for (std::size_t w0 = 0; w0 + group <= nw; w0 += group) {
    const Frame f = merge_frames(wvz, wcnt, wsmp, wper, w0, w0 + group);
    gvz.insert(gvz.end(), f.vz.begin(), f.vz.end());
    gcnt.insert(gcnt.end(), f.count.begin(), f.count.end());
    gsmp.push_back(f.samples);
    double t = 0;
    for (std::size_t w = w0; w < w0 + group; ++w) t += wt[w] / static_cast<double>(group);
    r.t_windows.push_back(t);
  }
  r.C_t = convection_series(gvz, gcnt, gsmp, ws[1], ws[2], opt.min_occupancy);
  j["C_t_window_periods"] = static_cast<double>(group) * stored;
  const auto ct = finite_mean(r.C_t);
  j["C_t_mean"] = ct.mean;
  j["C_t_err"] = ct.error;
  j["C_t_star"] = ct.mean / A_omega;
  j["C_t_star_err"] = ct.error / A_omega;
}

void correlation(const H5Reader& in, const AnalysisOptions& opt, nlohmann::json& j, AnalysisResult& r) {
  const auto shape = dims(in, "/fields/window_vz", 3);
  const std::size_t nw = shape[0], nb = shape[1] * shape[2];
  const double dt = attr_positive(in, "/fields", "window_duration");
  j["windows"] = nw;
  j["window_duration"] = dt;
  if (nw < 8) {
    j["tau_v"] = kNaN;
    j["tau_v_err"] = kNaN;
    j["tau_v_fit_window"] = {kNaN, kNaN};
    j["tau_v_resolved"] = false;
    return;
  }
  const auto vx = real_sized(in, "/fields/window_vx", nw * nb, "/fields/window_vz"), vz = in.real("/fields/window_vz");
  const auto cnt = real_sized(in, "/fields/window_count", nw * nb, "/fields/window_vz"),
             ws = real_sized(in, "/fields/window_samples", nw, "/fields/window_vz");
  std::vector<double> occ(nb, 0.0);
  double stot = 0;
  for (double s : ws) stot += s;
  for (std::size_t w = 0; w < nw; ++w)
    for (std::size_t b = 0; b < nb; ++b) occ[b] += cnt[w * nb + b];
  for (double& o : occ) o /= std::max(stot, 1.0);
  CorrelationOptions co{opt.min_occupancy, opt.fit_hi, opt.fit_lo, opt.tail_excess, opt.noise_sigmas};
  VelocityCorrelation vc(nw, nb, dt);
  r.fv = vc.compute(vx, vz, cnt, occ, co);
  // block errors of tau_v
  std::vector<double> taus;
  const std::size_t B = static_cast<std::size_t>(opt.blocks);
  const std::size_t len = nw / std::max<std::size_t>(B, 1);
  if (B >= 2 && len >= 8) {
    VelocityCorrelation vb(len, nb, dt);
    for (std::size_t p = 0; p < B; ++p) {
      const std::size_t off = p * len * nb;
      const auto sub = [&](const std::vector<double>& v) {
        return std::span<const double>(v.data() + off, len * nb);
      };
      taus.push_back(vb.compute(sub(vx), sub(vz), sub(cnt), occ, co).fit.tau_v);
    }
  }
  const auto e = over_blocks(taus);
  j["tau_v"] = r.fv.fit.tau_v;
  j["tau_v_err"] = std::isfinite(e.error) ? e.error : r.fv.fit.tau_v_err;
  j["tau_v_fit_error"] = r.fv.fit.tau_v_err;
  j["tau_v_fit_window"] = {r.fv.fit.window_lo, r.fv.fit.window_hi};
  j["tau_v_floor"] = r.fv.fit.floor;
  // resolved: the fitted tail falls by at least 1/e across the fit window; a longer tau_v is
  // an extrapolation of a barely decaying tail (near the transition), not a measurement
  const double tau = r.fv.fit.tau_v;
  j["tau_v_resolved"] = std::isfinite(tau) && r.fv.fit.window_hi - r.fv.fit.window_lo >= tau;
  j["F_v_bins"] = r.fv.bins_used;
}

// The mode k of the short-time v_z at the window-grid row nearest height z, as [window][x]
// (the "height" reading of v_z(x, t)); empty when the run has fewer than two windows.
std::vector<double> window_row(const H5Reader& in, double z, std::size_t& nwx, double& wdx) {
  const auto ws = dims(in, "/fields/window_vz", 3);
  const std::size_t nw = ws[0], nwz = ws[1];
  nwx = ws[2];
  const auto wz = real_sized(in, "/fields/wz", nwz, "/fields/window_vz"),
             wx = real_sized(in, "/fields/wx", nwx, "/fields/window_vz");
  wdx = nwx > 1 ? wx[1] - wx[0] : 1.0;
  if (nw < 2 || !std::isfinite(z) || nwz == 0 || nwx == 0) return {};
  std::size_t row = 0;
  for (std::size_t i = 1; i < nwz; ++i)
    if (std::abs(wz[i] - z) < std::abs(wz[row] - z)) row = i;
  const auto v = in.real("/fields/window_vz");
  std::vector<double> out(nw * nwx);
  for (std::size_t w = 0; w < nw; ++w)
    for (std::size_t x = 0; x < nwx; ++x) out[w * nwx + x] = v[(w * nwz + row) * nwx + x];
  return out;
}

void amplitudes(const H5Reader& in, const AnalysisOptions& opt, nlohmann::json& j, AnalysisResult& r,
                const std::vector<double>& n, const std::vector<double>& vz, std::size_t nt, std::size_t nx,
                double dx, double N, double omega) {
  const double k_c = r.sk.k_c, lx = static_cast<double>(nx) * dx;
  // the readings of v_z(x, t), each at k_c with its time mean kept (the paper's A_c)
  const auto col = mode_amplitude(vz, nx, dx, 0, nt, k_c, omega, TimeMean::Keep);
  const auto flux = mode_amplitude(column_flux(n, vz, nx, N), nx, dx, 0, nt, k_c, omega, TimeMean::Keep);
  std::size_t nwx = 0;
  double wdx = 1;
  const auto row = window_row(in, j.value("C_z", kNaN), nwx, wdx);
  const auto height = row.empty() ? std::vector<double>{}
                                   : mode_amplitude(row, nwx, wdx, 0, row.size() / nwx, k_c, omega, TimeMean::Keep);
  j["A_col_mean"] = finite_mean(col).mean;
  j["A_flux_mean"] = finite_mean(flux).mean;
  j["A_height_mean"] = height.empty() ? kNaN : finite_mean(height).mean;
  switch (opt.velocity_field) {
    case VelocityField::ColumnMean: r.A_c = col; break;
    case VelocityField::Flux: r.A_c = flux; break;
    case VelocityField::Height:
      if (height.empty())
        throw InputError(fmt::format("'{}': the height reading of A_c needs at least two short-time windows",
                                     in.path().string()));
      r.A_c = height;
      r.t_A = real_sized(in, "/fields/window_t", height.size(), "/fields/window_vz");
      break;
  }
  j["velocity_field"] = name_of(opt.velocity_field);
  const auto ea = finite_mean(r.A_c);
  double s2 = 0;
  for (double a : r.A_c) s2 += (a - ea.mean) * (a - ea.mean);
  const double var = s2 / static_cast<double>(r.A_c.size());
  j["A_c_mean"] = ea.mean;
  j["A_c_err"] = ea.error;
  j["A_c_std"] = std::sqrt(var);
  // integrated autocorrelation time from the blocking error: err^2 = 2 tau var / (n dt)
  const double dtA = r.t_A.size() > 1 ? r.t_A[1] - r.t_A[0] : kNaN;
  j["A_c_tau"] = var > 0 ? 0.5 * ea.error * ea.error * static_cast<double>(r.A_c.size()) * dtA / var : kNaN;
  j["A_c_samples"] = r.A_c.size();
  // the wall-compatible mode and the fluctuation amplitude (column-mean reading)
  j["A_lx_mean"] = finite_mean(mode_amplitude(vz, nx, dx, 0, nt, 1.0 / lx, omega, TimeMean::Keep)).mean;
  r.A_w = mode_amplitude(vz, nx, dx, 0, nt, k_c, omega, TimeMean::Subtract);
  const auto ew = finite_mean(r.A_w);
  j["A_w_mean"] = ew.mean;
  j["A_w_err"] = ew.error;
  r.A_hist = histogram_from_zero(r.A_c, static_cast<std::size_t>(opt.hist_bins));
}

void columns(const H5Reader& in, const AnalysisOptions& opt, nlohmann::json& j, AnalysisResult& r, double omega) {
  const auto shape = dims(in, "/columns/n", 2);
  const std::size_t nt = shape[0], nx = shape[1];
  const double dx = attr_positive(in, "/columns", "column_dx");
  j["column_samples"] = nt;
  if (nt < 2 || nx < 2) throw InputError(fmt::format("'{}': too few column samples ({}) to analyse",
                                                     in.path().string(), nt));
  const auto n = in.real("/columns/n");
  const auto vz = real_sized(in, "/columns/vz", nt * nx, "/columns/n");
  r.t_columns = real_sized(in, "/columns/t", nt, "/columns/n");
  r.t_A = r.t_columns;
  double N = 0;
  for (std::size_t x = 0; x < nx; ++x) N += n[x];
  if (!(N > 0) || !std::isfinite(N))
    throw InputError(fmt::format("'{}': dataset '/columns/n' counts {} particles in its first sample",
                                 in.path().string(), N));
  if (!(opt.k_min >= 0)) throw InputError(fmt::format("'{}': k_min = {} must be >= 0", in.path().string(), opt.k_min));
  if (opt.k_max > 0 && !(opt.k_min < opt.k_max))
    throw InputError(fmt::format("'{}': k_min = {} is not below k_max = {}", in.path().string(), opt.k_min, opt.k_max));
  StructureFactor sf(nx, dx, StructureFactorGrid{.per_harmonic = 8, .k_min = opt.k_min});
  r.sk = sf.compute(n, 0, nt, N, opt.k_max);
  if (!std::isfinite(r.sk.k_c))
    throw InputError(fmt::format("'{}': S(k) of '/columns/n' has no maximum (its counts are not finite)",
                                 in.path().string()));
  std::vector<double> kc, sm;
  const std::size_t B = static_cast<std::size_t>(opt.blocks);
  if (B >= 2 && nt / B >= 2)
    for (std::size_t p = 0; p < B; ++p) {
      const auto s = sf.compute(n, p * nt / B, (p + 1) * nt / B, N, opt.k_max);
      kc.push_back(s.k_c);
      sm.push_back(s.S_m);
    }
  const auto ek = over_blocks(kc), es = over_blocks(sm);
  j["k_c"] = r.sk.k_c;
  j["k_c_err"] = ek.error;
  // k_c is "the position of this maximum", the maximum of "a narrow peak at k ~ 0.02"
  // (Sec. sec:StaticStructure). A maximum on the search's lowest k is no peak: S(k) still
  // rises towards longer waves (the wide box's left-right mass imbalance, docs/paper/wide.md)
  j["k_c_edge"] = !r.sk.k_c_interior && r.sk.i_c == 0 ? 1 : 0;
  j["lambda_c"] = 1.0 / r.sk.k_c;
  j["S_m"] = r.sk.S_m;
  j["S_m_err"] = es.error;
  j["n_particles"] = N;
  amplitudes(in, opt, j, r, n, vz, nt, nx, dx, N, omega);
}

void lfo(const H5Reader& in, nlohmann::json& j, AnalysisResult& r, double omega, double transient) {
  const auto t = in.real("/com/t");
  const auto z = real_sized(in, "/com/z_cm_floor", t.size(), "/com/t");
  const double dt = attr_positive(in, "/com", "sample_dt");
  std::size_t i0 = 0;
  while (i0 < t.size() && t[i0] < transient) ++i0;
  std::vector<double> zz(z.begin() + static_cast<std::ptrdiff_t>(i0), z.end());
  const double f_max = omega > 0 ? omega / (4.0 * M_PI) : 0.5 / dt;
  r.lfo = lfo_spectrum(zz, dt, f_max);
  j["lfo_frequency"] = r.lfo.f_peak;
  j["lfo_omega"] = 2.0 * M_PI * r.lfo.f_peak;
  double m = 0;
  for (double v : zz) m += v;
  j["z_cm_mean"] = zz.empty() ? kNaN : m / static_cast<double>(zz.size());
}
}  // namespace

AnalysisResult analyze_run(const std::filesystem::path& run_file, const AnalysisOptions& opt) {
  H5Reader in(run_file);
  AnalysisResult r;
  if (!in.exists("/scene")) throw InputError(fmt::format("'{}' is not a granular run (no /scene)", run_file.string()));
  r.scene_text = in.string("/scene");
  const Scene scene = Scene::parse(granular_schema(), r.scene_text, run_file.string() + ":/scene");
  const double omega = scene.real("drive.omega"), A = scene.real("drive.amplitude");
  r.seed = static_cast<std::uint64_t>(scene.integer("run.seed"));
  for (const char* g : {"/fields", "/columns", "/com"})
    if (!in.exists(g))
      throw InputError(fmt::format("'{}' has no {} group: run it with the standard observers on (observe.*)",
                                   run_file.string(), g));
  nlohmann::json j;
  j["file"] = run_file.string();
  j["omega"] = omega;
  j["amplitude"] = A;
  j["lx"] = scene.real("box.lx");
  j["boundary"] = scene.str("box.x_boundary");
  j["seed"] = r.seed;
  j["t"] = attr_or(in, "/", "t", kNaN);
  j["complete"] = attr_or(in, "/", "complete", kNaN);
  const double transient = attr_or(in, "/fields", "transient", scene.real("observe.transient"));
  j["transient"] = transient;
  j["min_occupancy"] = opt.min_occupancy;
  j["blocks"] = opt.blocks;
  j["k_max"] = opt.k_max;
  j["k_min"] = opt.k_min;
  convection(in, opt, j, r, A * omega);
  correlation(in, opt, j, r);
  columns(in, opt, j, r, omega);
  lfo(in, j, r, omega, transient);
  r.summary = j;
  return r;
}

std::filesystem::path analysis_path_for(const std::filesystem::path& run_file) {
  auto p = run_file;
  p.replace_extension(".analysis.h5");
  return p;
}

void write_analysis(const AnalysisResult& r, const std::filesystem::path& out) {
  H5Writer w(out);
  const Scene scene = Scene::parse(granular_schema(), r.scene_text, "analysis");
  write_provenance(w, Provenance::now(r.seed), &scene);
  for (const auto& [k, v] : r.summary.items()) {
    if (v.is_number()) w.attr("/", k, v.get<double>());
    else if (v.is_string()) w.attr("/", k, v.get<std::string>());
    else if (v.is_null()) w.attr("/", k, kNaN);
  }
  w.scale("k", r.sk.k, "1/d", "wave number k = 1/lambda = m / l_x");
  w.dataset("S", r.sk.S, {"k"}, "1", "static structure factor S(k) of the column counts at the harmonics m / l_x");
  w.scale("k_fine", r.sk.k_fine, "1/d", "continuous wave number k = 1/lambda (fine grid)");
  w.dataset("S_fine", r.sk.S_fine, {"k_fine"}, "1", "static structure factor S(k) on a continuous k (k_c, S_m from it)");
  w.scale("tau", r.fv.tau, "sqrt(d/g)", "lag between short-time windows");
  w.dataset("F_v", r.fv.F, {"tau"}, "1", "velocity self-correlation F_v(tau), F_v(0) = 1");
  w.attr("/F_v", "fit_window_lo", r.fv.fit.window_lo);
  w.attr("/F_v", "fit_window_hi", r.fv.fit.window_hi);
  w.attr("/F_v", "fit_amplitude", r.fv.fit.amplitude);
  w.attr("/F_v", "tau_v", r.fv.fit.tau_v);
  w.attr("/F_v", "fit_floor", r.fv.fit.floor);
  w.scale("t", r.t_columns, "sqrt(d/g)", "column sample time");
  w.dataset("A_w", r.A_w, {"t"}, "1",
            "fluctuation amplitude A_w(t) = sqrt3 |w^(k_c, t)| / omega, w = v_z - <v_z>_t (column means)");
  w.scale("t_A", r.t_A, "sqrt(d/g)", "sample times of A_c(t)");
  w.dataset("A_c", r.A_c, {"t_A"}, "1",
            "critical amplitude A_c(t) = sqrt3 |v_z^(k_c, t)| / omega, time mean kept (reading: attribute "
            "velocity_field)");
  w.attr("/A_c", "velocity_field", r.summary.value("velocity_field", std::string("column_mean")));
  w.dimension("hist_edge", r.A_hist.edges.size());
  w.dataset("hist_edges", r.A_hist.edges, {"hist_edge"}, "1", "edges of the A_c histogram bins");
  w.scale("hist_centres", r.A_hist.centres(), "1", "centres of the A_c histogram bins");
  w.dataset("hist_density", r.A_hist.density(), {"hist_centres"}, "1",
            "histogram of A_c(t) (common/histogram.hpp; integrates to 1): the particles' P_s");
  w.dataset("hist_counts", r.A_hist.counts, {"hist_centres"}, "1", "samples of A_c(t) per bin");
  w.scale("window_t", r.t_windows, "sqrt(d/g)", "centre time of the short-time window");
  w.dataset("C_t", r.C_t, {"window_t"}, "sqrt(g d)", "C(t) of each short-time field (eq. convection_intensity)");
  w.scale("f", r.lfo.f, "sqrt(g/d)/(2 pi)", "frequency (cycles per time unit)");
  w.dataset("z_cm_power", r.lfo.power, {"f"}, "d^2 sqrt(d/g)", "power spectrum of z_cm(t) (Hann window)");
  std::vector<double> bi(r.C_blocks.size());
  for (std::size_t i = 0; i < bi.size(); ++i) bi[i] = static_cast<double>(i);
  w.scale("block", bi, "1", "block index");
  w.dataset("C_blocks", r.C_blocks, {"block"}, "sqrt(g d)", "C of each block (errors)");
  w.commit();
}

}  // namespace lf::granular::analysis
