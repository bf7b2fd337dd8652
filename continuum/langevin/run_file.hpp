#pragma once
// Reading a `continuum amplitude` output (written by run.hpp's write_output): the one place
// that knows its layout, for the report and the pipeline.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace lf::langevin {

struct RunFile {
  std::filesystem::path file;
  std::string model;  // "cubic" or "quintic"
  double eps = 0, D = 0;
  std::vector<double> edges;          // |a| histogram bin edges
  std::vector<double> density;        // sampled density per bin (survivors, after burn-in)
  std::vector<double> exact_density;  // the exact P_s averaged over each bin
  double wall_seconds = 0;
  double realisation_steps = 0;  // realisations x steps of each: the ensemble's work
  nlohmann::json summary;        // the run's whole summary (summarise())
};

// Throws InputError naming the file and what it lacks when it is not such an output.
RunFile read_run_file(const std::filesystem::path& file);

}  // namespace lf::langevin
