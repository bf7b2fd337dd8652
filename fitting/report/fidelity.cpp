#include "fitting/report/fidelity.hpp"

#include <cmath>
#include <limits>
#include <map>

#include <fmt/format.h>

#include "fitting/report/paper_values.hpp"

namespace lf::fitting::report {

using nlohmann::json;

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double num(const json& j, const std::string& k) {
  return j.contains(k) && j[k].is_number() ? j[k].get<double>() : kNaN;
}

json number_or_null(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

json row(const std::string& quantity, const std::string& box, const std::string& boundary, const std::string& sweep,
         double paper, double paper_err, double ours, double ours_err, const std::string& note) {
  return {{"quantity", quantity},
          {"box", box},
          {"boundary", boundary},
          {"sweep", sweep},
          {"paper", number_or_null(paper)},
          {"paper_err", number_or_null(paper_err)},
          {"ours", number_or_null(ours)},
          {"ours_err", number_or_null(ours_err)},
          {"agrees", verdict_name(judge(ours, ours_err, paper, paper_err))},
          {"note", note}};
}

// The fit of `label` in the paper's convention (a = A_c), or with the free scale (a = s A_c,
// labelled "<label> (free scale ...)"), or nullptr.
// (pointers into d: d.value() would return a copy)
const json* fit_of(const json& d, const std::string& label, bool free_scale = false) {
  if (!d.contains("amplitude_fits")) return nullptr;
  for (const auto& f : d["amplitude_fits"]) {
    const std::string l = f.value("label", "");
    if (f.value("free_scale", false) != free_scale) continue;
    if (free_scale ? l.rfind(label + " (free scale", 0) == 0 : l == label) return &f;
  }
  return nullptr;
}
// "; chi2/dof = X" and, where it is far above 1, what that means for the error beside it
std::string fit_quality(const json& m) {
  const double c = num(m, "chi2_dof");
  if (!std::isfinite(c)) return "";
  return c > 4 ? fmt::format("; chi2/dof = {:.3g}: the model misses the points by far more than their errors, so "
                             "its error is too small by about sqrt(chi2/dof) = {:.2g}",
                             c, std::sqrt(c))
               : fmt::format("; chi2/dof = {:.3g}", c);
}

const json* tau_of(const json& d, const std::string& label) {
  if (!d.contains("tau_fits")) return nullptr;
  for (const auto& t : d["tau_fits"])
    if (t.value("label", "") == label) return &t;
  return nullptr;
}
}  // namespace

const char* verdict_name(Verdict v) {
  switch (v) {
    case Verdict::Agrees: return "yes";
    case Verdict::Disagrees: return "no";
    case Verdict::NotJudged: return "not judged";
  }
  return "?";
}

Verdict judge(double ours, double ours_err, double paper, double paper_err) {
  if (!std::isfinite(ours) || !std::isfinite(ours_err) || ours_err < 0 || !std::isfinite(paper))
    return Verdict::NotJudged;
  const double pe = std::isfinite(paper_err) ? paper_err : 0.0;
  return std::abs(ours - paper) <= 2.0 * std::hypot(ours_err, pe) ? Verdict::Agrees : Verdict::Disagrees;
}

const char* rule_text() {
  return "Agrees when |ours - paper| <= 2 sqrt(error_ours^2 + error_paper^2): within two combined errors. A "
         "paper value stated without an error counts its error as 0; a value of ours without an error is not "
         "judged. Our omega_c error is half the sweep's omega spacing around it (the paper's own: \"the error "
         "given by the resolution of the simulations in omega\"), or the logistic fit's error where omega_c is "
         "from the odds of rolls.";
}

json fidelity_table(const json& d, const std::string& box_fallback) {
  json rows = json::array();
  // omega_c per (box, boundary), for the orderings
  std::map<std::string, std::map<std::string, std::pair<double, double>>> wc;
  if (!d.contains("sweeps")) return rows;
  for (const auto& s : d["sweeps"]) {
    const std::string label = s.value("label", "");
    const std::string boundary = s.value("boundary", "");
    const double lx = num(s, "lx");
    const std::string box = std::isfinite(lx) ? paper_box(lx) : box_fallback;
    const std::string box_note = std::isfinite(lx) ? "" : "box from the report's paper.box (no lx column); ";
    if (box.empty()) {
      rows.push_back(row("box", fmt::format("l_x = {}", lx), boundary, label, kNaN, kNaN, lx, kNaN,
                         "the paper's boxes are l_x = 50 and 400: no paper value to compare"));
      continue;
    }
    // q: the row's quantity; its paper value is that of `key` (q itself unless given)
    auto add = [&](const std::string& q, double ours, double ours_err, const std::string& note,
                   const std::string& key = "") {
      const PaperValue* p = paper_value(key.empty() ? q : key, box, boundary);
      if (!p) {
        rows.push_back(row(q, box, boundary, label, kNaN, kNaN, ours, ours_err, box_note + "the paper states none"));
        return;
      }
      rows.push_back(row(q, box, boundary, label, p->value, p->error, ours, ours_err,
                         box_note + note + (note.empty() ? "" : "; ") + "paper: " + p->source));
    };
    const double w = num(s, "omega_c"), we = num(s, "omega_c_err");
    add("omega_c", w, we, s.value("omega_c_from", ""));
    // the orderings take each (box, boundary)'s first sweep: a later one of the same boundary
    // (a continuation sweep's "ebc up" branch) must not replace the sweep the plan lists first
    if (std::isfinite(w) && std::isfinite(we)) wc[box].emplace(boundary, std::pair{w, we});
    if (s.value("delta_omega_is_bound", false)) {
      // the transient lies between two sweep points: the sweep bounds the width, it does
      // not measure it, and a bound is not judged by the two-error rule
      const double bound = num(s, "delta_omega");
      const PaperValue* p = paper_value("delta_omega", box, boundary);
      add("delta_omega", bound, kNaN,
          fmt::format("upper bound, not a measurement: <C>_t steps between two adjacent sweep points (the step "
                      "construction, transition.csv), so delta_omega <= {:.3g}{}",
                      bound,
                      p ? (p->value <= bound ? "; the paper's value lies within it" : "; the paper's value exceeds it")
                        : ""));
    } else {
      add("delta_omega", num(s, "delta_omega"), num(s, "delta_omega_err"),
          s.contains("delta_omega")      ? "two-line construction (transition.csv), error from the omega spacing"
          : s.contains("transition_csv") ? "the two-line construction found no transition (transition.csv)"
                                         : "no transition.csv beside the summary");
    }
    if (const json* t = tau_of(d, label)) add("xi", num(*t, "xi"), num(*t, "xi_err"), "");
    if (const json* f = fit_of(d, label); f && f->contains("result")) {
      const json& r = (*f)["result"];
      if (r.contains("quintic"))
        add("sigma", num(r["quintic"], "sigma"), num(r["quintic"], "sigma_err"),
            fmt::format("quintic fit{}", fit_quality(r["quintic"])));
      if (r.contains("cubic")) add("eta", num(r["cubic"], "eta"), num(r["cubic"], "eta_err"), "cubic fit");
      if (r.contains("preferred")) {
        const std::string pref = r["preferred"].get<std::string>();
        json x = row("preferred model", box, boundary, label, kNaN, kNaN, kNaN, kNaN,
                     "by AIC; the paper: the quintic form is \"in good agreement for higher eps in all cases\" "
                     "(Sec. Amplitude)");
        x["paper"] = "quintic";
        x["ours"] = pref;
        x["agrees"] = pref == "quintic" ? "yes" : "no";
        rows.push_back(x);
      }
    }
    // The same with the amplitude's scale free: the paper's sigma is that of its normal form,
    // whose amplitude a is A_c up to a scale the paper does not state; our A_c lies 7-25x
    // below that form's scale (docs/validation/paper/), so sigma in the paper's convention
    // cannot agree. With a = s A_c and s fitted, sigma rests on the shape of <A_c>(eps) alone.
    if (const json* f = fit_of(d, label, true); f && f->contains("result")) {
      const json& r = (*f)["result"];
      if (r.contains("quintic")) {
        const json& q = r["quintic"];
        add("sigma (free scale)", num(q, "sigma"), num(q, "sigma_err"),
            fmt::format("quintic fit of a = s A_c, s = {:.3g} fitted: the paper does not state the scale between "
                        "its a and A_c{}",
                        num(q, "scale"), fit_quality(q)),
            "sigma");
      }
    }
    const double lam = num(s, "lambda_c"), lam_err = num(s, "lambda_c_err");
    if (std::isfinite(lam)) {
      add("lambda_c", lam, lam_err, fmt::format("1/k_c at the point nearest threshold (eps = {:.3g})", num(s, "lambda_eps")));
      if (std::isfinite(lx))
        add("n_c", 2 * lx / lam, 2 * lx * lam_err / (lam * lam),
            box == "wide" ? "n_c = 2 l_x / lambda_c; the paper's 8 is not its own n_c = 2 l_x / lambda_c^* = 16 "
                            "(l_x = 400, lambda_c^* ~ 50) but l_x / lambda_c^*, the number of roll pairs"
                          : "n_c = 2 l_x / lambda_c");
    }
  }
  // lambda_c(Sigma): the paper states a linear growth in the wide box ("lambda_c scales
  // linearly with the shaking strength Sigma ... The inset of Fig. fig:komega shows
  // lambda_c(Sigma) for the wide container and confirms that this is indeed the case") but no
  // slope: the row's verdict is whether the fitted slope is positive by two errors.
  if (d.contains("lambda_sigma"))
    for (const auto& e : d["lambda_sigma"]) {
      const double lx = num(e, "lx");
      const std::string box = std::isfinite(lx) ? paper_box(lx) : box_fallback;
      const std::string label = e.value("sweep", "") + " [" + e.value("branch", "") + "]";
      const json& f = e["fit"];
      const std::size_t n_edge = e.value("Sigma_edge", json::array()).size();
      const std::string edge_note =
          n_edge ? fmt::format("; {} point(s) above threshold left out: their S(k) has no peak (its maximum is the "
                               "lowest k searched, k_c_edge)",
                               n_edge)
                 : "";
      json x = row("d lambda_c / d Sigma", box.empty() ? fmt::format("l_x = {}", lx) : box, e.value("branch", ""),
                   label, kNaN, kNaN, num(f, "b"), num(f, "b_err"),
                   (f.contains("error") ? f["error"].get<std::string>()
                                        : fmt::format("lambda_c = 1/k_c against Sigma = A^2 omega^2 over the {} points "
                                                      "above threshold; verdict: the slope is positive by two errors "
                                                      "(the paper gives a linear growth, no number)",
                                                      num(f, "n"))) +
                       edge_note);
      x["paper"] = "grows linearly";
      const double b = num(f, "b"), be = num(f, "b_err");
      x["agrees"] = !(std::isfinite(b) && std::isfinite(be)) ? "not judged" : (b - 2 * be > 0 ? "yes" : "no");
      rows.push_back(x);
    }
  // the orderings: omega_c(PBC) = omega_c(EBC), and DBC earlier by 0.5 +- 0.14 (narrow)
  for (const auto& [box, by] : wc) {
    if (by.count("ebc") && by.count("pbc")) {
      const auto [e, ee] = by.at("ebc");
      const auto [p, pe] = by.at("pbc");
      rows.push_back(row("omega_c(PBC) - omega_c(EBC)", box, "pbc, ebc", "", 0.0, std::hypot(0.1, 0.1), p - e,
                         std::hypot(ee, pe), "the paper: \"elastic boundary conditions have no measurable influence "
                                             "when compared to periodic boundaries\""));
    }
    if (by.count("ebc") && by.count("dbc")) {
      const auto [e, ee] = by.at("ebc");
      const auto [b, be] = by.at("dbc");
      const PaperValue* pe = paper_value("omega_c", box, "ebc");
      const PaperValue* pd = paper_value("omega_c", box, "dbc");
      if (pe && pd)
        rows.push_back(row("omega_c(EBC) - omega_c(DBC)", box, "ebc, dbc", "", pe->value - pd->value,
                           std::hypot(pe->error, pd->error), e - b, std::hypot(ee, be),
                           "the paper: dissipative walls have \"the at first counterintuitive effect of decreasing "
                           "omega_c\""));
    }
  }
  return rows;
}

std::string fidelity_csv(const json& rows) {
  auto cell = [](const json& v) -> std::string {
    if (v.is_null()) return "";
    if (v.is_number()) return fmt::format("{:.6g}", v.get<double>());
    std::string s = v.get<std::string>();
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
  };
  std::string out = "quantity,box,boundary,sweep,paper,paper_err,ours,ours_err,agrees,note\n";
  for (const auto& r : rows) {
    bool first = true;
    for (const char* k : {"quantity", "box", "boundary", "sweep", "paper", "paper_err", "ours", "ours_err", "agrees",
                          "note"}) {
      out += (first ? "" : ",") + cell(r.value(k, json()));
      first = false;
    }
    out += "\n";
  }
  return out;
}

}  // namespace lf::fitting::report
