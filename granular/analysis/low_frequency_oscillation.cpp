#include "granular/analysis/low_frequency_oscillation.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_sf_psi.h>

#include "common/fft.hpp"

namespace lf::granular::analysis {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Welch PSD of z into s.f, s.power; returns the degrees of freedom of a bin.
double welch(std::span<const double> z, double dt, std::size_t L, Spectrum& s) {
  const std::size_t n = z.size(), hop = std::max<std::size_t>(L / 2, 1);
  const std::size_t K = 1 + (n - L) / hop;
  std::vector<double> w(L);
  double U = 0;
  for (std::size_t i = 0; i < L; ++i) {
    w[i] = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(L - 1));
    U += w[i] * w[i];
  }
  lf::RealFft fft(L);
  const std::size_t nf = L / 2 + 1;
  s.power.assign(nf, 0.0);
  // the segment's least-squares line: t = i - (L - 1)/2 makes the two fits independent
  const double tc = 0.5 * static_cast<double>(L - 1);
  double stt = 0;
  for (std::size_t i = 0; i < L; ++i) stt += (static_cast<double>(i) - tc) * (static_cast<double>(i) - tc);
  for (std::size_t k = 0; k < K; ++k) {
    const double* y = z.data() + k * hop;
    double sy = 0, sty = 0;
    for (std::size_t i = 0; i < L; ++i) {
      sy += y[i];
      sty += (static_cast<double>(i) - tc) * y[i];
    }
    const double mean = sy / static_cast<double>(L), slope = stt > 0 ? sty / stt : 0.0;
    for (std::size_t i = 0; i < L; ++i)
      fft.real()[i] = (y[i] - mean - slope * (static_cast<double>(i) - tc)) * w[i];
    fft.forward();
    for (std::size_t m = 0; m < nf; ++m) {
      s.power[m] += std::norm(fft.spectrum()[m]);
    }
  }
  s.f.resize(nf);
  for (std::size_t m = 0; m < nf; ++m) {
    s.f[m] = static_cast<double>(m) / (static_cast<double>(L) * dt);
    const double one_sided = (m == 0 || 2 * m == L) ? 1.0 : 2.0;
    s.power[m] *= one_sided * dt / (U * static_cast<double>(K));
  }
  s.segments = K;
  // Welch (1967): nu = 2K / (1 + 2 sum_j (1 - j/K) rho_j), rho_j the squared overlap
  // correlation of the window at shift j hop
  double corr = 0;
  for (std::size_t j = 1; j < K && j * hop < L; ++j) {
    double c = 0;
    for (std::size_t i = 0; i + j * hop < L; ++i) c += w[i] * w[i + j * hop];
    corr += (1.0 - static_cast<double>(j) / static_cast<double>(K)) * (c / U) * (c / U);
  }
  return 2.0 * static_cast<double>(K) / (1.0 + 2.0 * corr);
}

// ln of the bent power law without its P0: -ln(1 + (f / fb)^beta), from ln f
double shape(double lnf, double lfb, double beta) { return -std::log1p(std::exp(beta * (lnf - lfb))); }

struct FloorFit {
  double lP0 = 0, lfb = 0, beta = 0, cost = std::numeric_limits<double>::infinity();
};

// least squares of y = ln P - bias on lP0 + shape over the bins `use` (lP0 in closed form)
FloorFit fit_floor(const std::vector<double>& lnf, const std::vector<double>& y, const std::vector<char>& use) {
  const auto& f = lnf;
  const double lf_lo = lnf.front(), lf_hi = lnf.back();
  FloorFit best;
  const auto eval = [&](double lfb, double beta) {
    double s = 0, c = 0, nu = 0;
    for (std::size_t i = 0; i < f.size(); ++i)
      if (use[i]) {
        s += y[i] - shape(f[i], lfb, beta);
        nu += 1;
      }
    const double lP0 = s / nu;
    for (std::size_t i = 0; i < f.size(); ++i)
      if (use[i]) {
        const double r = y[i] - lP0 - shape(f[i], lfb, beta);
        c += r * r;
      }
    if (c < best.cost) best = {lP0, lfb, beta, c};
  };
  // a grid over the corner (a decade either side of the band) and the slope, then zoom in
  double l0 = lf_lo - std::log(10.0), l1 = lf_hi + std::log(10.0), b0 = 0.0, b1 = 8.0;
  for (int round = 0; round < 4; ++round) {
    const int ng = 24;
    for (int i = 0; i <= ng; ++i)
      for (int j = 0; j <= ng; ++j) eval(l0 + (l1 - l0) * i / ng, b0 + (b1 - b0) * j / ng);
    const double dl = 2 * (l1 - l0) / ng, db = 2 * (b1 - b0) / ng;
    l0 = best.lfb - dl; l1 = best.lfb + dl;
    b0 = std::max(0.0, best.beta - db); b1 = std::min(8.0, best.beta + db);
  }
  return best;
}
}  // namespace

const char* lfo_reason_name(LfoReason r) {
  switch (r) {
    case LfoReason::found: return "found";
    case LfoReason::too_short: return "too_short";
    case LfoReason::not_significant: return "not_significant";
    case LfoReason::edge: return "edge";
  }
  return "?";
}

double parabola_vertex_offset(double ym1, double y0, double yp1) {
  if (!(y0 >= ym1 && y0 >= yp1)) return 0.0;
  const double den = ym1 - 2 * y0 + yp1;
  if (!(den < 0)) return 0.0;
  return std::clamp(0.5 * (ym1 - yp1) / den, -0.5, 0.5);
}

Spectrum lfo_spectrum(std::span<const double> z, double dt, double f_max) { return lfo_spectrum(z, dt, f_max, {}); }

Spectrum lfo_spectrum(std::span<const double> z, double dt, double f_max, const LfoOptions& opt) {
  Spectrum s;
  s.f_peak = kNaN;
  s.peak_ratio = kNaN;
  const std::size_t n = z.size();
  if (n < 8 || !(dt > 0)) return s;
  const std::size_t L = std::clamp<std::size_t>(static_cast<std::size_t>(std::lround(opt.segment / dt)), 8, n);
  s.dof = welch(z, dt, L, s);
  s.floor.assign(s.f.size(), 0.0);
  // band: from bin 2 (bins 0, 1 carry what the segments' line removal and window leave of
  // the drift) to f_max, below the Nyquist bin
  const std::size_t m_lo = 2;
  std::size_t m_hi = m_lo;
  while (m_hi + 1 < s.f.size() - 1 && s.f[m_hi + 1] <= f_max) ++m_hi;
  if (m_hi < m_lo + 4) return s;
  std::vector<double> f, y;
  for (std::size_t m = m_lo; m <= m_hi; ++m) {
    f.push_back(std::log(s.f[m]));
    y.push_back(std::log(std::max(s.power[m], 1e-300)));
  }
  const double nu = s.dof, M = static_cast<double>(f.size());
  // E ln(chi^2_nu / nu) = psi(nu/2) - ln(nu/2)
  const double bias = gsl_sf_psi(0.5 * nu) - std::log(0.5 * nu);
  for (double& v : y) v -= bias;
  const double clip = gsl_cdf_chisq_Qinv(0.01, nu) / nu;  // a bin above this is not floor
  s.threshold = gsl_cdf_chisq_Qinv(opt.false_alarm / M, nu) / nu;
  std::vector<char> use(f.size(), 1);
  FloorFit fit;
  for (int it = 0; it < 20; ++it) {
    fit = fit_floor(f, y, use);
    bool changed = false;
    std::size_t kept = 0;
    for (std::size_t i = 0; i < f.size(); ++i) {
      const bool above = y[i] + bias - (fit.lP0 + shape(f[i], fit.lfb, fit.beta)) > std::log(clip);
      if (static_cast<char>(!above) != use[i]) changed = true;
      use[i] = !above;
      kept += use[i];
    }
    if (!changed || kept < 5) break;
  }
  s.floor_beta = fit.beta;
  s.floor_f_break = std::exp(fit.lfb);
  bool any = false;
  double best_ratio = 0;
  std::size_t best = 0;
  for (std::size_t m = m_lo; m <= m_hi; ++m) {
    s.floor[m] = std::exp(fit.lP0 + shape(std::log(s.f[m]), fit.lfb, fit.beta));
    const double ratio = s.power[m] / s.floor[m];
    if (!(ratio > s.threshold)) continue;
    any = true;
    const bool peak = m > m_lo && m < m_hi && s.power[m] > s.power[m - 1] && s.power[m] > s.power[m + 1];
    if (peak && ratio > best_ratio) {
      best_ratio = ratio;
      best = m;
    }
  }
  if (best == 0) {
    s.reason = any ? LfoReason::edge : LfoReason::not_significant;
    return s;
  }
  const auto lp = [&](std::size_t m) { return std::log(std::max(s.power[m], 1e-300)); };
  const double off = parabola_vertex_offset(lp(best - 1), lp(best), lp(best + 1));
  s.f_peak = (static_cast<double>(best) + off) * s.f[1];
  s.peak_ratio = best_ratio;
  s.reason = LfoReason::found;
  return s;
}

}  // namespace lf::granular::analysis
