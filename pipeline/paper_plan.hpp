#pragma once
// A paper plan resolved for one profile: every sweep as the sweep runner takes it (the
// profile's durations, seeds and frequencies applied; its points in OUT/sweeps/<name>), every
// Swift-Hohenberg scene (in OUT/continuum/), and the settings the later stages use.
//
// Profiles. The sweep and scene files are the full-length runs. A profile shortens them
// without editing them: quick.duration replaces every point's run.duration, quick.transient
// its observe.transient, quick.seeds caps the seeds, quick.omega_stride keeps every k-th
// frequency (the first and last always, and the n(x,t) figure's report.spacetime_omega). The full profile's keys are 0 by default: the files
// as written. Point seeds do not depend on the profile (granular/sweep/sweep_plan.hpp), so a
// quick point is the first stretch of the same trajectory as its full-length twin.
#include <filesystem>
#include <string>
#include <vector>

#include "common/scene.hpp"
#include "granular/sweep/sweep_plan.hpp"

namespace lf::pipeline {

struct SweepStage {
  std::string name;             // the sweep file's name without .toml
  std::filesystem::path file;   // the sweep file
  granular::sweep::Plan plan;   // profile applied; out_dir = OUT/sweeps/<name>
};

struct ShStage {
  std::string name;  // the scene file's name without .toml
  std::filesystem::path file;
  Scene scene;                 // profile applied
  std::filesystem::path out;   // OUT/continuum/sh_<name>.h5
};

struct PaperPlan {
  std::filesystem::path file;
  std::string profile;  // "quick" or "full"
  Scene scene;          // the plan file, validated
  std::filesystem::path out_dir;
  std::vector<SweepStage> sweeps;
  std::vector<ShStage> sh;
  // the profile's values, resolved against the plan's own sections
  double langevin_time = 0;
  std::int64_t langevin_realisations = 0;
  int bootstrap = 0;
  std::string note;  // what the page says about the profile
  std::filesystem::path continuum_dir() const { return out_dir / "continuum"; }
};

// Throws InputError naming the plan file and the key (a bad key, a sweep or scene file that
// does not exist or does not validate, a transient not below the duration, two sweeps of
// one name). `profile` empty: plan.profile. `out` empty: out/paper/<profile>.
PaperPlan load_paper_plan(const std::filesystem::path& file, const std::string& profile,
                          const std::vector<std::string>& sets, const std::filesystem::path& out);

// Every k-th element of `v`, with the first and the last always kept, and every element equal
// to one of `keep` (k = 1: all of `v`).
std::vector<double> every_kth(const std::vector<double>& v, std::size_t k, const std::vector<double>& keep = {});

}  // namespace lf::pipeline
