#pragma once
// The report's data read from the particles' own files beyond the sweep summaries: the
// time-averaged fields (Fig. fig:2dfields), F_v(tau) (Fig. fig:CorrelationTime a), n(x,t)
// for each box width (Fig. fig:SpatioTemporal), lambda_c(Sigma) (Fig. fig:komega, inset),
// the particles' speed against accuracy (block analysis of the sweeps' own runs) and a
// pipeline's cost (estimated and spent). Nothing here draws or formats.
#include <nlohmann/json.hpp>

#include "common/scene.hpp"

namespace lf::fitting::report {

void gather_particle_data(const Scene& scene, nlohmann::json& out);

// lambda_c = a + b Sigma fitted to points (Sigma_i, lambda_i +- err_i), weighted where every
// err_i > 0 (GSL's gsl_fit_wlinear), else unweighted (gsl_fit_linear). Returns {a, a_err, b,
// b_err, cov_ab, chi2, n}; with fewer than three points {"error": why}.
nlohmann::json fit_line(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& err);

}  // namespace lf::fitting::report
