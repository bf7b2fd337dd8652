#pragma once
// Internals of Simulation shared by its source files (not a public header).
#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "common/rng.hpp"
#include "common/scene.hpp"
#include "granular/box.hpp"
#include "granular/cells.hpp"
#include "granular/drive.hpp"
#include "granular/event_queue.hpp"
#include "granular/events.hpp"
#include "granular/observer.hpp"
#include "granular/simulation.hpp"
#include "granular/state.hpp"

namespace lf::granular {

struct Simulation::Impl {
  explicit Impl(const Scene& sc) : scene(sc) {}

  // ---- configuration (from the scene) ----
  Scene scene;
  Box box;
  DriveParams drive_params;
  std::unique_ptr<Drive> drive;
  double g = 1, r_pair = 0.9, r_floor = 0.9, r_wall = 0.9, t_c = 1e-5;
  std::uint64_t seed = 0;
  std::int64_t collapse_limit = 100000;
  Rng rng;

  // ---- dynamic state ----
  State s;
  CellGrid grid;
  EventQueue queue;
  std::vector<Pending> ev;  // per sphere: scheduled and cached events, TC clock
  double t = 0;
  EventCounts counts;
  double e_initial = 0, floor_work = 0, dissipated = 0;
  double last_event_t = -std::numeric_limits<double>::infinity();
  std::int64_t same_time_run = 0;

  // ---- observers and auxiliary times ----
  struct Sampler {
    Observer* obs;
    double dt;
    std::int64_t k;  // next sample at k * dt
  };
  std::vector<Observer*> observers;
  std::vector<Sampler> samplers;
  std::vector<Observer*> event_observers;
  bool started = false;
  bool resumed = false;
  double t_start = 0;
  double t_end_info = 0;
  double next_sample = std::numeric_limits<double>::infinity();
  bool checking = false;
  double check_interval = 1.0;
  std::int64_t check_k = 1;
  double next_check = std::numeric_limits<double>::infinity();
  std::vector<double> sx, sy, sz, svx, svy, svz;  // synchronised copy for samples

  // ---- engine (simulation.cpp) ----
  void configure();                  // box, drive, grid geometry from the scene
  void initial_state();              // init.cpp
  void schedule_all();               // predictions for every sphere, calendar built
  // full: search the floor contact now (a recheck), not only bound it by the band entry
  void predict_local(std::int32_t i, bool full = false);
  // earliest pair contact in the 27 cells around i (in the cell with coordinates ci) before
  // `cut` (pair_prediction.cpp)
  void scan_pairs(std::int32_t i, const std::array<int, 3>& ci, double tn, double cut,
                  double& best_t, std::int32_t& best_j);
  // Where the engine's data exceed a core's L2 cache (pregather_on), an event starts at
  // once the loads that would otherwise each wait for memory in turn: its spheres'
  // calendar nodes and bookkeeping, the records and bookkeeping of the spheres of the next
  // few events, and its candidates, gathered from the cells with their records requested
  // (i's at the event's start, the partner's when it is known). The records then arrive
  // during the collision and the other scan, not each within its own scan; the scan of a
  // sphere gathered so takes its list from here. A list holds within one event only.
  static constexpr int kPregather = 256;  // at most so many candidates, else gathered again
  struct Gathered {
    std::vector<std::int32_t> cand = std::vector<std::int32_t>(kPregather + 8);
    std::int32_t sphere = -1;  // whose candidates cand holds, -1
    int n = 0;
  };
  std::array<Gathered, 2> pre;
  void pregather(Gathered& slot, std::int32_t j);
  void fetch_soon(std::int32_t i);  // the calendar's next entries (simulation.cpp)
  bool pregather_on = false;  // set when a run starts (simulation.cpp: pregather_pays)
  // earliest event of sphere i (local, cell crossing or pair), recorded in ev[i]; its time
  double predict(std::int32_t i, double tn);
  void reschedule(std::int32_t i, double tn) { queue.update(i, predict(i, tn)); }
  void process(std::int32_t i, double te);
  void collide_pair(std::int32_t i, std::int32_t j, double te);
  void collide_floor(std::int32_t i, double te);
  void collide_wall(std::int32_t i, int dim, double te);
  void cross_cell(std::int32_t i, double te);
  double restitution(std::int32_t i, std::int32_t j, double te, double r) const;
  Sample synchronise(double at);
  void start();
  void deliver_samples();
  void refresh_next_sample();
  // checking (checking.cpp)
  void check_sphere(std::int32_t i, double at) const;
  void check_all(double at) const;
};

}  // namespace lf::granular
