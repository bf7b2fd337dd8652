#include "fitting/report/ps_compare.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "continuum/stationary/stationary.hpp"
#include "fitting/report/ps_distance.hpp"

namespace lf::fitting::report {

using nlohmann::json;

namespace {
std::vector<double> vec(const json& j) {
  std::vector<double> v;
  for (const auto& x : j) v.push_back(x.is_number() ? x.get<double>() : std::nan(""));
  return v;
}

bool close(double a, double b) { return std::abs(a - b) <= 1e-4 * std::max(std::abs(a), std::abs(b)); }

json finite_or_null(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

const char* noise_key(const std::string& model) { return model == "quintic" ? "sigma" : "eta"; }
}  // namespace

void compare_ps(json& ps) {
  json rows = json::array();
  if (!ps.contains("histograms") || !ps.contains("mle")) {
    ps["distances"] = rows;
    return;
  }
  auto& hists = ps["histograms"];
  for (const auto& p : hists) {
    if (p.value("source", "") != "particles" || !p.contains("input")) continue;
    const std::string input = p["input"].get<std::string>();
    const auto pe = vec(p["edges"]), pd = vec(p["density"]);
    const json* mle = nullptr;
    for (const auto& m : ps["mle"])
      if (m.value("input", "") == input) mle = &m;
    json row{{"input", input}};
    const double n_eff = p.value("n_eff", 0.0);
    row["n_eff"] = n_eff;
    // between the two: every sample independent (a lower bound), and n_eff from the blocking of
    // the mean (an upper one: a bin's indicator decorrelates faster than the series' slowest mode)
    row["noise_floor"] = finite_or_null(l1_noise_floor(pe, pd, n_eff));
    row["noise_floor_all"] = finite_or_null(l1_noise_floor(pe, pd, p.value("n", 0.0)));
    if (mle && mle->contains("eps_point")) row["eps_point"] = (*mle)["eps_point"];
    const json res = mle ? (*mle)["result"] : json::object();
    for (const char* model : {"cubic", "quintic"}) {
      if (!res.contains(model)) continue;
      const auto& f = res[model];
      const stationary::Distribution P(stationary::model_from_name(model), f["eps"].get<double>(),
                                       f[noise_key(model)].get<double>());
      row[std::string("exact_") + model] = finite_or_null(l1_to_distribution(pe, pd, P));
    }
    // the Langevin ensemble at the preferred MLE, in units of its scale
    const std::string pref = res.value("preferred", "");
    if (res.contains(pref)) {
      const auto& f = res[pref];
      const int m = stationary::order(stationary::model_from_name(pref));
      const double s = f["scale"].get<double>();
      const double eps_s = f["eps"].get<double>() / std::pow(s, 2 * m);
      const double D_s = f[noise_key(pref)].get<double>() / std::pow(s, 2 * m + 2);
      for (auto& L : hists) {
        if (L.value("source", "") != "langevin" || L.value("model", "") != pref || !L.contains("eps") ||
            !L.contains("D"))
          continue;
        if (!close(L["eps"].get<double>(), eps_s) || !close(L["D"].get<double>(), D_s)) continue;
        L["paired_with"] = input;
        L["scale"] = s;
        row["langevin"] = L.value("file", "");
        row["langevin_model"] = pref;
        row["langevin_L1"] = finite_or_null(l1_between(pe, pd, vec(L["edges"]), vec(L["density"]), s));
      }
    }
    // Swift-Hohenberg: no mapping of its units onto A_c's, so the shapes in units of each mean
    json sh = json::array();
    const double mp = histogram_mean(pe, pd);
    for (const auto& S : hists) {
      if (S.value("source", "") != "sh") continue;
      const auto se = vec(S["edges"]), sd = vec(S["density"]);
      const double ms = histogram_mean(se, sd);
      sh.push_back({{"file", S.value("file", "")},
                    {"L1_mean_units", finite_or_null(l1_between(pe, pd, se, sd, mp / ms))}});
    }
    row["sh"] = sh;
    rows.push_back(row);
  }
  ps["distances"] = rows;
}

}  // namespace lf::fitting::report
