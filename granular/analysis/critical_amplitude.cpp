#include "granular/analysis/critical_amplitude.hpp"

#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>

namespace lf::granular::analysis {

std::vector<double> mode_amplitude(std::span<const double> field, std::size_t nx, double dx, std::size_t t0,
                                   std::size_t t1, double k, double omega, TimeMean time_mean) {
  if (t1 * nx > field.size() || t0 >= t1 || nx == 0 || !(omega > 0) || !std::isfinite(k))
    throw std::invalid_argument("mode_amplitude: bad range, k or omega");
  std::vector<double> mean(nx, 0.0);
  if (time_mean == TimeMean::Subtract) {
    for (std::size_t t = t0; t < t1; ++t)
      for (std::size_t j = 0; j < nx; ++j) mean[j] += field[t * nx + j];
    for (double& m : mean) m /= static_cast<double>(t1 - t0);
  }
  std::vector<std::complex<double>> e(nx);  // the mode's phase factors, once
  for (std::size_t j = 0; j < nx; ++j)
    e[j] = std::polar(1.0, -2.0 * std::numbers::pi * k * (static_cast<double>(j) + 0.5) * dx);
  std::vector<double> A;
  A.reserve(t1 - t0);
  const double scale = std::sqrt(3.0) / (static_cast<double>(nx) * omega);
  for (std::size_t t = t0; t < t1; ++t) {
    std::complex<double> s(0.0, 0.0);
    for (std::size_t j = 0; j < nx; ++j) s += (field[t * nx + j] - mean[j]) * e[j];
    A.push_back(scale * std::abs(s));
  }
  return A;
}

VelocityField velocity_field_from_name(const std::string& name) {
  if (name == "column_mean") return VelocityField::ColumnMean;
  if (name == "flux") return VelocityField::Flux;
  if (name == "height") return VelocityField::Height;
  throw std::invalid_argument("'" + name + "' is not a v_z(x, t) reading (allowed: column_mean, flux, height)");
}

std::string name_of(VelocityField f) {
  switch (f) {
    case VelocityField::ColumnMean: return "column_mean";
    case VelocityField::Flux: return "flux";
    case VelocityField::Height: return "height";
  }
  return "?";
}

std::vector<double> column_flux(std::span<const double> n, std::span<const double> vz, std::size_t nx,
                                double n_particles) {
  if (n.size() != vz.size() || nx == 0 || !(n_particles > 0))
    throw std::invalid_argument("column_flux: sizes or particle number");
  std::vector<double> f(n.size());
  const double per_column = n_particles / static_cast<double>(nx);
  for (std::size_t i = 0; i < n.size(); ++i) f[i] = n[i] * vz[i] / per_column;
  return f;
}

}  // namespace lf::granular::analysis
