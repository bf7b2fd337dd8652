#include "fitting/report/particle_data.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include <fmt/format.h>
#include <gsl/gsl_fit.h>

#include "common/error.hpp"
#include "common/json_file.hpp"
#include "fitting/convergence.hpp"
#include "fitting/data_table.hpp"
#include "granular/analysis/analysis_file.hpp"
#include "granular/analysis/run_fields.hpp"

namespace lf::fitting::report {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string stem(const std::string& path) { return fs::path(path).parent_path().filename().string(); }

// Thin a curve to at most `n` points spaced evenly in log(1 + index) (F_v's lags: dense at
// short lags, where it falls fastest).
void thin_log(std::vector<double>& x, std::vector<double>& y, std::size_t n) {
  if (x.size() <= n) return;
  std::vector<double> xs, ys;
  std::size_t last = x.size();
  for (std::size_t k = 0; k < n; ++k) {
    const auto i = static_cast<std::size_t>(std::round(std::expm1(std::log1p(double(x.size() - 1)) * k / (n - 1))));
    if (i == last) continue;
    last = i;
    xs.push_back(x[i]);
    ys.push_back(y[i]);
  }
  x.swap(xs);
  y.swap(ys);
}

void gather_fields(const Scene& sc, json& out) {
  out["fields"] = json::array();
  // "time averaged number density of particles <n(x,z)>_t (top), granular temperature
  // <T(x,z)>_t (middle) and velocity field <v(x,z)>_t (bottom), for systems in the granular
  // Leidenfrost state (left) and in the buoyancy-driven convective state (right)" (Fig. fig:2dfields)
  for (const auto& file : sc.string_list("inputs.fields")) {
    try {
      const auto f = granular::analysis::read_mean_fields(file);
      out["fields"].push_back({{"input", file}, {"label", stem(file)}, {"omega", f.omega}, {"A", f.amplitude},
                               {"boundary", f.boundary}, {"lx", f.lx}, {"x", f.x}, {"z", f.z}, {"n", f.n},
                               {"T", f.T}, {"vx", f.vx}, {"vz", f.vz}});
    } catch (const InputError& e) {
      out["missing"]["fields"].push_back(e.what());
    }
  }
  // Leidenfrost (lower omega) on the left, as the paper's figure
  std::sort(out["fields"].begin(), out["fields"].end(),
            [](const json& a, const json& b) { return a["omega"].get<double>() < b["omega"].get<double>(); });
}

void gather_autocorrelation(const Scene& sc, json& out) {
  out["autocorrelation"] = json::array();
  // "F_v(tau) = c_F <dv(x, t + tau) . dv(x, t)>_x ... c_F a normalization constant such that
  // F_v(0) = 1" (Sec. sec:Description); tau_v from "F_v ~ exp(-tau/tau_v)"
  for (const auto& file : sc.string_list("inputs.autocorrelation")) {
    try {
      auto f = granular::analysis::read_analysis_file(file);
      if (f.tau.empty()) throw InputError(fmt::format("'{}' has no F_v(tau) (a run without short-time windows)", file));
      thin_log(f.tau, f.F_v, 400);
      out["autocorrelation"].push_back({{"input", file}, {"label", stem(file)}, {"omega", f.omega},
                                        {"boundary", f.boundary}, {"tau", f.tau}, {"F_v", f.F_v},
                                        {"tau_v", std::isfinite(f.tau_v) ? json(f.tau_v) : json(nullptr)}});
    } catch (const InputError& e) {
      out["missing"]["autocorrelation"].push_back(e.what());
    }
  }
}

void gather_spacetime(const Scene& sc, json& out) {
  out["spacetime"] = json::array();
  std::vector<json> v;
  for (const auto& file : sc.string_list("inputs.spacetime")) {
    try {
      const auto c = granular::analysis::read_column_stretch(file, sc.real("report.spacetime_span"), 500);
      v.push_back({{"input", file}, {"label", stem(file)}, {"omega", c.omega}, {"boundary", c.boundary},
                   {"lx", c.lx}, {"x", c.x}, {"t", c.t}, {"n", c.n}});
    } catch (const InputError& e) {
      out["missing"]["spacetime"].push_back(e.what());
    }
  }
  std::sort(v.begin(), v.end(), [](const json& a, const json& b) { return a["lx"].get<double>() < b["lx"].get<double>(); });
  for (auto& j : v) out["spacetime"].push_back(std::move(j));
}

// lambda_c(Sigma): "Previous simulational and experimental works have stated that lambda_c
// scales linearly with the shaking strength Sigma = A^2 omega^2 ... The inset of Fig.
// fig:komega shows lambda_c(Sigma) for the wide container" (Sec. sec:StructureFactor), with
// lambda_c the wavelength of the critical mode k_c, "the position of this maximum" of S(k):
// lambda_c = 1/k_c (k in cycles per d: k_c ~ 0.02 gives lambda_c* ~ 50, n_c = 2 l_x/lambda_c).
// The fit uses the points above threshold (eps > 0), where the rolls exist.
void gather_lambda_sigma(const Scene& sc, json& out) {
  out["lambda_sigma"] = json::array();
  for (const auto& file : sc.string_list("inputs.sweeps")) {
    DataTable t;
    try {
      t = DataTable::load(file);
    } catch (const InputError&) {
      continue;  // the sweep section says why
    }
    if (!t.has("k_c") || !t.has("eps") || !t.has("omega")) continue;
    const char* key = t.has_text("branch") ? "branch" : (t.has_text("boundary") ? "boundary" : nullptr);
    std::vector<std::string> branches;
    if (key)
      for (const auto& b : t.text(key))
        if (std::find(branches.begin(), branches.end(), b) == branches.end()) branches.push_back(b);
    if (!key) branches.push_back("");
    for (const auto& b : branches) {
      const DataTable g = key ? t.where(key, b) : t;
      const auto w = g.col("omega"), eps = g.col("eps"), kc = g.col("k_c"), kce = g.col_or_nan("k_c_err"),
                 A = g.col_or_nan("amplitude"), lx = g.col_or_nan("lx");
      // the wide box only: "in the narrow container solid walls fix k_c" (Sec.
      // sec:StaticStructure), and the paper's inset is "lambda_c(Sigma) for the wide container"
      if (lx.empty() || !(lx[0] >= 200.0)) continue;
      json e{{"sweep", fs::path(file).parent_path().filename().string()}, {"branch", b}, {"file", file},
             {"lx", lx[0]}};
      const auto edge = g.col_or_nan("k_c_edge");
      std::vector<double> S, L, Le, S_edge;
      bool all_err = true;
      for (std::size_t i = 0; i < g.rows(); ++i) {
        if (!(eps[i] > 0) || !(kc[i] > 0)) continue;
        const double a = std::isfinite(A[i]) ? A[i] : sc.real("drive.A");
        // a maximum on the lowest k searched is no roll wavelength (k_c_edge): left out of
        // the fit, and listed
        if (edge[i] == 1.0) {
          S_edge.push_back(a * a * w[i] * w[i]);
          continue;
        }
        S.push_back(a * a * w[i] * w[i]);
        L.push_back(1.0 / kc[i]);
        const double err = kce[i] / (kc[i] * kc[i]);
        Le.push_back(err);
        if (!(err > 0) || !std::isfinite(err)) all_err = false;
      }
      e["Sigma_edge"] = S_edge;
      if (S.empty() && S_edge.empty()) continue;
      e["Sigma"] = S;
      e["lambda"] = L;
      e["lambda_err"] = Le;
      e["fit"] = fit_line(S, L, all_err ? Le : std::vector<double>{});
      out["lambda_sigma"].push_back(e);
    }
  }
}

// The particles' speed against accuracy: each sweep whose point directories sit beside its
// summary (as `granular sweep` and `paper` write them), one ladder per branch (convergence.hpp).
void gather_convergence(const Scene& sc, json& out) {
  out["convergence"] = json::array();
  for (const auto& file : sc.string_list("inputs.sweeps")) {
    const fs::path dir = fs::path(file).parent_path();
    std::map<std::string, std::vector<PointSeries>> by_branch;
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    for (const auto& ent : fs::directory_iterator(dir, ec)) {
      const fs::path r = ent.path() / "result.json", a = ent.path() / "RUN.analysis.h5";
      if (!fs::exists(r, ec) || !fs::exists(a, ec)) continue;
      try {
        const json row = read_json_file(r);
        const auto f = granular::analysis::read_analysis_file(a);
        if (f.t_A.empty()) continue;
        PointSeries p;
        p.omega = f.omega;
        p.t0 = f.transient;
        for (std::size_t i = 0; i < f.t_A.size(); ++i)
          if (f.t_A[i] >= f.transient) {
            p.t.push_back(f.t_A[i]);
            p.A.push_back(f.A_c[i]);
          }
        const double tend = row.value("t_end", 0.0), wall = row.value("wall_seconds", 0.0);
        p.wall_per_time = tend > 0 ? wall / tend : 0.0;
        by_branch[row.value("branch", row.value("boundary", ""))].push_back(std::move(p));
      } catch (const std::exception& e) {
        out["missing"]["convergence"].push_back(fmt::format("{}: {}", ent.path().string(), e.what()));
      }
    }
    for (auto& [b, pts] : by_branch) {
      if (pts.size() < 4) continue;  // the quintic fit with omega_c free has two parameters
      std::sort(pts.begin(), pts.end(), [](const auto& x, const auto& y) { return x.omega < y.omega; });
      // the reference point: the sweep's own omega_c (eps nearest 0 in its summary)
      double w_ref = pts[pts.size() / 2].omega;
      try {
        const auto t = DataTable::load(file);
        const char* key = t.has_text("branch") ? "branch" : "boundary";
        const DataTable g = t.has_text(key) ? t.where(key, b) : t;
        const auto eps = g.col_or_nan("eps"), w = g.col("omega");
        double best = INFINITY;
        for (std::size_t i = 0; i < g.rows(); ++i)
          if (std::isfinite(eps[i]) && std::abs(eps[i]) < best) {
            best = std::abs(eps[i]);
            w_ref = w[i];
          }
      } catch (const InputError&) {
      }
      json rungs = json::array();
      for (const auto& r : convergence_ladder(pts, w_ref)) {
        json j{{"L", r.L}, {"wall_seconds", r.wall_seconds}, {"A_ref", r.A_ref}, {"A_ref_err", r.A_ref_err}};
        if (r.fitted)
          j.update({{"sigma", r.sigma}, {"sigma_err", r.sigma_err}, {"omega_c", r.omega_c}, {"omega_c_err", r.omega_c_err}});
        else
          j["why"] = r.why;
        rungs.push_back(j);
      }
      out["convergence"].push_back({{"sweep", dir.filename().string()}, {"branch", b}, {"points", pts.size()},
                                    {"omega_ref", w_ref}, {"rungs", rungs}});
    }
  }
}

// What continuation saved ("time_units_saved" against fresh starts for the same statistics),
// from the continuation.json `granular sweep` writes beside a continuation sweep's summary.
void gather_continuation(const Scene& sc, json& out) {
  out["continuation"] = json::array();
  for (const auto& file : sc.string_list("inputs.sweeps")) {
    const fs::path c = fs::path(file).parent_path() / "continuation.json";
    std::error_code ec;
    if (!fs::exists(c, ec)) continue;
    try {
      json j = read_json_file(c);
      j["sweep"] = fs::path(file).parent_path().filename().string();
      out["continuation"].push_back(j);
    } catch (const std::exception& e) {
      out["missing"]["sweeps"].push_back(fmt::format("{}: {}", c.string(), e.what()));
    }
  }
}

void gather_pipeline_cost(const Scene& sc, json& out) {
  const std::string f = sc.str("inputs.cost");
  if (f.empty()) return;
  try {
    out["pipeline_cost"] = read_json_file(f);
  } catch (const std::exception& e) {
    out["missing"]["cost"].push_back(fmt::format("{}: {}", f, e.what()));
  }
}

}  // namespace

json fit_line(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& err) {
  const std::size_t n = x.size();
  if (n < 3) return {{"error", fmt::format("{} point(s) above threshold: a line needs at least three", n)}};
  double a = 0, b = 0, c00 = 0, c01 = 0, c11 = 0, chi2 = 0;
  if (!err.empty()) {
    std::vector<double> wts(n);
    for (std::size_t i = 0; i < n; ++i) wts[i] = 1.0 / (err[i] * err[i]);
    gsl_fit_wlinear(x.data(), 1, wts.data(), 1, y.data(), 1, n, &a, &b, &c00, &c01, &c11, &chi2);
  } else {
    gsl_fit_linear(x.data(), 1, y.data(), 1, n, &a, &b, &c00, &c01, &c11, &chi2);
  }
  return {{"a", a}, {"a_err", std::sqrt(c00)}, {"b", b}, {"b_err", std::sqrt(c11)}, {"cov_ab", c01},
          {"chi2", chi2}, {"n", n}, {"weighted", !err.empty()}};
}

void gather_particle_data(const Scene& sc, json& out) {
  gather_fields(sc, out);
  gather_autocorrelation(sc, out);
  gather_spacetime(sc, out);
  gather_lambda_sigma(sc, out);
  gather_convergence(sc, out);
  gather_continuation(sc, out);
  gather_pipeline_cost(sc, out);
}

}  // namespace lf::fitting::report
