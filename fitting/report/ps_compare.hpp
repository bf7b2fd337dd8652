#pragma once
// The P_s section's comparison, on the data gather_report_data collected (ps.histograms,
// ps.mle): for each particle point, the L1 distance of its A_c histogram to the exact P_s at
// its own maximum-likelihood parameters (each model), to the Langevin ensemble run at those
// parameters, and to each Swift-Hohenberg run in units of each one's mean, beside the
// distance sampling noise alone gives (ps_distance.hpp): with every sample independent (a lower
// bound) and with the point's n_eff from the blocking of its mean (an upper bound).
//
// A Langevin file belongs to a point when it records the point's preferred model and its MLE
// in units of the fit's scale s (eps' / s^(2m), D' / s^(2m+2), as scripts/paper_narrow.sh runs
// them; 1e-4 relative): the file's histogram is then read as a = s r. Pairing is by the
// numbers, not by file names.
#include <nlohmann/json.hpp>

namespace lf::fitting::report {

// Adds ps["distances"] (one row per particle histogram) and marks paired Langevin
// histograms with "paired_with" (the particle input) and "scale".
void compare_ps(nlohmann::json& ps);

}  // namespace lf::fitting::report
