#pragma once
// One `continuum sh` run from a scene: build the solver, step, collect w(x,t) at a
// stride and a(t) = sqrt(3) w^(k_c, t) (paper eq. solution: w = (a/sqrt3) e^{i k_c x} + c.c.),
// histogram |a|, and write the HDF5 file. The subcommand is a thin layer over this.
#include <cstdint>
#include <filesystem>
#include <string>

#include "common/scene.hpp"

namespace lf::sh {

struct RunSummary {
  std::string scheme;
  double dt = 0;
  std::uint64_t steps = 0;
  double wall_seconds = 0, steps_per_second = 0;
  std::size_t samples = 0;  // |a| samples after burn-in
  double a_abs_mean = 0, a_abs_std = 0, a_abs_mode = 0;
  std::size_t mode_index = 0;  // grid mode used for k_c
  double k_grid = 0;           // its wavenumber
  double eta = 0;              // 3 eta' / (2L): noise of the amplitude equation
  double stable_dt = 0;        // the scheme's linear stability limit (inf if none)
  std::string output;
};

RunSummary run_scene(const lf::Scene& scene, const std::filesystem::path& out, std::uint64_t seed,
                     bool quiet);

}  // namespace lf::sh
