#include "granular/analysis/convection_intensity.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace lf::granular::analysis {

ConvectionIntensity convection_intensity(std::span<const double> vz, std::span<const double> count,
                                         std::size_t nz, std::size_t nx, double samples,
                                         double min_occupancy) {
  if (vz.size() != nz * nx || count.size() != nz * nx)
    throw std::invalid_argument("convection_intensity: field sizes do not match the grid");
  ConvectionIntensity r;
  r.C = std::numeric_limits<double>::quiet_NaN();
  const double need = std::max(min_occupancy * samples, 1.0);
  for (std::size_t iz = 0; iz < nz; ++iz) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    int valid = 0;
    for (std::size_t ix = 0; ix < nx; ++ix) {
      const std::size_t i = iz * nx + ix;
      if (count[i] < need) continue;
      lo = std::min(lo, vz[i]);
      hi = std::max(hi, vz[i]);
      ++valid;
    }
    if (valid < 2) continue;
    const double c = 0.5 * (hi - lo);
    if (std::isnan(r.C) || c > r.C) {
      r.C = c;
      r.row = static_cast<std::ptrdiff_t>(iz);
    }
  }
  return r;
}

std::vector<double> convection_series(std::span<const double> vz, std::span<const double> count,
                                      std::span<const double> samples, std::size_t nz, std::size_t nx,
                                      double min_occupancy) {
  const std::size_t per = nz * nx, nw = samples.size();
  if (vz.size() != nw * per || count.size() != nw * per)
    throw std::invalid_argument("convection_series: window field sizes do not match the grid");
  std::vector<double> C(nw);
  for (std::size_t w = 0; w < nw; ++w)
    C[w] = convection_intensity(vz.subspan(w * per, per), count.subspan(w * per, per), nz, nx, samples[w],
                                min_occupancy)
               .C;
  return C;
}

}  // namespace lf::granular::analysis
