#pragma once
// Exact stationary distribution of the complex amplitude equation
//   da/dt = eps a - |a|^(2m) a + sqrt(D) zeta(t),  zeta = zeta_x + i zeta_y,
//   <zeta_x(t) zeta_x(t')> = <zeta_y(t) zeta_y(t')> = delta(t - t'),
// m = 1 (cubic, D = eta; paper eq. a_max) or m = 2 (quintic, D = sigma; paper eq. quintic).
// The drift is a gradient, -dV/da*, V = -eps|a|^2/2 + |a|^(2m+2)/(2m+2), so the stationary
// density in the plane is exp(-2V/D) and the radial density of r = |a| is
//   P_s(r) = r exp[(2/D)(eps r^2/2 - r^(2m+2)/(2m+2))] / Z.
#include <string>
#include <vector>

namespace lf::stationary {

enum class Model { Cubic = 1, Quintic = 2 };
struct QuadratureTerm;

const char* name(Model m);                  // "cubic" | "quintic"
Model model_from_name(const std::string&);  // throws InputError
inline int order(Model m) { return static_cast<int>(m); }  // m

// log of the unnormalised radial density, r > 0: log r + (2/D)(eps r^2/2 - r^(2m+2)/(2m+2)).
double log_density_unnormalised(Model m, double eps, double D, double r);

// Most probable |a|: sqrt(u), u the positive root of u^(m+1) - eps u - D/2 = 0. Valid and
// accurate to full double precision for every eps (any sign) and D > 0.
double mode(Model m, double eps, double D);
// d(mode)/d(eps) and d(mode)/d(D), by implicit differentiation of the root equation.
struct ModeGradient {
  double d_eps, d_D;
};
ModeGradient mode_gradient(Model m, double eps, double D);

// The paper's closed forms, as printed: eq. (a_max) sqrt((eps + sqrt(eps^2 + 2 eta))/2), and
// eq. (a_max5) sigma^(1/6) sqrt(beta/Omega + Omega/3), which returns NaN once 16 beta^3 > 27
// (the real-arithmetic breakdown). Kept for comparison with mode().
double cubic_mode_paper(double eps, double eta);
double quintic_mode_paper(double eps, double sigma);

// The normalised distribution: Z, mean and standard deviation by adaptive quadrature (GSL),
// working with the log-density relative to its maximum so nothing overflows.
// Valid for D in [1e-8, 1] and eps in [-1, 1] (and beyond, within double range).
class Distribution {
 public:
  Distribution(Model m, double eps, double D);

  Model model() const { return m_; }
  double eps() const { return eps_; }
  double D() const { return D_; }
  double mode() const { return mode_; }
  double mean() const { return mean_; }
  double stddev() const { return std_; }
  double log_Z() const { return log_z_; }  // log of the normalisation of exp(log_density_unnormalised)

  double pdf(double r) const;
  double log_pdf(double r) const;
  double cdf(double r) const;          // by quadrature
  double quantile(double p) const;     // inverse CDF (root of cdf(r) = p, GSL Brent)
  // [0, r_hi]: beyond r_hi the density is below 1e-300 relative to its maximum.
  double support_max() const { return r_hi_; }
  // r and P_s(r) on n points spanning the support.
  void table(int n, std::vector<double>& r, std::vector<double>& p) const;

 private:
  double integrate(const struct QuadratureTerm& c, double a, double b) const;
  Model m_;
  double eps_, D_;
  double mode_, log_peak_, log_z_, mean_, std_, r_lo_, r_hi_;
  std::vector<double> breaks_;  // quadrature breakpoints: fixed drops of the log-density
};

}  // namespace lf::stationary
