#pragma once
// Reading a `continuum sh` output (written by run.cpp): the one place that knows its layout,
// for the report and the pipeline.
#include <cstdint>
#include <filesystem>
#include <vector>

namespace lf::sh {

struct RunFile {
  std::filesystem::path file;
  double eps = 0;  // model.eps of the stored scene: eps of the amplitude equation
  double eta = 0;  // 3 eta' / (2L): the amplitude equation's noise (attribute eta_amplitude)
  std::vector<double> edges;    // |a| histogram bin edges (after run.burn_in)
  std::vector<double> density;  // |a| density per bin
  std::vector<double> a_re, a_im, t_a;  // a(t) = sqrt(3) w^(k_c, t)
  double burn_in = 0;                   // run.burn_in of the stored scene
  double wall_seconds = 0;
  std::uint64_t steps = 0;
};

// Throws InputError naming the file and what it lacks when it is not such an output.
RunFile read_run_file(const std::filesystem::path& file);

}  // namespace lf::sh
