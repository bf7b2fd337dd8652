#include "app/commands.hpp"

namespace lf::app {

void register_granular_sweep(CLI::App& granular) { add_not_built(granular, "sweep", "run a sweep of scenes (omega x boundaries x seeds)"); }

}  // namespace lf::app
