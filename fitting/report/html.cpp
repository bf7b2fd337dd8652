#include "fitting/report/html.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "fitting/report/html_page.hpp"
#include "fitting/report/html_particles.hpp"

namespace lf::fitting::report {

using nlohmann::json;
using namespace page;

std::string base64(const std::string& in) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const unsigned v = (unsigned char)in[i] << 16 | (unsigned char)in[i + 1] << 8 | (unsigned char)in[i + 2];
    out += t[v >> 18 & 63], out += t[v >> 12 & 63], out += t[v >> 6 & 63], out += t[v & 63];
  }
  if (i + 1 == in.size()) {
    const unsigned v = (unsigned char)in[i] << 16;
    out += t[v >> 18 & 63], out += t[v >> 12 & 63], out += "==";
  } else if (i + 2 == in.size()) {
    const unsigned v = (unsigned char)in[i] << 16 | (unsigned char)in[i + 1] << 8;
    out += t[v >> 18 & 63], out += t[v >> 12 & 63], out += t[v >> 6 & 63], out += '=';
  }
  return out;
}

std::string html_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

std::string render_html(const json& d, const std::map<std::string, std::string>& figs) {
  Page pg;
  const std::string title = d.value("title", "report");
  pg.raw("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" +
         html_escape(title) + "</title>\n<style>\n"
         "body{font-family:sans-serif;max-width:60em;margin:2em auto;padding:0 1em;color:#222}\n"
         "table{border-collapse:collapse;margin:0.5em 0 1.5em}td,th{border:1px solid #bbb;"
         "padding:0.2em 0.6em;text-align:right}th{background:#eee}\n"
         "figure{margin:1em 0}img{max-width:100%}figcaption{font-size:0.9em;color:#444}\n"
         ".missing{color:#a40;font-style:italic}code{background:#f4f4f4}\n"
         "</style></head><body>\n");
  pg.raw("<h1>" + html_escape(title) + "</h1>\n");
  const auto& prov = d.value("provenance", json::object());
  pg.p(fmt::format("Written {} by leidenfrost {} (git {}) from <code>{}</code>.",
                   html_escape(prov.value("start_time", "")), html_escape(prov.value("version", "")),
                   html_escape(prov.value("git_revision", "")),
                   html_escape(d.value("report_file", ""))));
  if (!d.value("note", "").empty()) pg.p("<b>" + html_escape(d["note"].get<std::string>()) + "</b>");
  pg.raw("<p>Sections: <a href=\"#fields\">fields</a> &middot; <a href=\"#convection\">convection intensity</a> &middot; <a "
         "href=\"#tau\">correlation time</a> &middot; <a href=\"#structure\">structure "
         "factor</a> &middot; <a href=\"#amplitude\">critical amplitude</a> &middot; <a "
         "href=\"#ps\">P<sub>s</sub>(|a|)</a> &middot; <a href=\"#fidelity\">fidelity to the paper</a> &middot; "
         "<a href=\"#spacetime\">n(x,t)</a> &middot; <a href=\"#convergence\">speed against accuracy</a> &middot; "
         "<a href=\"#cost\">cost</a></p>\n");
  fields_section(pg, d, figs);

  // --- convection intensity
  pg.h2("convection", "Convection intensity");
  if (!any_sweep_has(d, "C_mean")) {
    pg.missing("No input: no sweep summary with a C_mean column, so no <C>(omega) and no C*(eps).");
  } else {
    pg.figure(figs, "C_omega",
              "&lang;C&rang;<sub>t</sub>(&omega;) (paper eq. convection_intensity) with the A&omega; "
              "line (gray) and &omega;<sub>c</sub> (dashed) as each sweep defined it.");
    pg.figure(figs, "C_star", "C* = &lang;C&rang;<sub>t</sub>/A&omega; against &epsilon;, each boundary condition.");
    std::vector<std::vector<std::string>> rows;
    for (const auto& s : d["sweeps"])
      rows.push_back({html_escape(s["label"].get<std::string>()), num(s.value("omega_c", json()), "{:.4g}"),
                      num(d["paper"]["omega_c"]) + " &plusmn; 0.1"});
    pg.table({"sweep", "&omega;<sub>c</sub> (from its &epsilon;)", "paper (narrow EBC/PBC)"}, rows);
    continuation_note(pg, d);
  }
  missing_list(pg, d, "sweeps");

  // --- tau_v
  pg.h2("tau", "Correlation time of the fluctuating velocity");
  if (d["tau_fits"].empty()) {
    pg.missing("No input: no sweep summary with tau_v and eps columns.");
  } else {
    pg.figure(figs, "tau_v", "&omega;&tau;<sub>v</sub> against |&epsilon;| below onset, with the power "
                             "law &omega;&tau;<sub>v</sub> ~ |&epsilon;|<sup>&minus;&xi;</sup> fitted (dashed).");
    std::vector<std::vector<std::string>> rows;
    for (const auto& t : d["tau_fits"])
      rows.push_back({html_escape(t["label"].get<std::string>()),
                      t.contains("error") ? html_escape(t["error"].get<std::string>()) : pm(t, "xi"),
                      num(t.value("n", json())), num(d["paper"]["xi"]) + " &plusmn; 0.02"});
    pg.table({"sweep", "&xi;", "points", "paper (narrow)"}, rows);
  }
  correlation_figure(pg, d, figs);

  // --- structure factor
  pg.h2("structure", "Static structure factor");
  if (d["structure"].empty()) {
    pg.missing("No S(k) curves: no per-run analysis file with k and S_k.");
  } else {
    pg.figure(figs, "S_k", "S(k), k = 1/&lambda;.");
  }
  missing_list(pg, d, "structure");
  if (any_sweep_has(d, "k_c")) pg.figure(figs, "k_c", "k<sub>c</sub>(&epsilon;), the position of the maximum of S(k).");
  else pg.missing("No input: no sweep summary with a k_c column.");
  if (any_sweep_has(d, "S_m")) pg.figure(figs, "S_m", "S<sub>m</sub> = max S(k) against &epsilon;.");
  else pg.missing("No input: no sweep summary with an S_m column.");
  width_sections(pg, d, figs);

  // --- amplitude fits
  pg.h2("amplitude", "Critical amplitude and the noise intensity");
  if (d["amplitude_fits"].empty()) {
    pg.missing("No input: no sweep summary with an A_c_mean column, so no fit of eta or sigma.");
    pg.figure(figs, "A_c", "The most probable |a| of the exact P<sub>s</sub> at the paper's &eta; "
                           "(cubic, eq. a_max) and &sigma; range (quintic, eq. a_max5): theory only.");
  } else {
    pg.figure(figs, "A_c",
              "&lang;A<sub>c</sub>&rang;<sub>t</sub> with the cubic (dotted, eq. a_max) and quintic "
              "(dashed, eq. a_max5) fits, the most probable |a| of the exact P<sub>s</sub>; gray: the "
              "paper's &eta; and &sigma; range.");
    std::vector<std::vector<std::string>> rows;
    for (const auto& f : d["amplitude_fits"]) {
      const std::string label = html_escape(f["label"].get<std::string>());
      if (f.contains("error")) {
        rows.push_back({label, "not fitted", html_escape(f["error"].get<std::string>()), "", "", "", "", "", ""});
        continue;
      }
      const auto& r = f["result"];
      for (const char* m : {"cubic", "quintic"}) {
        if (!r.contains(m)) continue;
        const auto& x = r[m];
        const std::string p = std::string(m) == "cubic" ? "eta" : "sigma";
        const std::string paper =
            p == "eta" ? num(d["paper"]["eta"])
                       : num(d["paper"]["sigma_lo"]) + " to " + num(d["paper"]["sigma_hi"]);
        rows.push_back({label, m, pm(x, p) + (x.contains(p + "_err_bootstrap")
                                                  ? " (bootstrap " + num(x[p + "_err_bootstrap"], "{:.2g}") + ")"
                                                  : ""),
                        paper,
                        x.contains("omega_c")      ? pm(x, "omega_c")
                        : f.value("x_name", "") == "omega" ? std::string("given")
                                                           : std::string("&ndash; (data in &epsilon;)"),
                        x.contains("scale") ? pm(x, "scale") : std::string("1 (paper)"),
                        num(x["chi2"]) + " / " + num(x["dof"]), num(x["aic"]),
                        r.value("preferred", "") == m ? "preferred" : ""});
      }
    }
    pg.table({"data", "model", "&eta; or &sigma; (Jacobian error)", "paper", "&omega;<sub>c</sub>",
              "scale s (a = s A<sub>c</sub>)", "&chi;<sup>2</sup> / dof", "AIC", ""},
             rows);
  }

  // --- P_s
  pg.h2("ps", "Stationary distribution of |a|");
  pg.figure(figs, "P_s", "P<sub>s</sub>(|a|): histograms from the particles, the Swift-Hohenberg "
                         "solver and the Langevin integrator, and the exact P<sub>s</sub> (dashed).");
  if (d["ps"].value("theory_only", false))
    pg.missing("No input fixes the parameters of P_s: the curves are the exact P_s at the paper's "
               "eta and sigma (theory only, no data).");
  missing_list(pg, d, "ps");
  if (!d["ps"]["mle"].empty()) {
    std::vector<std::vector<std::string>> rows;
    for (const auto& f : d["ps"]["mle"])
      for (const char* m : {"cubic", "quintic"}) {
        if (!f["result"].contains(m)) continue;
        const auto& x = f["result"][m];
        const std::string p = std::string(m) == "cubic" ? "eta" : "sigma";
        const bool has_lambda = f.contains("lambda") && f["lambda"].contains(m) && f["lambda"][m].is_number();
        rows.push_back({short_input(f["input"].get<std::string>()), m, pm(x, "eps"), pm(x, p),
                        num(x["log_likelihood"], "{:.7g}"),
                        num(x["n"], "{:.0f}") + " (" + num(x.value("n_eff", json()), "{:.0f}") + ")",
                        f.contains("eps_point") ? num(f["eps_point"], "{:.3g}") : "&ndash;",
                        has_lambda ? num(f["lambda"][m], "{:.3g}") : "&ndash;",
                        f["result"].value("preferred", "") == m ? "preferred" : ""});
      }
    for (const auto& f : d["ps"]["mle"])
      if (f["result"].contains("not_fitted"))
        for (const auto& [m, why] : f["result"]["not_fitted"].items())
          rows.push_back({short_input(f["input"].get<std::string>()), m,
                          "no interior maximum: " + html_escape(why.get<std::string>()), "", "", "", "", "", ""});
    pg.table({"samples", "model", "&epsilon;&prime;", "&eta;&prime; or &sigma;&prime;", "log L",
              "n (n<sub>eff</sub>)", "&epsilon; of the point", "&lambda;", ""},
             rows);
    pg.p("Maximum likelihood with the exact P<sub>s</sub> on the raw samples r = &lambda;|a|; the family is "
         "closed under that change of scale (quintic: &epsilon;&prime; = &epsilon;&lambda;<sup>4</sup>, "
         "&sigma;&prime; = &sigma;&lambda;<sup>6</sup>; cubic: &epsilon;&prime; = &epsilon;&lambda;<sup>2</sup>, "
         "&eta;&prime; = &eta;&lambda;<sup>4</sup>), so &lambda; follows from &epsilon;&prime; and the point's "
         "own &epsilon; (&ndash;: unknown, or of the other sign). A &lambda; constant across &epsilon; is the "
         "test that the particles follow the model. Errors are those of n<sub>eff</sub> independent samples "
         "(blocking of the series).");
  }

  if (d["ps"].contains("distances") && !d["ps"]["distances"].empty()) {
    std::vector<std::vector<std::string>> rows;
    std::vector<std::string> sh_files;
    for (const auto& r : d["ps"]["distances"])
      for (const auto& sh : r["sh"])
        if (std::find(sh_files.begin(), sh_files.end(), sh.value("file", "")) == sh_files.end())
          sh_files.push_back(sh.value("file", ""));
    for (const auto& r : d["ps"]["distances"]) {
      std::vector<std::string> row{short_input(r["input"].get<std::string>()),
                                   num(r.value("eps_point", json()), "{:.3g}"), num(r["n_eff"], "{:.0f}"),
                                   num(r.value("noise_floor_all", json()), "{:.3f}") + " &ndash; " +
                                       num(r["noise_floor"], "{:.3f}"),
                                   num(r.value("exact_cubic", json()), "{:.3f}"),
                                   num(r.value("exact_quintic", json()), "{:.3f}")};
      row.push_back(r.contains("langevin_L1")
                        ? num(r["langevin_L1"], "{:.3f}") + " (" + r["langevin_model"].get<std::string>() + ")"
                        : "&ndash;");
      for (const auto& f : sh_files) {
        std::string v = "&ndash;";
        for (const auto& sh : r["sh"])
          if (sh.value("file", "") == f) v = num(sh["L1_mean_units"], "{:.3f}");
        row.push_back(v);
      }
      rows.push_back(row);
    }
    std::vector<std::string> head{"samples", "&epsilon; of the point", "n<sub>eff</sub>", "noise floor (n &ndash; n<sub>eff</sub>)",
                                  "exact P<sub>s</sub>, cubic MLE", "exact P<sub>s</sub>, quintic MLE",
                                  "Langevin at the preferred MLE"};
    for (const auto& f : sh_files) head.push_back("SH " + short_input(f) + " (units of the mean)");
    pg.table(head, rows);
    pg.p("L1 distance of each particle histogram of A<sub>c</sub>(t) to the descriptions beside it "
         "(0: identical, 2: disjoint), on the histogram's bins. The noise floor is the distance that "
         "sampling alone gives: with every sample independent (the lower value) and with "
         "n<sub>eff</sub> independent samples from the blocking of the series' mean (the upper value; "
         "a bin's count decorrelates faster than the slowest mode). A distance inside that range says "
         "the histogram cannot tell the two apart. The exact P<sub>s</sub> are fitted to these very "
         "samples, which lowers their distance further. The Langevin ensemble ran at the point's preferred MLE "
         "in units of the fit's scale s and is read as a = s r; Swift-Hohenberg has no mapping onto "
         "A<sub>c</sub>'s units and is compared in units of each one's mean (shape only). "
         "&ndash;: no fit, or no run at these parameters.");
  }

  // --- fidelity
  pg.h2("fidelity", "Fidelity to the paper");
  if (!d.contains("fidelity") || d["fidelity"].empty()) {
    pg.missing("No sweep summary, so nothing to set beside the paper's numbers.");
  } else {
    pg.p(html_escape(d.value("fidelity_rule", "")) + " The same table is fidelity.csv beside this page.");
    std::vector<std::vector<std::string>> rows;
    auto value = [](const json& r, const char* k, const char* e) {
      const json& v = r.value(k, json());
      if (v.is_string()) return html_escape(v.get<std::string>());
      if (!v.is_number()) return std::string("&ndash;");
      const json& err = r.value(e, json());
      return num(v, "{:.4g}") + (err.is_number() ? " &plusmn; " + num(err, "{:.2g}") : std::string(""));
    };
    for (const auto& r : d["fidelity"])
      rows.push_back({html_escape(r.value("quantity", "")), html_escape(r.value("box", "")),
                      html_escape(r.value("boundary", "")), html_escape(r.value("sweep", "")),
                      value(r, "paper", "paper_err"), value(r, "ours", "ours_err"), html_escape(r.value("agrees", "")),
                      html_escape(r.value("note", ""))});
    pg.table({"quantity", "box", "boundary", "sweep", "paper", "ours", "agrees?", "note"}, rows);
  }

  convergence_section(pg, d, figs);

  // --- cost
  pg.h2("cost", "Cost of each input");
  pipeline_cost_section(pg, d);
  if (d["costs"].empty()) {
    pg.missing("No input files, so no costs.");
  } else {
    std::vector<std::vector<std::string>> rows;
    for (const auto& c : d["costs"])
      rows.push_back({html_escape(c["input"].get<std::string>()), html_escape(c["kind"].get<std::string>()),
                      num(c.value("wall_seconds", json()), "{:.4g}"),
                      c["work"].is_number() ? num(c["work"], "{:.4g}") + " " + c["work_unit"].get<std::string>()
                                            : "&ndash;"});
    pg.table({"input", "level of description", "wall time (s)", "work"}, rows);
    pg.p("&ndash;: the input does not record it.");
  }
  pg.raw("</body></html>\n");
  return pg.str();
}

}  // namespace lf::fitting::report
