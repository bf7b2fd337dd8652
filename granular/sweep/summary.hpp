#pragma once
// The sweep summary: one row per point, the columns of common/summary_columns.hpp (the one
// registry the fit and the report read through too).
//
// eps = (omega - omega_c) / omega_c with the paper's omega_c: "we define the limits of the
// transition region by looking at the intersection of the initial and final linear
// behaviors with the increasing transient behaviour, the two points defining the width of
// the transition, delta omega, and their average the critical frequency omega_c, which
// coincides within measurement error with the condition <C>_t = A omega"
// (Sec. sec:ConvectionIntensity). Both readings of <C>_t are put through both criteria
// (transition.hpp): C_mean (C of the time-averaged field) and C_t_mean (the time average
// of C(t)). eps takes the two-line omega_c of C_mean, or of C_t_mean where C_mean gives
// none, or the crossing <C>_t = A omega as the last resort; which is recorded as eps_from.
// The transition is found per branch: the points of one boundary and one combination of the
// sweep's axes (sweep_plan.hpp), with that branch's own A in the crossing <C>_t = A omega.
// Without axes a branch is a boundary, as before axes existed.
// Files: summary.csv (header line; '#' comment lines give omega_c per branch; after the
// registry's columns one column per axis, named by its scene key), summary.h5 (one dataset
// per column over the dimension "point", the axes' under /axes/<key>; /transition/<branch>
// attributes), transition.csv (one line per branch and reading).
#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include "granular/sweep/transition.hpp"

namespace lf::granular::sweep {

// rows: result.json objects of run_point (the analysis's scalars plus omega, boundary,
// branch, axes, seed, ...). Fills "eps" in each row and returns {"transitions": {...},
// "rows": [...]}. `amplitude`: A of rows that carry no "amplitude".
// states_by: analysis.states_by of the sweep (state_order_parameter, transition.hpp).
nlohmann::json write_summary(std::vector<nlohmann::json> rows, double amplitude, const std::filesystem::path& out_dir,
                             const std::string& states_by = "boundary");

}  // namespace lf::granular::sweep
