#pragma once
// The paper's observables from one run file (what `leidenfrost granular analyze RUN.h5`
// prints, and what a sweep puts in its summary): <C>_t in both readings and C*
// (eq. eq:convection_intensity, convection_intensity.hpp), F_v(tau) and tau_v, S(k), k_c and
// S_m, A_c(t) (critical_amplitude.hpp: the paper's, time mean kept, in each reading of
// v_z(x, t); the wall mode 1/l_x; the fluctuation amplitude A_w) with its mean and
// histogram, and the dominant frequency of z_cm(t). Every scalar is named as in the sweep
// summary's registry (common/summary_columns.hpp). Errors by blocks: the run is cut into
// `blocks` equal parts, each statistic is computed per part, error = s_B / sqrt(B); the
// error of a time average of a series comes from Flyvbjerg-Petersen blocking
// (block_average.hpp).
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/histogram.hpp"
#include "granular/analysis/critical_amplitude.hpp"
#include "granular/analysis/low_frequency_oscillation.hpp"
#include "granular/analysis/structure_factor.hpp"
#include "granular/analysis/velocity_correlation.hpp"

namespace lf::granular::analysis {

struct AnalysisOptions {
  double min_occupancy = 0.1;  // bins used by C and F_v: mean particles per sample >= this
  double fit_hi = 0.5, fit_lo = 0.005;  // tau_v fit window on F_v (velocity_correlation.hpp)
  double tail_excess = 0.1, noise_sigmas = 3.0;
  int blocks = 5;              // blocks for the errors of C, tau_v, k_c, S_m
  int hist_bins = 40;          // histogram of A_c(t)
  double k_max = 0.1;          // k_c searched in 0 < k <= k_max (0: all modes)
  // k_c searched from k_min (0: the structure factor's own 1/(4 l_x)). The paper: "Transient
  // modulations of the bed are captured in S(k) by the appearance and steady increase of a
  // narrow peak at k ~ 0.02 ... We define the critical mode k_c by the position of this
  // maximum" (Sec. sec:StaticStructure): k_c is that peak's. Where a slower mode longer than
  // the rolls has more variance (the wide box: the column mass drifting between a convecting
  // and a Leidenfrost region over hundreds of time units), the search from k_min finds the
  // rolls' peak and not the box's longest mode.
  double k_min = 0.0;
  VelocityField velocity_field = VelocityField::ColumnMean;  // which v_z(x, t) A_c reads
  double c_window_periods = 5.0;  // C(t) on short-time fields of this many drive periods
};

struct AnalysisResult {
  nlohmann::json summary;  // the --json object
  // arrays for RUN.analysis.h5
  StructureFactorResult sk;
  VelocityCorrelationResult fv;
  std::vector<double> t_columns, A_w;  // A_w(t) at the column sample times
  std::vector<double> t_A, A_c;        // A_c(t) at its reading's times (columns, or windows)
  Histogram A_hist;
  Spectrum lfo;
  std::vector<double> C_blocks;
  std::vector<double> t_windows, C_t;  // C(t) of the short-time fields
  std::string scene_text;
  std::uint64_t seed = 0;
};

// Throws InputError when the file is not a granular run or lacks the observers' groups.
AnalysisResult analyze_run(const std::filesystem::path& run_file, const AnalysisOptions& opt = {});
// RUN.analysis.h5 (atomic: *.partial + rename): datasets with dimension scales, and every
// scalar of the summary as a root attribute.
void write_analysis(const AnalysisResult& r, const std::filesystem::path& out);
// RUN.h5 -> RUN.analysis.h5
std::filesystem::path analysis_path_for(const std::filesystem::path& run_file);

}  // namespace lf::granular::analysis
