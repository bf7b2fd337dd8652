#include "fitting/bootstrap.hpp"

#include <cmath>

#include "common/error.hpp"
#include "common/rng.hpp"

namespace lf::fitting {

void bootstrap(const AmplitudeData& d, const FitOptions& o, ModeFit& fit, int B,
               std::uint64_t seed) {
  const std::size_t n = d.size();
  std::vector<double> res(n);
  const double inflate = std::sqrt(double(n) / std::max(fit.dof, 1));
  for (std::size_t i = 0; i < n; ++i)
    res[i] = (d.A[i] - fit.fitted[i]) / (d.weighted() ? d.A_err[i] : 1.0) * inflate;

  FitOptions ob = o;
  ob.D_start = fit.D;
  ob.omega_c_start = fit.omega_c;
  ob.scale_start = fit.scale;
  AmplitudeData db = d;
  double s1D = 0, s2D = 0, s1w = 0, s2w = 0;
  int ok = 0;
  for (int b = 0; b < B; ++b) {
    Rng rng(seed, static_cast<std::uint64_t>(b));  // one stream per replicate
    for (std::size_t i = 0; i < n; ++i) {
      // A non-positive synthetic amplitude is kept: the fit itself does not require A > 0.
      if (d.weighted()) {
        db.A[i] = fit.fitted[i] + d.A_err[i] * rng.normal();
      } else {
        const std::size_t j = static_cast<std::size_t>(rng.uniform() * double(n));
        db.A[i] = fit.fitted[i] + res[std::min(j, n - 1)];
      }
    }
    try {
      const ModeFit f = fit_mode(db, fit.model, ob);
      const double lD = std::log(f.D);
      s1D += lD, s2D += lD * lD;
      s1w += f.omega_c, s2w += f.omega_c * f.omega_c;
      ++ok;
    } catch (const InputError&) {
      // not converged: dropped
    }
  }
  fit.bootstrap_samples = ok;
  if (ok < std::max(2, B / 2)) {
    fit.D_err_bootstrap = fit.omega_c_err_bootstrap = -1;
    return;
  }
  auto sd = [ok](double s1, double s2) {
    const double m = s1 / ok;
    return std::sqrt(std::max(0.0, (s2 / ok - m * m) * ok / (ok - 1)));
  };
  fit.D_err_bootstrap = fit.D * sd(s1D, s2D);  // in log D, as the Jacobian error
  fit.omega_c_err_bootstrap = fit.has_omega_c ? sd(s1w, s2w) : 0.0;
}

}  // namespace lf::fitting
