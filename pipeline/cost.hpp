#pragma once
// What a paper plan costs: the estimate before any work, and what was spent.
//
// Estimate. A point's events are N x duration x e, N its spheres and e the engine's events
// per sphere per time unit; its CPU time is events / r, r the engine's events per second on
// one core. Both rates are measured: from the sweep's own finished points where it has any
// (the median over them: each result.json records events, t_end and wall_seconds), else from
// the plan's [cost] section (whose values the plan file says where they were measured).
// Finished points cost nothing. Wall time for W workers: the larger of CPU / W and the
// longest chain (a continuation chain runs its points one after the other).
#include <filesystem>

#include <nlohmann/json.hpp>

#include "pipeline/paper_plan.hpp"

namespace lf::pipeline {

// {"sweeps": [{name, points, finished, remaining, spheres, events, cpu_hours, rates_from,
//   events_per_sphere_time, events_per_second, output_gb}], "events", "cpu_hours",
//   "wall_hours", "workers", "langevin_steps", "sh_steps"}
nlohmann::json estimate_cost(const PaperPlan& plan, int workers);

// What the finished points and continuum runs recorded: events, simulated time and summed
// wall seconds per sweep, and each continuum run's wall seconds.
nlohmann::json spent_cost(const PaperPlan& plan);

}  // namespace lf::pipeline
