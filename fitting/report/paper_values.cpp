#include "fitting/report/paper_values.hpp"

#include <cmath>
#include <limits>

namespace lf::fitting::report {

namespace {
constexpr double kNone = std::numeric_limits<double>::quiet_NaN();

// Sec. sec:ConvectionIntensity: "For the narrow container, this results in critical
// frequencies and widths of transition omega_c = 33.4 +- 0.1, delta omega = 0.22 +- 0.01 for
// EBC and PBC, and omega_c = 32.9 +- 0.1, delta omega = 0.26 +- 0.01 for DBC, with the error
// given by the resolution of the simulations in omega." and "Boundary conditions in the wide
// container become irrelevant, with all cases given by omega_c = 33.0 +- 0.1 and
// delta omega = 0.29 +- 0.02."
// Sec. sec:ConvectionTransient: "a powerlaw tau_v ~ eps^-xi / omega with exponent
// xi ~ 0.59 +- 0.02" (narrow) and, for wide systems, "xi ~ 0.60 +- 0.02".
// Sec. sec:Amplitude: "except for the narrow container with EBC, where the noise term is
// lower, sigma = 6 10^-4 +- 10^-5. In the narrow container with PBC sigma = 9 10^-4 +-
// 2 10^-4, and sigma = 10^-3 +- 2 10^-4 for the wide container with any boundary condition."
// Fig. fig:Amplitude: "fits given by the Swift-Hohenberg model with a stochastic term ...
// with noise level eta = 0.0001" (no error stated).
// Sec. sec:StaticStructure: "lambda_c^* ~ 50 ... Notice that this corresponds to n_c = 2 for
// the narrow container, and n_c = 8 for the wide container." (no error stated). The paper's
// own definition, n_c = 2 l_x / lambda_c (Sec. sec:ConvectionIntensity), with lambda_c^* ~ 50
// gives 2 for l_x = 50 but 16 for l_x = 400: the stated 8 is l_x / lambda_c, the number of
// roll pairs. The table compares with the stated 8 and says so in the row's note.
const std::vector<PaperValue> kValues = {
    {"omega_c", "narrow", "ebc", 33.4, 0.1, "Sec. ConvectionIntensity"},
    {"omega_c", "narrow", "pbc", 33.4, 0.1, "Sec. ConvectionIntensity"},
    {"omega_c", "narrow", "dbc", 32.9, 0.1, "Sec. ConvectionIntensity"},
    {"omega_c", "wide", "", 33.0, 0.1, "Sec. ConvectionIntensity"},
    {"delta_omega", "narrow", "ebc", 0.22, 0.01, "Sec. ConvectionIntensity"},
    {"delta_omega", "narrow", "pbc", 0.22, 0.01, "Sec. ConvectionIntensity"},
    {"delta_omega", "narrow", "dbc", 0.26, 0.01, "Sec. ConvectionIntensity"},
    {"delta_omega", "wide", "", 0.29, 0.02, "Sec. ConvectionIntensity"},
    {"xi", "narrow", "", 0.59, 0.02, "Sec. ConvectionTransient"},
    {"xi", "wide", "", 0.60, 0.02, "Sec. ConvectionTransient"},
    {"sigma", "narrow", "ebc", 6e-4, 1e-5, "Sec. Amplitude"},
    {"sigma", "narrow", "pbc", 9e-4, 2e-4, "Sec. Amplitude"},
    {"sigma", "wide", "", 1e-3, 2e-4, "Sec. Amplitude"},
    {"eta", "narrow", "", 1e-4, kNone, "Fig. Amplitude (caption)"},
    {"eta", "wide", "", 1e-4, kNone, "Fig. Amplitude (caption)"},
    {"lambda_c", "narrow", "", 50.0, kNone, "Sec. StaticStructure"},
    {"lambda_c", "wide", "", 50.0, kNone, "Sec. StaticStructure"},
    {"n_c", "narrow", "", 2.0, kNone, "Sec. StaticStructure"},
    {"n_c", "wide", "", 8.0, kNone, "Sec. StaticStructure"},
};
}  // namespace

const std::vector<PaperValue>& paper_values() { return kValues; }

const PaperValue* paper_value(const std::string& quantity, const std::string& box, const std::string& boundary) {
  const PaperValue* any = nullptr;
  for (const auto& v : kValues) {
    if (v.quantity != quantity || v.box != box) continue;
    if (v.boundary == boundary) return &v;
    if (v.boundary.empty()) any = &v;
  }
  return any;
}

std::string paper_box(double lx) {
  if (lx == 50.0) return "narrow";
  if (lx == 400.0) return "wide";
  return "";
}

}  // namespace lf::fitting::report
