#pragma once
// The paper plan (configs/paper/*.toml): which sweeps and continuum runs regenerate the
// paper's figures, what the report takes from them, and the two profiles that say how long
// each run lasts. Validated like every scene kind (common/scene.hpp); docs/scenes.md lists
// its keys.
//
//   [plan]
//   title  = "..."
//   sweeps = ["../sweeps/paper_narrow_ebc.toml", ...]   # relative to the plan file
//   sh     = ["../continuum/sh_single_mode.toml", ...]  # Swift-Hohenberg scenes, run once each
//   [report]   which points the figures show, by eps (the nearest finished point of each branch)
//   [langevin] the ensembles run at each P_s point's maximum-likelihood parameters
//   [cost]     the engine's measured rates, for the estimate before any work
//   [quick], [full]  the profiles: every key 0 means "as the sweep or scene file says"
#include "common/scene.hpp"

namespace lf::pipeline {

const SceneSchema& paper_plan_schema();

}  // namespace lf::pipeline
