// `leidenfrost granular run SCENE --out DIR [--duration T] [--json]`
// `leidenfrost granular run --resume DIR/RUN.h5 [--duration T]`
// A thin layer over granular/runner.hpp.
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "app/commands.hpp"
#include "common/error.hpp"
#include "common/interrupt.hpp"
#include "common/progress.hpp"
#include "common/provenance.hpp"
#include "granular/runner.hpp"
#include "granular/scene_schema.hpp"

namespace lf::app {

namespace {

struct GranularRunOptions {
  CommonOptions common;
  std::string scene_file;
  std::string out_dir;
  std::string resume;
  std::string checkpoint = "latest";
  std::optional<double> duration;
  std::optional<std::uint64_t> seed;
  bool check = false;
};

void run(const GranularRunOptions& o) {
  granular::RunOptions ro;
  ro.tuning = engine_tuning_from_environment();
  ro.quiet = o.common.quiet;
  ro.check = o.check;
  ro.duration = o.duration;
  if (o.duration && (!(*o.duration >= 0) || !std::isfinite(*o.duration)))
    throw InputError(fmt::format("--duration: must be a finite time >= 0 (is {})", *o.duration));
  granular::RunResult res;
  if (!o.resume.empty()) {
    if (!o.scene_file.empty() || !o.common.from.empty())
      throw InputError("--resume continues a stored run: give no scene file and no --from");
    const std::filesystem::path file(o.resume);
    if (std::error_code ec; !std::filesystem::exists(file, ec)) throw InputError(fmt::format("--resume: no file '{}'", o.resume));
    ro.out_dir = o.out_dir.empty() ? file.parent_path() : std::filesystem::path(o.out_dir);
    if (ro.out_dir.empty()) ro.out_dir = ".";
    ro.file_name = o.out_dir.empty() ? file.filename().string() : "RUN.h5";
    std::vector<std::string> sets = o.common.sets;
    if (o.seed) throw InputError("--resume: the seed is fixed by the stored run");
    ro.checkpoint = o.checkpoint;
    res = granular::resume_run(file, ro, sets);
  } else {
    if (o.out_dir.empty()) throw InputError("granular run: --out DIR is required");
    std::vector<std::string> sets = o.common.sets;
    if (o.seed) sets.push_back(fmt::format("run.seed={}", *o.seed));
    // No scene file: the built-in default scene (the paper's narrow box, EBC, omega = 33).
    CommonOptions with_seed = o.common;
    with_seed.sets = sets;
    const Scene scene = load_scene(granular::granular_schema(), o.scene_file, with_seed);
    ro.out_dir = o.out_dir;
    res = granular::run_scene(scene, ro);
  }
  if (res.interrupted)
    throw RunError(fmt::format(
        "interrupted (signal {}) at t = {}; the checkpoint is in {}; continue with "
        "`leidenfrost granular run --resume {}`",
        interrupt_signal(), res.summary["t_end"].get<double>(), res.run_file.string(),
        res.run_file.string()));
  spdlog::info("granular run: {} spheres to t = {}: {} events in {:.3g} s ({:.3g} events/s), {}",
               res.summary["n_particles"].get<std::size_t>(), res.summary["t_end"].get<double>(),
               res.summary["events"]["total"].get<std::uint64_t>(),
               res.summary["wall_seconds"].get<double>(),
               res.summary["events_per_second"].get<double>(), res.run_file.string());
  if (o.common.json) emit_json(res.summary);
}

}  // namespace

void register_granular_run(CLI::App& granular) {
  auto opts = std::make_shared<GranularRunOptions>();
  auto* cmd = granular.add_subcommand("run", "run one particle simulation (event-driven hard spheres)");
  cmd->add_option("scene", opts->scene_file, "scene file (TOML), e.g. configs/granular/narrow_ebc.toml")
      ->type_name("SCENE.toml");
  cmd->add_option("--out", opts->out_dir, "output directory: writes DIR/RUN.h5")->type_name("DIR");
  cmd->add_option("--duration", opts->duration, "end time of the run (overrides run.duration)")
      ->type_name("T");
  cmd->add_option("--resume", opts->resume, "continue the run stored in RUN.h5 (a checkpoint)")
      ->type_name("RUN.h5");
  cmd->add_option("--checkpoint", opts->checkpoint,
                  "with --resume: latest (default) or previous, the checkpoint before it (when the "
                  "latest is damaged)")
      ->type_name("WHICH");
  cmd->add_option("--seed", opts->seed, "seed (overrides run.seed)");
  cmd->add_flag("--check", opts->check,
                "checking mode: overlaps, tunnelling and the energy balance verified (slower)");
  add_common_options(cmd, opts->common, true);
  cmd->callback([opts] {
    set_global_quiet(opts->common.quiet);
    run(*opts);
  });
}

}  // namespace lf::app
