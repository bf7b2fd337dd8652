#pragma once
// Reading a granular analysis file (RUN.analysis.h5, written by run_analysis.hpp's
// write_analysis): the one place that knows its layout, for the report and the pipeline.
#include <filesystem>
#include <string>
#include <vector>

namespace lf::granular::analysis {

struct AnalysisFile {
  std::filesystem::path file;
  // the analysed run's drive and boundary, from the scene the file stores
  double omega = 0, amplitude = 0;
  std::string boundary;
  std::vector<double> k, S;            // S(k) at the box's harmonics m / l_x
  std::vector<double> k_fine, S_fine;  // S(k) on a continuous k (k_c and S_m are read from it)
  double k_c = 0, S_m = 0;             // NaN where the analysis found none
  // F_v(tau) and its fitted decay time tau_v (NaN where none); empty where the run had no
  // short-time windows
  std::vector<double> tau, F_v;
  double tau_v = 0;
  // the critical amplitude A_c(t) at its sample times t_A (t_A empty where the file has none
  // of A_c's length)
  std::vector<double> t_A, A_c;
  double transient = 0;  // observe.transient of the run (the analysis ignores samples before it)
};

// Throws InputError naming the file and what it lacks when it is not an analysis file.
AnalysisFile read_analysis_file(const std::filesystem::path& file);

}  // namespace lf::granular::analysis
