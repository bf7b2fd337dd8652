#include "fitting/convergence.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/block_average.hpp"
#include "common/error.hpp"
#include "fitting/fit_summary.hpp"

namespace lf::fitting {

std::vector<ConvergenceRung> convergence_ladder(const std::vector<PointSeries>& points, double omega_ref, int rungs) {
  std::vector<ConvergenceRung> out;
  if (points.empty()) return out;
  double L_max = std::numeric_limits<double>::infinity();
  std::size_t ref = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto& p = points[i];
    if (p.t.size() < 2) continue;
    L_max = std::min(L_max, p.t.back() - p.t0);
    if (std::abs(p.omega - omega_ref) < std::abs(points[ref].omega - omega_ref)) ref = i;
  }
  if (!std::isfinite(L_max) || !(L_max > 0)) return out;
  for (int k = 0; k < rungs; ++k) {
    ConvergenceRung r;
    r.L = L_max / std::pow(2.0, k);
    AmplitudeData d;
    d.abscissa = Abscissa::Omega;
    d.origin = "the convergence ladder";
    std::vector<std::pair<double, std::pair<double, double>>> rows;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const auto& p = points[i];
      std::vector<double> cut;
      for (std::size_t j = 0; j < p.t.size() && p.t[j] <= p.t0 + r.L; ++j)
        if (std::isfinite(p.A[j])) cut.push_back(p.A[j]);
      r.wall_seconds += p.wall_per_time * (p.t0 + r.L);
      if (cut.size() < 64) continue;
      const auto m = block_mean(cut);
      if (i == ref) {
        r.A_ref = m.mean;
        r.A_ref_err = m.error;
      }
      if (m.mean > 0 && m.error > 0) rows.push_back({p.omega, {m.mean, m.error}});
    }
    std::sort(rows.begin(), rows.end());
    for (const auto& [w, ae] : rows) {
      d.x.push_back(w);
      d.A.push_back(ae.first);
      d.A_err.push_back(ae.second);
    }
    try {
      d = merge_seeds(d);
      if (d.size() < 4) throw InputError("fewer than four frequencies");
      FitOptions fo;
      fo.free_omega_c = true;
      const auto fits = fit_amplitudes(d, {stationary::Model::Quintic}, fo, 0, 1);
      const auto& f = fits.fits.at(0);
      r.fitted = true;
      r.sigma = f.D;
      r.sigma_err = f.D_err;
      r.omega_c = f.omega_c;
      r.omega_c_err = f.omega_c_err;
    } catch (const std::exception& e) {
      r.why = e.what();
    }
    out.push_back(r);
  }
  return out;
}

}  // namespace lf::fitting
