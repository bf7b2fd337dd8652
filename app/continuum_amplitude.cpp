#include "app/commands.hpp"

namespace lf::app {

void register_continuum_amplitude(CLI::App& continuum) { add_not_built(continuum, "amplitude", "Langevin amplitude-equation ensembles"); }

}  // namespace lf::app
