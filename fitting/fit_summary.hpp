#pragma once
// The fits as the `fit` command and the report run them, and their JSON summaries.
//
// Least squares (fit --data):
//   {"cubic": {"eta", "eta_err", "eta_err_bootstrap", "chi2", "dof", "chi2_dof", "aic", "bic"
//              [, "omega_c", "omega_c_err", "omega_c_err_bootstrap"]},
//    "quintic": {"sigma", "sigma_err", ...},
//    ["omega_c", "omega_c_err" (when fitted: the preferred model's),]
//    "preferred": "cubic" | "quintic"  (when both were fitted)}
// Maximum likelihood (fit --samples):
//   {"cubic": {"eps", "eps_err", "eta", "eta_err", "corr_eps_eta", "log_likelihood", "n",
//              "n_eff", "scale", "aic", "bic"}, "quintic": {...}, "preferred"}
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "fitting/least_squares.hpp"
#include "fitting/likelihood.hpp"

namespace lf::fitting {

// "cubic" | "quintic" | "both"; throws InputError otherwise.
std::vector<Model> models_from_option(const std::string& s);

struct AmplitudeFits {
  std::vector<ModeFit> fits;
  std::string preferred;  // empty with one model
};

// Each model fitted, then bootstrapped with `bootstrap_samples` replicates (0: none).
AmplitudeFits fit_amplitudes(const AmplitudeData& d, const std::vector<Model>& models,
                             const FitOptions& o, int bootstrap_samples, std::uint64_t seed);
nlohmann::json to_json(const AmplitudeFits& f);

struct SampleFits {
  std::vector<SampleFit> fits;
  std::string preferred;
  std::map<std::string, std::string> failed;  // model -> why it has no maximum-likelihood fit
};
// n_eff: the independent-sample count the errors assume (0: every sample independent).
SampleFits fit_sample_models(const std::vector<double>& r, const std::vector<Model>& models,
                             const std::string& origin, double n_eff = 0);
nlohmann::json to_json(const SampleFits& f);

}  // namespace lf::fitting
