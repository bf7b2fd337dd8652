#pragma once
// The subcommands of `leidenfrost`. Each lives in its own file and registers itself on
// its parent here; a subcommand is a thin layer over a library that the tests use directly.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "common/scene.hpp"
#include "granular/engine_tuning.hpp"

namespace lf::app {

// Options every working subcommand takes.
struct CommonOptions {
  bool json = false;                  // machine-readable summary on stdout
  bool quiet = false;                 // no progress line
  std::vector<std::string> sets;      // --set section.key=value
  std::optional<std::uint64_t> seed;  // --seed (else the scene's run.seed, if any)
  std::string from;                   // --from OUTPUT.h5: re-run from a file's resolved scene
};

// The scene a subcommand runs: --from OUTPUT.h5 (the resolved scene stored in an output), else
// the scene file, else the built-in defaults; then --set. Throws InputError (exit 2).
lf::Scene load_scene(const lf::SceneSchema& schema, const std::string& file, const CommonOptions& o);

// --json, --quiet; with scene=true also --set and --from.
void add_common_options(CLI::App* cmd, CommonOptions& o, bool scene = true);
// Print a JSON summary on stdout (one object, pretty, newline-terminated).
void emit_json(const nlohmann::json& j);

// The engine's tuning from LF_PREGATHER and LF_PAIR_SCAN (app/engine_tuning.cpp): the only
// place the environment reaches the engine. Throws InputError for a value it does not know.
granular::EngineTuning engine_tuning_from_environment();

void register_granular_run(CLI::App& granular);
void register_granular_sweep(CLI::App& granular);
void register_granular_analyze(CLI::App& granular);
void register_continuum_sh(CLI::App& continuum);
void register_continuum_amplitude(CLI::App& continuum);
void register_continuum_ps(CLI::App& continuum);
void register_fit(CLI::App& app);
void register_compare(CLI::App& app);
void register_paper(CLI::App& app);
void register_scenes(CLI::App& app);

}  // namespace lf::app
