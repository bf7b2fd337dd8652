#pragma once
// `leidenfrost paper PLAN.toml`: regenerate the paper from leidenfrost's own runs.
//
//   1. every sweep of the plan (granular/sweep: workers, MPI ranks, resume, summary);
//   2. from each sweep's summary, the points the figures show, chosen by eps (the nearest
//      finished point of each branch to each of the plan's report.*_eps);
//   3. the continuum runs: each Swift-Hohenberg scene, and a Langevin ensemble of the
//      amplitude equation at each P_s point's maximum-likelihood parameters;
//   4. the comparison report (fitting/report, the one `compare` builds) fed with all of it,
//      with the cost: estimated before the work, spent after it.
//
// Started again it redoes nothing finished: sweep points with result.json and continuum
// outputs that exist are kept (each is written whole or not at all). Under MPI (rank, ranks,
// barrier given) sweep points go to ranks as `granular sweep` spreads them, continuum runs
// round-robin; rank 0 writes the summaries and the report, so the files are those of one
// process. Nothing here knows of MPI: the caller passes the barrier.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "granular/engine_tuning.hpp"
#include "pipeline/paper_plan.hpp"

namespace lf::pipeline {

struct PipelineOptions {
  bool run = false;      // run the sweeps' unfinished points (without: refuse a sweep that has any)
  bool partial = false;  // without --run: report on the finished points of a sweep that has some
  int workers = 0;       // points at once on this rank (0: the plan's plan.workers, else every core)
  int rank = 0, ranks = 1;
  std::function<void()> barrier;
  bool quiet = true;
  granular::EngineTuning tuning;
};

struct PipelineOutcome {
  nlohmann::json summary;  // rank 0: what ran, what was chosen, the cost, the report's files
};

// Throws InputError when a sweep is unfinished and neither run nor partial is set (naming
// the sweep, its file and how many points are missing), RunError when interrupted (the
// finished work is kept; the same command resumes).
PipelineOutcome run_paper(const PaperPlan& plan, const PipelineOptions& opt);

// The point of `rows` (a sweep summary's eps and name columns, `names`) nearest to each eps
// of `targets`, within each branch, each point once: indices into the rows.
std::vector<std::size_t> nearest_by_eps(const std::vector<double>& eps, const std::vector<std::string>& branch,
                                        const std::vector<double>& targets);

}  // namespace lf::pipeline
