#include "fitting/report/report_data.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <set>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "common/error.hpp"
#include "common/block_average.hpp"
#include "common/h5.hpp"
#include "common/histogram.hpp"
#include "common/summary_columns.hpp"
#include "continuum/langevin/run_file.hpp"
#include "continuum/sh/run_file.hpp"
#include "continuum/stationary/stationary.hpp"
#include "fitting/data_table.hpp"
#include "fitting/fit_summary.hpp"
#include "fitting/power_law.hpp"
#include "fitting/report/fidelity.hpp"
#include "fitting/report/particle_data.hpp"
#include "fitting/report/ps_compare.hpp"
#include "fitting/samples.hpp"
#include "granular/analysis/analysis_file.hpp"

namespace lf::fitting::report {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string stem(const std::string& path) { return fs::path(path).filename().string(); }

// A sweep's label: its directory's name where the file is a sweep's own summary.csv or
// summary.h5 (a pipeline's sweeps all have one), else the file's name.
std::string sweep_label(const std::string& path) {
  const fs::path p(path);
  const std::string f = p.filename().string();
  if (f.rfind("summary.", 0) == 0 && !p.parent_path().filename().empty()) return p.parent_path().filename().string();
  return f;
}

// A mode curve on `n` points of [lo, hi] in eps.
std::vector<double> linspace(double lo, double hi, int n) {
  std::vector<double> v(n);
  for (int i = 0; i < n; ++i) v[i] = lo + (hi - lo) * i / (n - 1);
  return v;
}

std::vector<double> mode_curve(stationary::Model m, const std::vector<double>& eps, double D) {
  std::vector<double> a;
  for (double e : eps) a.push_back(stationary::mode(m, e, D));
  return a;
}

json ps_curve(const std::string& label, stationary::Model m, double eps, double D) {
  const stationary::Distribution P(m, eps, D);
  std::vector<double> r, p;
  P.table(400, r, p);
  return {{"label", label}, {"r", r}, {"p", p}};
}

struct Group {
  std::string label;
  DataTable table;
  std::string key;  // its branch (or boundary); empty for a table without either
};

// One curve per branch (a boundary and one combination of the sweep's axes); summaries
// written before sweeps had axes carry no branch column, and their branch is their boundary.
std::vector<Group> sweep_groups(const std::string& file, const DataTable& t) {
  const char* key = t.has_text("branch") ? "branch" : "boundary";
  if (!t.has_text(key)) return {{sweep_label(file), t, ""}};
  std::vector<Group> g;
  std::set<std::string> seen;
  for (const auto& b : t.text(key))
    if (seen.insert(b).second) g.push_back({sweep_label(file) + " [" + b + "]", t.where(key, b), b});
  return g;
}

// What the fidelity table (fidelity.hpp) needs of a sweep beyond its columns: its boundary
// and box, the error of omega_c, delta omega from the transition.csv written beside the
// summary, and lambda_c = 1/k_c at the point nearest threshold.
// A branch whose sweep found no transition in its range has eps = NaN on every row (a
// continuation branch going down that keeps its rolls to the lowest omega: hysteresis).
bool has_omega_c(const DataTable& t) {
  if (!t.has("eps")) return true;  // eps is not the fit's abscissa then: amplitude_data says so
  for (double e : t.col("eps"))
    if (std::isfinite(e)) return true;
  return false;
}
constexpr const char* kNoOmegaC =
    "no omega_c in this branch: its sweep found no transition in the omega range it covers (transition.csv: "
    "eps_from none), so there is no eps to fit against";

void describe_for_fidelity(const std::string& file, const Group& g, json& s) {
  const DataTable& t = g.table;
  if (t.has_text("boundary") && t.rows()) s["boundary"] = t.text("boundary").front();
  if (t.has("lx") && t.rows() && std::isfinite(t.col("lx").front())) s["lx"] = t.col("lx").front();
  // the sweep's frequencies, and half their spacing around omega_c: the paper's error, "given
  // by the resolution of the simulations in omega"
  std::vector<double> w;
  if (t.has("omega"))
    for (double x : t.col("omega"))
      if (std::isfinite(x)) w.push_back(x);
  std::sort(w.begin(), w.end());
  w.erase(std::unique(w.begin(), w.end()), w.end());
  const double wc = s.contains("omega_c") && s["omega_c"].is_number() ? s["omega_c"].get<double>() : kNaN;
  auto half_spacing_at = [&](double x) {
    if (!std::isfinite(x) || w.size() < 2) return kNaN;
    const auto hi = std::upper_bound(w.begin(), w.end(), x);
    if (hi == w.begin() || hi == w.end()) return kNaN;  // outside the sweep: no bracket
    return 0.5 * (*hi - *(hi - 1));
  };
  s["omega_c_err"] = half_spacing_at(wc);
  s["omega_c_from"] = "eps column; error: half the omega spacing around omega_c";
  // transition.csv beside summary.csv / summary.h5 (granular/sweep/summary.hpp)
  const fs::path tr = fs::path(file).parent_path() / "transition.csv";
  std::error_code ec;
  if (fs::exists(tr, ec)) {
    try {
      const DataTable tt = DataTable::load(tr);
      const char* key = tt.has_text("branch") ? "branch" : "boundary";
      if (tt.has_text(key) && tt.has_text("reading"))
        for (std::size_t i = 0; i < tt.rows(); ++i) {
          if (tt.text(key)[i] != g.key || tt.text("reading")[i] != "field") continue;
          const double dw = tt.col_or_nan("delta_omega")[i];
          const double w1 = tt.col_or_nan("omega_1")[i], w2 = tt.col_or_nan("omega_2")[i];
          s["transition_csv"] = true;
          // a step (granular/sweep/transition.hpp): the transient lies between two sweep
          // points, and delta_omega is only a bound (older files have no step column)
          const bool step = tt.has("step") && tt.col("step")[i] == 1.0;
          if (std::isfinite(dw)) {
            s["delta_omega"] = dw;
            s["delta_omega_err"] = std::hypot(half_spacing_at(w1), half_spacing_at(w2));
            s["delta_omega_is_bound"] = step;
          }
          const double half_err = tt.col_or_nan("omega_half_err")[i];
          const std::string from = tt.has_text("eps_from") ? tt.text("eps_from")[i] : "";
          if (from == "field step") {
            s["omega_c_from"] = fmt::format("<C>_t steps between two sweep points: omega_1 = {:.4g}, omega_2 = {:.4g} "
                                            "(the step construction, transition.csv); error: half the omega spacing "
                                            "around omega_c",
                                            w1, w2);
          }
          if (from.rfind("roll odds", 0) == 0 && std::isfinite(half_err)) {
            s["omega_c_err"] = half_err;
            s["omega_c_from"] = "odds of rolls (transition.csv): the logistic fit's error";
          }
        }
    } catch (const InputError& e) {
      s["omega_c_from"] = std::string("transition.csv unreadable: ") + e.what();
    }
  }
  // lambda_c at threshold: "Transient modulations of the bed are captured in S(k) by the
  // appearance and steady increase of a narrow peak at k ~ 0.02 ... We define the critical
  // mode k_c by the position of this maximum ... Thus, the associated wavelength at the
  // transition point, lambda_c^* ~ 50" (Sec. sec:StaticStructure). So: 1/k_c at the point
  // nearest threshold whose maximum is a peak (k_c_edge = 0: not the lowest k searched, where
  // S(k) still rises towards longer waves, as above threshold in the wide box). Either side:
  // below threshold the narrow walled box's peak sits at lambda ~ 22 (the paper's "exciting
  // a lower mode, in our case for lambda ~ 25" with solid walls), at and above it the rolls'.
  if (t.has("k_c") && t.has("eps")) {
    const auto& k = t.col("k_c");
    const auto& e = t.col("eps");
    const auto ke = t.col_or_nan("k_c_err");
    const auto edge = t.col_or_nan("k_c_edge");
    std::size_t best = t.rows();
    for (std::size_t i = 0; i < t.rows(); ++i) {
      if (!(std::isfinite(k[i]) && k[i] > 0 && std::isfinite(e[i])) || edge[i] == 1.0) continue;
      if (best == t.rows() || std::abs(e[i]) < std::abs(e[best])) best = i;
    }
    if (best < t.rows()) {
      s["lambda_c"] = 1 / k[best];
      s["lambda_c_err"] = ke[best] / (k[best] * k[best]);
      s["lambda_eps"] = e[best];
    }
  }
}

double median(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

double finite_sum(const std::vector<double>& v, bool& any) {
  double s = 0;
  for (double x : v)
    if (std::isfinite(x)) s += x, any = true;
  return s;
}

void gather_sweeps(const Scene& sc, json& out) {
  const auto files = sc.string_list("inputs.sweeps");
  json sweeps = json::array(), fits = json::array(), taus = json::array();
  const auto models = models_from_option(sc.str("fit.model"));
  const double A = sc.real("drive.A");
  for (const auto& file : files) {
    DataTable t;
    try {
      t = DataTable::load(file);
    } catch (const InputError& e) {
      out["missing"]["sweeps"].push_back(fmt::format("{}: {}", file, e.what()));
      continue;
    }
    bool anyw = false, anye = false;
    const double wall = finite_sum(t.col_or_nan("wall_seconds"), anyw);
    const double events = finite_sum(t.col_or_nan("events"), anye);
    out["costs"].push_back({{"input", file},
                            {"kind", "granular sweep (event-driven particles)"},
                            {"points", t.rows()},
                            {"wall_seconds", anyw ? json(wall) : json(nullptr)},
                            {"work", anye ? json(events) : json(nullptr)},
                            {"work_unit", "events"}});
    for (auto& g : sweep_groups(file, t)) {
      json s;
      s["label"] = g.label;
      s["file"] = file;
      json cols;
      for (const auto& c : sweep_summary_columns())
        if (g.table.has(c.name)) cols[c.name] = g.table.col(c.name);
      // C* = <C>/(A omega) when the file has C_mean and omega but no C_star.
      if (!g.table.has("C_star") && g.table.has("C_mean") && g.table.has("omega") && A > 0) {
        std::vector<double> cs, cse;
        const auto& C = g.table.col("C_mean");
        const auto& w = g.table.col("omega");
        const auto Ce = g.table.col_or_nan("C_err");
        for (std::size_t i = 0; i < C.size(); ++i) {
          cs.push_back(C[i] / (A * w[i]));
          cse.push_back(Ce[i] / (A * w[i]));
        }
        cols["C_star"] = cs;
        cols["C_star_err"] = cse;
      }
      s["columns"] = cols;
      // omega_c as the sweep defined it: eps = (omega - omega_c)/omega_c.
      if (g.table.has("omega") && g.table.has("eps")) {
        std::vector<double> wc;
        const auto& w = g.table.col("omega");
        const auto& e = g.table.col("eps");
        for (std::size_t i = 0; i < w.size(); ++i) wc.push_back(w[i] / (1 + e[i]));
        s["omega_c"] = median(wc);
      }
      describe_for_fidelity(file, g, s);
      sweeps.push_back(s);

      // <A_c>(eps): cubic and quintic fits, in the paper's convention (a = A_c) and, where
      // asked, with a free amplitude scale (a = s A_c)
      if (!g.table.first_of({"A_c_mean", "A"}).empty())
        for (const bool free_scale : {false, sc.boolean("fit.free_scale")}) {
          if (free_scale && fits.size() && fits.back().value("free_scale", false)) continue;
          json f{{"label", g.label + (free_scale ? " (free scale a = s A_c)" : "")}, {"free_scale", free_scale}};
          try {
            if (!has_omega_c(g.table) && !sc.boolean("fit.free_omega_c") && !(sc.real("fit.omega_c") > 0))
              throw InputError(kNoOmegaC);
            DataSelection sel;
            FitOptions fo;
            fo.free_omega_c = sc.boolean("fit.free_omega_c");
            fo.omega_c = sc.real("fit.omega_c");
            fo.free_scale = free_scale;
            sel.want_omega = fo.free_omega_c || fo.omega_c > 0;
            AmplitudeData d = amplitude_data(g.table, sel);
            const auto r = fit_amplitudes(d, models, fo, static_cast<int>(sc.integer("fit.bootstrap")),
                                          static_cast<std::uint64_t>(sc.integer("fit.seed")));
            f["result"] = to_json(r);
            f["x_name"] = d.abscissa == Abscissa::Omega ? "omega" : "eps";
            f["x"] = d.x;
            f["A"] = d.A;
            f["A_err"] = d.A_err;
            const auto [lo, hi] = std::minmax_element(d.x.begin(), d.x.end());
            const auto xs = linspace(*lo, *hi, 300);
            json curves;
            curves["x"] = xs;
            for (const auto& m : r.fits) {
              std::vector<double> y;
              for (double x : xs) y.push_back(m.curve.value(x, m.p.data()));
              curves[stationary::name(m.model)] = y;
            }
            f["curves"] = curves;
          } catch (const InputError& e) {
            f["error"] = e.what();
          }
          fits.push_back(f);
          if (!free_scale && !sc.boolean("fit.free_scale")) break;
        }

      // tau_v below onset: omega tau_v ~ |eps|^-xi.
      if (g.table.has("tau_v") && g.table.has("eps")) {
        json p{{"label", g.label}};
        const auto& e = g.table.col("eps");
        const auto& tau = g.table.col("tau_v");
        const auto terr = g.table.col_or_nan("tau_v_err");
        const bool has_w = g.table.has("omega");
        const auto w = g.table.col_or_nan("omega");
        // an unresolved tau_v (the tail falls by less than 1/e across the fit window) is an
        // extrapolation, not a measurement: it stays out of the xi fit
        const auto resolved = g.table.col_or_nan("tau_v_resolved");
        std::vector<double> ex, y, ye;
        bool errs = g.table.has("tau_v_err");
        std::size_t unresolved = 0;
        for (std::size_t i = 0; i < e.size(); ++i) {
          if (!(e[i] < sc.real("fit.tau_eps_max"))) continue;
          if (resolved[i] == 0.0) {
            ++unresolved;
            continue;
          }
          const double s = has_w ? w[i] : 1.0;
          ex.push_back(e[i]);
          y.push_back(s * tau[i]);
          ye.push_back(s * terr[i]);
        }
        p["y_name"] = has_w ? "omega tau_v" : "tau_v";
        p["unresolved_left_out"] = unresolved;
        p["eps"] = ex;
        p["y"] = y;
        p["y_err"] = ye;
        try {
          if (!has_omega_c(g.table)) throw InputError(kNoOmegaC);
          const auto pl = fit_power_law(ex, y, errs ? ye : std::vector<double>{});
          p["xi"] = pl.xi;
          p["xi_err"] = pl.xi_err;
          p["c"] = pl.c;
          p["n"] = pl.n;
          std::vector<double> ax;
          for (double v : ex)
            if (std::isfinite(v) && v != 0) ax.push_back(std::abs(v));
          if (!ax.empty()) {
            const auto [lo, hi] = std::minmax_element(ax.begin(), ax.end());
            std::vector<double> cx, cy;
            for (int i = 0; i < 100; ++i) {
              const double a = *lo * std::pow(*hi / *lo, i / 99.0);
              cx.push_back(a);
              cy.push_back(pl(a));
            }
            p["curve_abs_eps"] = cx;
            p["curve_y"] = cy;
          }
        } catch (const InputError& ex_) {
          p["error"] = ex_.what();
        }
        taus.push_back(p);
      }
    }
  }
  out["sweeps"] = sweeps;
  out["amplitude_fits"] = fits;
  out["tau_fits"] = taus;
  if (files.empty()) out["missing"]["sweeps"].push_back("no sweep summary named (inputs.sweeps)");
}

void gather_structure(const Scene& sc, json& out) {
  json curves = json::array();
  for (const auto& file : sc.string_list("inputs.structure")) {
    try {
      const auto a = granular::analysis::read_analysis_file(file);
      // a run's analysis file is named by its run (the sweep point's directory)
      std::string label = stem(file);
      if (label.rfind("RUN", 0) == 0) {
        const fs::path dir = fs::path(file).parent_path();
        label = (dir.parent_path().filename() / dir.filename()).string();  // sweep/point
      }
      label += fmt::format(" (omega = {:.4g})", a.omega);
      curves.push_back({{"label", label}, {"k", a.k_fine}, {"S", a.S_fine}});
    } catch (const std::exception& e) {
      out["missing"]["structure"].push_back(fmt::format("{}: {}", file, e.what()));
    }
  }
  if (sc.string_list("inputs.structure").empty())
    out["missing"]["structure"].push_back("no per-run analysis file named (inputs.structure)");
  out["structure"] = curves;
}

// A continuum output, read by its producer's reader (continuum/langevin/run_file.hpp,
// continuum/sh/run_file.hpp): its |a| histogram, the exact P_s at the eps and D it ran with,
// its cost; for Swift-Hohenberg also the maximum-likelihood (eps, D) of its a(t).
void gather_continuum(const std::string& file, const std::string& source, json& out) {
  const bool sh = source == "sh";
  const std::string kind = sh ? "stochastic Swift-Hohenberg (pseudo-spectral)" : "Langevin amplitude equation";
  const std::string label = fmt::format("{} ({})", sh ? "Swift-Hohenberg" : "Langevin", stem(file));
  try {
    std::vector<double> edges, density, a_abs;
    std::string model;
    double eps = 0, D = 0, wall = 0, work = 0;
    if (sh) {
      const auto f = lf::sh::read_run_file(file);
      edges = f.edges;
      density = f.density;
      model = "cubic";  // the single-mode amplitude equation of SH (docs/swift-hohenberg.md)
      eps = f.eps;
      D = f.eta;
      wall = f.wall_seconds;
      work = static_cast<double>(f.steps);
      // |a(t)| after dropping the first 10% of the series as burn-in
      for (std::size_t i = f.a_re.size() / 10; i < f.a_re.size(); ++i) a_abs.push_back(std::hypot(f.a_re[i], f.a_im[i]));
    } else {
      const auto f = langevin::read_run_file(file);
      edges = f.edges;
      density = f.density;
      model = f.model;
      eps = f.eps;
      D = f.D;
      wall = f.wall_seconds;
      work = f.realisation_steps;
    }
    json hist{{"label", label}, {"source", source}, {"file", file}, {"edges", edges}, {"density", density}};
    const bool known = (model == "cubic" || model == "quintic") && D > 0;
    if (known) hist.update({{"model", model}, {"eps", eps}, {"D", D}});
    out["ps"]["histograms"].push_back(hist);
    if (known) {
      const auto m = stationary::model_from_name(model);
      try {
        out["ps"]["curves"].push_back(ps_curve(fmt::format("exact P_s, {} ({}): eps = {:.3g}, {} = {:.3g}", model,
                                                           stem(file), eps, noise_name(m), D),
                                               m, eps, D));
      } catch (const std::exception& e) {
        out["missing"]["ps"].push_back(fmt::format("{}: exact P_s at eps = {}, D = {}: {}", file, eps, D, e.what()));
      }
    }
    if (!a_abs.empty()) {
      try {
        const auto models = models_from_option(out["fit_model"].get<std::string>());
        const auto fits = fit_sample_models(a_abs, models, file);
        out["ps"]["mle"].push_back({{"input", file + ":a_re,a_im (last 90%)"}, {"result", to_json(fits)}});
        for (const auto& f : fits.fits)
          if (fits.preferred.empty() || fits.preferred == stationary::name(f.model))
            out["ps"]["curves"].push_back(ps_curve(
                fmt::format("exact P_s, {} MLE of {}: eps = {:.3g}, {} = {:.3g}",
                            stationary::name(f.model), stem(file), f.eps, noise_name(f.model), f.D),
                f.model, f.eps, f.D));
      } catch (const InputError& e) {
        out["missing"]["ps"].push_back(fmt::format("{}: maximum-likelihood fit of a(t): {}", file, e.what()));
      }
    }
    out["costs"].push_back({{"input", file},
                            {"kind", kind},
                            {"wall_seconds", wall},
                            {"work", work},
                            {"work_unit", sh ? "steps" : "realisation-steps"}});
  } catch (const std::exception& e) {
    out["missing"]["ps"].push_back(fmt::format("{}: {}", file, e.what()));
  }
}

void gather_ps(const Scene& sc, json& out) {
  out["ps"]["histograms"] = json::array();
  out["ps"]["curves"] = json::array();
  out["ps"]["mle"] = json::array();
  out["fit_model"] = sc.str("fit.model");
  const auto models = models_from_option(sc.str("fit.model"));
  // omega_c of the particles, for each sample file's eps: the report's fit.omega_c, else that
  // of the sweep of the file's own boundary (a sweep's label ends in "[boundary]"), else the
  // first sweep's (its eps = (omega - omega_c)/omega_c)
  const double omega_c_given = sc.real("fit.omega_c");
  auto omega_c_for = [&](const std::string& boundary) {
    if (omega_c_given > 0) return omega_c_given;
    double first = 0;
    for (const auto& sw : out["sweeps"]) {
      if (!sw.contains("omega_c") || !sw["omega_c"].is_number()) continue;
      const std::string label = sw.value("label", "");
      if (!boundary.empty() && label.size() >= boundary.size() + 2 &&
          label.compare(label.size() - boundary.size() - 2, std::string::npos, "[" + boundary + "]") == 0)
        return sw["omega_c"].get<double>();
      if (!(first > 0)) first = sw["omega_c"].get<double>();
    }
    return first;
  };
  for (const auto& spec : sc.string_list("inputs.particle_samples")) {
    try {
      const auto parsed = parse_sample_spec(spec);
      const auto r = load_samples(parsed);
      // A_c(t) is a time series: its errors count n_eff = var / (blocking error)^2 samples
      const double n_eff = effective_samples(r);
      const auto h = histogram_from_zero(r, static_cast<std::size_t>(std::clamp(
                                                static_cast<int>(std::sqrt(double(r.size()))), 10, 80)));
      // the histogram is drawn even where no model has a maximum-likelihood fit
      out["ps"]["histograms"].push_back({{"label", "particles (" + spec + ")"},
                                         {"source", "particles"},
                                         {"input", spec},
                                         {"n", r.size()},
                                         {"n_eff", n_eff},
                                         {"edges", h.edges},
                                         {"density", h.density()}});
      const auto fits = fit_sample_models(r, models, spec, n_eff);
      json mle{{"input", spec}, {"result", to_json(fits)}};
      // The P_s families are closed under r = lambda a (quintic: eps' = eps lambda^4, cubic:
      // eps' = eps lambda^2): the MLE's eps' against the point's own eps gives lambda.
      // a granular analysis file knows the point's omega and boundary; other sample files do not
      std::optional<double> omega;
      std::string boundary;
      try {
        const auto f = granular::analysis::read_analysis_file(parsed.file);
        omega = f.omega;
        boundary = f.boundary;
      } catch (const InputError&) {
      }
      const double omega_c = omega_c_for(boundary);
      if (omega && omega_c > 0) {
        const double e = (*omega - omega_c) / omega_c;
        mle["eps_point"] = e;
        for (const auto& f : fits.fits) {
          const double ratio = f.eps / e;
          const int m = stationary::order(f.model);
          mle["lambda"][stationary::name(f.model)] = ratio > 0 ? json(std::pow(ratio, 1.0 / (2 * m))) : json(nullptr);
        }
      }
      out["ps"]["mle"].push_back(mle);
      for (const auto& f : fits.fits) {
        auto c = ps_curve(fmt::format("exact P_s, {} MLE of particles: eps = {:.3g}, {} = {:.3g}",
                                      stationary::name(f.model), f.eps, noise_name(f.model), f.D),
                          f.model, f.eps, f.D);
        c["input"] = spec;
        c["model"] = stationary::name(f.model);
        out["ps"]["curves"].push_back(c);
      }
    } catch (const InputError& e) {
      out["missing"]["ps"].push_back(fmt::format("{}: {}", spec, e.what()));
    }
  }
  // each continuum file's curves carry its name, so that the figure keeps a file's P_s with its histogram
  auto continuum = [&](const std::string& f, const std::string& source) {
    const std::size_t k = out["ps"]["curves"].size();
    gather_continuum(f, source, out);
    for (std::size_t i = k; i < out["ps"]["curves"].size(); ++i) out["ps"]["curves"][i]["file"] = f;
  };
  for (const auto& f : sc.string_list("inputs.sh")) continuum(f, "sh");
  for (const auto& f : sc.string_list("inputs.amplitude")) continuum(f, "langevin");
  compare_ps(out["ps"]);
  if (sc.string_list("inputs.particle_samples").empty())
    out["missing"]["ps"].push_back("no particle samples of A_c(t) named (inputs.particle_samples)");
  if (sc.string_list("inputs.sh").empty())
    out["missing"]["ps"].push_back("no Swift-Hohenberg output named (inputs.sh)");
  if (sc.string_list("inputs.amplitude").empty())
    out["missing"]["ps"].push_back("no Langevin amplitude output named (inputs.amplitude)");
  // Without any curve fixed by an input, draw the paper's models (theory, not data).
  if (out["ps"]["curves"].empty()) {
    for (double e : sc.real_list("theory.eps")) {
      out["ps"]["curves"].push_back(ps_curve(
          fmt::format("theory: cubic, eps = {:.3g}, eta = {:.3g} (paper)", e, sc.real("paper.eta")),
          stationary::Model::Cubic, e, sc.real("paper.eta")));
      out["ps"]["curves"].push_back(ps_curve(
          fmt::format("theory: quintic, eps = {:.3g}, sigma = {:.3g} (paper)", e,
                      sc.real("paper.sigma")),
          stationary::Model::Quintic, e, sc.real("paper.sigma")));
    }
    out["ps"]["theory_only"] = true;
  }
}

}  // namespace

json gather_report_data(const Scene& sc) {
  json out;
  out["title"] = sc.str("report.title");
  out["missing"] = json::object();
  out["costs"] = json::array();
  out["drive"] = {{"A", sc.real("drive.A")}};
  out["paper"] = {{"eta", sc.real("paper.eta")},         {"sigma", sc.real("paper.sigma")},
                  {"sigma_lo", sc.real("paper.sigma_lo")}, {"sigma_hi", sc.real("paper.sigma_hi")},
                  {"omega_c", sc.real("paper.omega_c")},   {"xi", sc.real("paper.xi")}};
  // The paper's <A_c>(eps) curves (eqs. a_max and a_max5 via the exact mode).
  const auto eps = linspace(-0.15, 0.15, 301);
  out["paper_curves"] = {{"eps", eps},
                         {"cubic", mode_curve(stationary::Model::Cubic, eps, sc.real("paper.eta"))},
                         {"quintic_lo", mode_curve(stationary::Model::Quintic, eps, sc.real("paper.sigma_lo"))},
                         {"quintic_hi", mode_curve(stationary::Model::Quintic, eps, sc.real("paper.sigma_hi"))}};
  gather_sweeps(sc, out);
  gather_structure(sc, out);
  gather_ps(sc, out);
  gather_particle_data(sc, out);
  out["note"] = sc.str("report.note");
  out["fidelity"] = fidelity_table(out, sc.str("paper.box"));
  out["fidelity_rule"] = rule_text();
  return out;
}

}  // namespace lf::fitting::report
