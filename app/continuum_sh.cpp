// `leidenfrost continuum sh SCENE.toml [--set k=v] --out FILE.h5 [--json]`: the stochastic
// Swift-Hohenberg solver (continuum/sh). Thin layer: scene -> run_scene -> JSON summary.
#include <cmath>
#include <filesystem>

#include <spdlog/spdlog.h>

#include "app/commands.hpp"
#include "common/error.hpp"
#include "common/progress.hpp"
#include "common/provenance.hpp"
#include "common/scene.hpp"
#include "continuum/sh/run.hpp"
#include "continuum/sh/scene_schema.hpp"

namespace lf::app {

namespace {
struct ShArgs {
  CommonOptions common;
  std::string scene;
  std::string out = "sh.h5";
};

nlohmann::json finite_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }
}  // namespace

void register_continuum_sh(CLI::App& continuum) {
  auto args = std::make_shared<ShArgs>();
  auto* cmd = continuum.add_subcommand(
      "sh", "stochastic Swift-Hohenberg solver (pseudo-spectral; ETD1, ETDRK4, IMEX Euler, RK4)");
  cmd->add_option("scene", args->scene, "scene file (TOML); keys: docs/swift-hohenberg.md")
      ->type_name("SCENE.toml");
  cmd->add_option("--out,-o", args->out, "output HDF5 file")->type_name("FILE.h5");
  cmd->add_option("--seed", args->common.seed, "seed (overrides run.seed)");
  add_common_options(cmd, args->common, true);
  cmd->callback([args] {
    const auto& schema = sh::scene_schema();
    auto sets = args->common.sets;
    if (args->common.seed) sets.push_back("run.seed=" + std::to_string(*args->common.seed));
    Scene sc = [&] {
      if (!args->common.from.empty()) {
        if (!args->scene.empty())
          throw InputError("continuum sh: give either a scene file or --from, not both");
        return Scene::parse(schema, read_scene_text(args->common.from), args->common.from, sets);
      }
      if (args->scene.empty()) return Scene::defaults(schema, sets);
      return Scene::load(schema, args->scene, sets);
    }();
    if (args->out.empty()) throw InputError("continuum sh: --out must name a file");
    set_global_quiet(args->common.quiet || global_quiet());
    const auto seed = static_cast<std::uint64_t>(sc.integer("run.seed"));
    spdlog::info("continuum sh: scheme {}, dt {}, N {}, L {}, time {} -> {}", sc.str("run.scheme"),
                 sc.real("run.dt"), sc.integer("grid.N"), sc.real("grid.L"), sc.real("run.time"),
                 args->out);
    const sh::RunSummary s = sh::run_scene(sc, args->out, seed, args->common.quiet);
    spdlog::info("continuum sh: {} steps in {:.3g} s ({:.3g} steps/s); <|a|> = {:.6g}", s.steps,
                 s.wall_seconds, s.steps_per_second, s.a_abs_mean);
    if (args->common.json) {
      emit_json({{"scheme", s.scheme},
                 {"dt", s.dt},
                 {"steps", s.steps},
                 {"wall_seconds", s.wall_seconds},
                 {"steps_per_second", s.steps_per_second},
                 {"a_abs_mean", s.a_abs_mean},
                 {"a_abs_std", s.a_abs_std},
                 {"a_abs_mode", s.a_abs_mode},
                 {"samples", s.samples},
                 {"k_c_grid", s.k_grid},
                 {"mode_index", s.mode_index},
                 {"eta_amplitude", s.eta},
                 {"stable_dt", finite_or_null(s.stable_dt)},
                 {"seed", seed},
                 {"output", s.output}});
    }
  });
}

}  // namespace lf::app
