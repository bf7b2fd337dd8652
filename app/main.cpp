// leidenfrost: one program, four jobs (particles, continuum, fits, reports).
// Exit status: 0 success, 2 bad usage or bad input, 1 failure at run time.
#include <cstdio>
#include <iostream>
#include <memory>

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "app/commands.hpp"
#include "common/error.hpp"
#include "common/interrupt.hpp"
#include "common/progress.hpp"
#include "common/provenance.hpp"
#include "common/version.hpp"

#ifdef LF_HAVE_MPI
#include <mpi.h>
#endif

namespace lf::app {

void add_common_options(CLI::App* cmd, CommonOptions& o, bool scene) {
  cmd->add_flag("--json", o.json, "print a machine-readable summary on stdout (logs go to stderr)");
  cmd->add_flag("--quiet", o.quiet, "no progress line");
  if (scene) {
    cmd->add_option("--set", o.sets, "override a scene key: section.key=value (repeatable)")
        ->type_name("KEY=VALUE");
    cmd->add_option("--from", o.from, "re-run from the resolved scene stored in an output file")
        ->type_name("OUTPUT.h5");
  }
}

void emit_json(const nlohmann::json& j) { std::cout << j.dump(2) << std::endl; }

}  // namespace lf::app

int main(int argc, char** argv) {
  using namespace lf;
#ifdef LF_HAVE_MPI
  // Only an mpirun launch initialises MPI; a plain run stays a plain process.
  const bool under_mpi = std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE");
  if (under_mpi) MPI_Init(&argc, &argv);
#endif
  auto logger = spdlog::stderr_color_mt("leidenfrost");
  logger->set_pattern("[%H:%M:%S] %^%l%$ %v");
  spdlog::set_default_logger(logger);
  set_command_line(argc, argv);
  install_interrupt_handlers();

  CLI::App app{"leidenfrost: the granular Leidenfrost state and its transition to convection", "leidenfrost"};
  app.require_subcommand(1);
  app.set_version_flag("--version",
                       std::string("leidenfrost ") + kVersion + " (git " + kGitRevision + ")");
  // A callback, not a variable: subcommands run inside parse(), so the level must be set then.
  app.add_flag_callback("-v,--verbose", [] { spdlog::set_level(spdlog::level::debug); },
                        "debug logging on stderr");

  auto* granular = app.add_subcommand("granular", "particle simulations of the vibrated bed");
  granular->require_subcommand(1);
  app::register_granular_run(*granular);
  app::register_granular_sweep(*granular);
  app::register_granular_analyze(*granular);

  auto* continuum = app.add_subcommand("continuum", "continuum models of the transition");
  continuum->require_subcommand(1);
  app::register_continuum_sh(*continuum);
  app::register_continuum_amplitude(*continuum);
  app::register_continuum_ps(*continuum);

  app::register_fit(app);
  app::register_compare(app);
  app::register_paper(app);
  app::register_scenes(app);

  int status = 0;
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    status = app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    status = app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    status = app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    status = 2;
  } catch (const InputError& e) {
    spdlog::error("{}", e.what());
    status = 2;
  } catch (const RunError& e) {
    spdlog::error("{}", e.what());
    status = 1;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    status = 1;
  }
#ifdef LF_HAVE_MPI
  if (under_mpi) MPI_Finalize();
#endif
  return status;
}
