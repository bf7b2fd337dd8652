#include "fitting/fit_summary.hpp"

#include "common/error.hpp"
#include "fitting/bootstrap.hpp"
#include "fitting/selection.hpp"

namespace lf::fitting {

std::vector<Model> models_from_option(const std::string& s) {
  if (s == "cubic") return {Model::Cubic};
  if (s == "quintic") return {Model::Quintic};
  if (s == "both") return {Model::Cubic, Model::Quintic};
  throw InputError("--model " + s + ": must be cubic, quintic or both");
}

AmplitudeFits fit_amplitudes(const AmplitudeData& d, const std::vector<Model>& models,
                             const FitOptions& o, int bootstrap_samples, std::uint64_t seed) {
  AmplitudeFits out;
  std::vector<Candidate> cand;
  for (Model m : models) {
    ModeFit f = fit_mode(d, m, o);
    if (bootstrap_samples > 0) bootstrap(d, o, f, bootstrap_samples, seed);
    cand.push_back({stationary::name(m), f.aic, f.bic});
    out.fits.push_back(std::move(f));
  }
  if (out.fits.size() > 1) out.preferred = preferred(cand);
  return out;
}

nlohmann::json to_json(const AmplitudeFits& f) {
  nlohmann::json j = nlohmann::json::object();
  const ModeFit* pref = nullptr;
  for (const auto& x : f.fits) {
    const std::string p = noise_name(x.model);
    nlohmann::json o;
    o[p] = x.D;
    o[p + "_err"] = x.D_err;
    if (x.bootstrap_samples > 0 && x.D_err_bootstrap >= 0) o[p + "_err_bootstrap"] = x.D_err_bootstrap;
    o["chi2"] = x.chi2;
    o["dof"] = x.dof;
    o["chi2_dof"] = x.dof > 0 ? x.chi2 / x.dof : 0.0;
    o["aic"] = x.aic;
    o["bic"] = x.bic;
    o["weighted"] = x.weighted;
    if (x.has_scale) {
      o["scale"] = x.scale;  // a = s A_c
      o["scale_err"] = x.scale_err;
    }
    if (x.has_omega_c) {
      o["omega_c"] = x.omega_c;
      o["omega_c_err"] = x.omega_c_err;
      if (x.bootstrap_samples > 0 && x.omega_c_err_bootstrap >= 0)
        o["omega_c_err_bootstrap"] = x.omega_c_err_bootstrap;
    }
    j[stationary::name(x.model)] = o;
    if (f.fits.size() == 1 || f.preferred == stationary::name(x.model)) pref = &x;
  }
  if (pref && pref->has_omega_c) {
    j["omega_c"] = pref->omega_c;
    j["omega_c_err"] = pref->omega_c_err;
  }
  if (!f.preferred.empty()) j["preferred"] = f.preferred;
  return j;
}

SampleFits fit_sample_models(const std::vector<double>& r, const std::vector<Model>& models,
                             const std::string& origin, double n_eff) {
  SampleFits out;
  std::vector<Candidate> cand;
  // A model whose maximum lies outside its family (no interior maximum) is recorded as such;
  // the others are still fitted. Only when none fits is it an error.
  std::string errors;
  for (Model m : models) {
    try {
      out.fits.push_back(fit_samples(r, m, origin, n_eff));
      cand.push_back({stationary::name(m), out.fits.back().aic, out.fits.back().bic});
    } catch (const InputError& e) {
      out.failed[stationary::name(m)] = e.what();
      errors += (errors.empty() ? "" : "; ") + std::string(e.what());
    }
  }
  if (out.fits.empty()) throw InputError(errors);
  if (out.fits.size() > 1) out.preferred = preferred(cand);
  return out;
}

nlohmann::json to_json(const SampleFits& f) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& x : f.fits) {
    const std::string p = noise_name(x.model);
    j[stationary::name(x.model)] = {{"eps", x.eps},
                                    {"eps_err", x.eps_err},
                                    {p, x.D},
                                    {p + "_err", x.D_err},
                                    {"corr_eps_" + p, x.corr_eps_D},
                                    {"log_likelihood", x.log_likelihood},
                                    {"n", x.n},
                                    {"n_eff", x.n_eff},
                                    {"scale", x.scale},
                                    {"aic", x.aic},
                                    {"bic", x.bic}};
  }
  if (!f.preferred.empty()) j["preferred"] = f.preferred;
  for (const auto& [m, why] : f.failed) j["not_fitted"][m] = why;
  return j;
}

}  // namespace lf::fitting
