#include "app/commands.hpp"

namespace lf::app {

void register_compare(CLI::App& app) { add_not_built(app, "compare", "the comparison report"); }

}  // namespace lf::app
