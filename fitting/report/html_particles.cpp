#include "fitting/report/html_particles.hpp"

namespace lf::fitting::report {

using nlohmann::json;
using namespace page;

void fields_section(Page& pg, const json& d, const std::map<std::string, std::string>& figs) {
  pg.h2("fields", "Time-averaged fields");
  if (d.value("fields", json::array()).empty()) {
    pg.missing("No fields: inputs.fields names no run file that has them.");
  } else {
    pg.figure(figs, "fields",
              "&lang;n(x,z)&rang;<sub>t</sub> (top), &lang;T(x,z)&rang;<sub>t</sub> (middle, where the bed is) "
              "and &lang;v(x,z)&rang;<sub>t</sub> (bottom) on d &times; d bins, as the paper's Fig. 2dfields: "
              "\"for systems in the granular Leidenfrost state (left) and in the buoyancy-driven convective "
              "state (right)\" (here: the points of the plan nearest its report.fields_eps).");
  }
  missing_list(pg, d, "fields");
}

void correlation_figure(Page& pg, const json& d, const std::map<std::string, std::string>& figs) {
  if (d.value("autocorrelation", json::array()).empty()) {
    pg.missing("No F_v(tau) curve: inputs.autocorrelation names no analysis file that has one.");
  } else {
    pg.figure(figs, "F_v",
              "F<sub>v</sub>(&tau;) = c<sub>F</sub> &lang;&delta;v(x, t + &tau;) &middot; &delta;v(x, t)&rang;<sub>x</sub>, "
              "F<sub>v</sub>(0) = 1, below threshold (the paper's Fig. CorrelationTime a: \"an initial quick, "
              "power-law-like decay followed by a slower exponential decrease\"); &tau;<sub>v</sub> from its "
              "exponential tail.");
  }
  missing_list(pg, d, "autocorrelation");
}

void width_sections(Page& pg, const json& d, const std::map<std::string, std::string>& figs) {
  if (!d.value("lambda_sigma", json::array()).empty()) {
    pg.figure(figs, "lambda_sigma",
              "&lambda;<sub>c</sub> = 1/k<sub>c</sub> above threshold against the shaking strength &Sigma; = "
              "A<sup>2</sup>&omega;<sup>2</sup>, with a straight line fitted (GSL, weighted by the block errors "
              "of k<sub>c</sub>). The paper's Fig. komega inset shows the linear growth for the wide box. Open "
              "markers at the top: runs whose S(k) has no peak (its maximum is the lowest k searched), left out of "
              "the fit.");
    std::vector<std::vector<std::string>> rows;
    for (const auto& e : d["lambda_sigma"]) {
      const json& f = e["fit"];
      rows.push_back({html_escape(e.value("sweep", "") + " [" + e.value("branch", "") + "]"), num(e.value("lx", json())),
                      num(json(e["Sigma"].size())), num(json(e.value("Sigma_edge", json::array()).size())),
                      f.contains("error") ? html_escape(f["error"].get<std::string>()) : pm(f, "a"),
                      f.contains("error") ? "" : pm(f, "b"), f.contains("chi2") ? num(f["chi2"]) : ""});
    }
    pg.table({"sweep", "l<sub>x</sub>", "points (&epsilon; &gt; 0)", "left out (no peak)", "a", "b (d&lambda;<sub>c</sub>/d&Sigma;)",
              "&chi;<sup>2</sup>"},
             rows);
  }
  pg.h2("spacetime", "n(x,t) for each box width");
  if (d.value("spacetime", json::array()).empty()) {
    pg.missing("No n(x,t): inputs.spacetime names no run file that has columns.");
  } else {
    pg.figure(figs, "spacetime",
              "The columns' particle counts n(x,t) over the last stretch of each run, one per box width, as the "
              "paper's Fig. SpatioTemporal (l<sub>x</sub> = 50, 80 and 400 at &omega; = 35, EBC). High density in "
              "red; rolls show as bands, their number as the bands across x.");
  }
  missing_list(pg, d, "spacetime");
}

void convergence_section(Page& pg, const json& d, const std::map<std::string, std::string>& figs) {
  pg.h2("convergence", "Speed against accuracy for the particles");
  if (d.value("convergence", json::array()).empty()) {
    pg.missing("No sweep with its point directories beside its summary, so no block analysis of the runs.");
    return;
  }
  pg.figure(figs, "convergence",
            "Each sweep's points cut to their first L time units after the transient (L halving from the "
            "longest every point has; labels on the first curve): the error of &lang;A<sub>c</sub>&rang; at the "
            "point nearest &omega;<sub>c</sub> (blocking), and the errors of &sigma; and &omega;<sub>c</sub> from the "
            "quintic fit with &omega;<sub>c</sub> free, against the sweep's wall time at that length. Dotted: the "
            "wall time of each continuum run of this report, which answers P<sub>s</sub>(|a|) at given parameters.");
  std::vector<std::vector<std::string>> rows;
  for (const auto& c : d["convergence"])
    for (const auto& r : c["rungs"])
      rows.push_back({html_escape(c.value("sweep", "") + " [" + c.value("branch", "") + "]"), num(r["L"], "{:.4g}"),
                      num(json(r["wall_seconds"].get<double>() / 3600.0), "{:.3g}"), pm(r, "A_ref"),
                      r.contains("sigma") ? pm(r, "sigma") : html_escape(r.value("why", "")),
                      r.contains("omega_c") ? pm(r, "omega_c") : ""});
  pg.table({"sweep", "L per point", "core-hours", "&lang;A<sub>c</sub>&rang; near &omega;<sub>c</sub>",
            "&sigma; (quintic)", "&omega;<sub>c</sub> (quintic)"},
           rows);
  pg.p("Statistical errors only. Where a shorter rung's value differs from the longest rung's by more than its "
       "error, the short runs are biased (their transient not over, or a metastable state not yet left): "
       "running longer is then the only remedy that counts.");
  missing_list(pg, d, "convergence");
}

void continuation_note(Page& pg, const json& d) {
  for (const auto& c : d.value("continuation", json::array()))
    pg.p(fmt::format("<b>Continuation</b> ({}, {}): each of its {} continued points started from its neighbour's "
                     "final state and discarded {} time units instead of a fresh start's {}: {} simulated time units "
                     "fewer for the same statistics. Its up and down branches are drawn apart above: "
                     "where they differ, the state depends on where it came from (hysteresis or metastability over "
                     "this run length).",
                     html_escape(c.value("sweep", "")), html_escape(c.value("direction", "")),
                     num(c.value("continued_points", json())), num(c.value("transient_continued", json())),
                     num(c.value("transient_fresh", json())), num(c.value("time_units_saved", json()), "{:.0f}")));
}

void pipeline_cost_section(Page& pg, const json& d) {
  if (!d.contains("pipeline_cost")) return;
  const json& c = d["pipeline_cost"];
  pg.p("<b>The pipeline's cost.</b> Estimated before its work (from each sweep's measured events per sphere "
       "and time unit and events per second, or the plan's [cost] where a sweep had no finished point) beside "
       "what its finished points recorded.");
  const json& est = c.value("first_estimate", c.value("estimate", json::object()));
  const json& spent = c.value("spent", json::object());
  std::vector<std::vector<std::string>> rows;
  if (est.contains("sweeps"))
    for (const auto& s : est["sweeps"]) {
      json sp;
      if (spent.contains("sweeps"))
        for (const auto& x : spent["sweeps"])
          if (x.value("name", "") == s.value("name", "")) sp = x;
      rows.push_back({html_escape(s.value("name", "")), num(s.value("points", json())),
                      num(s.value("remaining", json())), num(s.value("events", json()), "{:.3g}"),
                      num(s.value("cpu_hours", json()), "{:.3g}"), html_escape(s.value("rates_from", "")),
                      sp.is_null() ? "&ndash;" : num(sp.value("finished", json())),
                      sp.is_null() ? "&ndash;" : num(sp.value("events", json()), "{:.3g}"),
                      sp.is_null() ? "&ndash;" : num(sp.value("cpu_hours", json()), "{:.3g}")});
    }
  pg.table({"sweep", "points", "unfinished at the start", "events (estimate)", "CPU-hours (estimate)", "rates from",
            "finished", "events (spent)", "CPU-hours (spent)"},
           rows);
  pg.p(fmt::format("Estimate: {} CPU-hours, about {} h of wall time on {} worker(s). Spent by all finished points "
                   "(including any run before this estimate): {} CPU-hours.",
                   num(est.value("cpu_hours", json()), "{:.3g}"), num(est.value("wall_hours", json()), "{:.3g}"),
                   num(est.value("workers", json())), num(spent.value("cpu_hours", json()), "{:.3g}")));
}

}  // namespace lf::fitting::report
