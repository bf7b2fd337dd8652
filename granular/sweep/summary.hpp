#pragma once
// The sweep summary table, one row per point, columns (exactly, in this order):
//   omega, eps, boundary, seed, C_mean, C_err, C_star, C_star_err, tau_v, tau_v_err,
//   k_c, k_c_err, S_m, S_m_err, A_c_mean, A_c_err, wall_seconds, events
// eps = (omega - omega_c) / omega_c with omega_c of the point's boundary: the interpolated
// crossing of <C>(omega) = A omega (<C> averaged over seeds; transition.hpp), or, where
// <C> never crosses A omega, the two-line omega_c (omega_1 + omega_2) / 2; which one is
// recorded as eps_from ("crossing", "two-line" or "none").
// Files: summary.csv (header line; '#' comment lines give omega_c per boundary),
// summary.h5 (one dataset per column over the dimension "point"; "boundary" as integer
// codes 0 pbc, 1 ebc, 2 dbc with the attribute "codes"; /transition/<boundary> attributes),
// transition.csv (boundary, A, omega_c, omega_1, omega_2, delta_omega, omega_c_lines,
// omega_c_eps, eps_from).
#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include "granular/sweep/transition.hpp"

namespace lf::granular::sweep {

// rows: result.json objects of run_point (omega, boundary, seed, C_mean, ...).
// Fills "eps" in each row and returns {"transitions": {...}, "rows": [...]}.
nlohmann::json write_summary(std::vector<nlohmann::json> rows, double amplitude, const std::filesystem::path& out_dir);

extern const std::vector<std::string> kSummaryColumns;

}  // namespace lf::granular::sweep
