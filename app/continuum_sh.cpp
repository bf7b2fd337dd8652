#include "app/commands.hpp"

namespace lf::app {

void register_continuum_sh(CLI::App& continuum) { add_not_built(continuum, "sh", "stochastic Swift-Hohenberg solver"); }

}  // namespace lf::app
