#include "app/commands.hpp"

namespace lf::app {

void register_granular_run(CLI::App& granular) { add_not_built(granular, "run", "run one particle simulation"); }

}  // namespace lf::app
