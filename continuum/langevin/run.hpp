#pragma once
// One `continuum amplitude` run from a scene: the ensemble resolved and run (with progress and
// interruption), summarised against the exact stationary P_s, and written to an HDF5 file.
// The subcommand is a thin layer over this, and a pipeline calls the same code.
#include <filesystem>

#include <nlohmann/json.hpp>

#include "common/scene.hpp"
#include "continuum/langevin/ensemble.hpp"
#include "continuum/langevin/reference.hpp"

namespace lf::langevin {

struct RunOutcome {
  EnsembleResult result;
  nlohmann::json summary;  // as written to /summary and as the root group's attributes
};

// Runs the scene (continuum/langevin/scene_schema.hpp) and writes `out` (as out.partial until
// complete). Throws InputError for a bad scene, RunError when interrupted (nothing written).
// Diverged realisations are not an error here: they are counted in the summary
// ("diverged_realisations") and excluded from every statistic; the caller decides.
RunOutcome run_scene(const Scene& scene, const std::filesystem::path& out, bool quiet);

// The summary of a finished ensemble (moments, mode, L1 distance to P_s and its noise floor,
// autocorrelation time, cost, divergence); `out` is recorded in it.
nlohmann::json summarise(const EnsembleResult& r, const RadialReference& ref, const std::filesystem::path& out);

// The HDF5 file: the |a| and arg(a) histograms beside the exact P_s, the ensemble traces, the
// summary, provenance and the resolved scene.
void write_output(const std::filesystem::path& out, const Scene& scene, const EnsembleResult& r,
                  const nlohmann::json& summary, const RadialReference& ref);

}  // namespace lf::langevin
