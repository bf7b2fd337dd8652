#pragma once
// The report file (configs/reports/*.toml) read by `leidenfrost compare`: which inputs to
// compare, how to fit them, and the paper's values to show beside the fits.
// Relative input paths are taken from the current directory (run from the repository
// root, as the configs assume).
#include "common/scene.hpp"

namespace lf::fitting::report {

const SceneSchema& report_schema();

}  // namespace lf::fitting::report
