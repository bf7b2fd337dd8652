#include "app/commands.hpp"

namespace lf::app {

void register_granular_analyze(CLI::App& granular) { add_not_built(granular, "analyze", "the paper's observables from a run file"); }

}  // namespace lf::app
