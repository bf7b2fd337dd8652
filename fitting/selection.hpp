#pragma once
// Information criteria for comparing the cubic and quintic fits on the same data.
// Weighted data (known A_err): -2 log L = chi2 + const, so AIC = chi2 + 2k and
// BIC = chi2 + k ln n. Unweighted data (the error scale is estimated from the residuals):
// -2 log L = n ln(RSS/n) + const, so AIC = n ln(RSS/n) + 2k, BIC = n ln(RSS/n) + k ln n.
// The constant is the same for both models, so only differences mean anything.
#include <string>
#include <vector>

namespace lf::fitting {

double aic(double chi2, int k, std::size_t n, bool weighted);
double bic(double chi2, int k, std::size_t n, bool weighted);

struct Candidate {
  std::string name;
  double aic, bic;
};
// The candidate with the lowest AIC (ties broken by BIC, then by order). With equal
// numbers of parameters, as for cubic and quintic here, AIC and BIC rank alike.
std::string preferred(const std::vector<Candidate>& c);

}  // namespace lf::fitting
