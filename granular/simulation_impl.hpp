#pragma once
// Internals of Simulation shared by its source files (not a public header):
//   simulation.cpp   configuration, prediction, the loop and the public face
//   collisions.cpp   the event handlers (pair, floor, wall, cell crossing)
//   pair_prediction.cpp, checking.cpp, init.cpp, checkpoint.cpp
#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "common/rng.hpp"
#include "common/scene.hpp"
#include "granular/boundary.hpp"
#include "granular/box.hpp"
#include "granular/cells.hpp"
#include "granular/drive.hpp"
#include "granular/engine_tuning.hpp"
#include "granular/event_queue.hpp"
#include "granular/events.hpp"
#include "granular/observer.hpp"
#include "granular/pair_test.hpp"
#include "granular/prefetcher.hpp"
#include "granular/simulation.hpp"
#include "granular/state.hpp"

namespace lf::granular {

// What the run is: fixed from the scene (Simulation::Impl::configure) for its whole length.
struct EngineConfig {
  Box box;  // the description observers get
  DriveParams drive_params;
  std::unique_ptr<Drive> drive;
  // per axis x, y, z: the boundary objects, and their wraps for the pair kernels
  std::array<std::unique_ptr<Boundary>, 3> boundary;
  std::array<Wrap, 3> wrap;
  std::array<int, 3> wall_axes{};  // the axes whose boundary has walls, in order
  int n_wall_axes = 0;
  double g = 1, r_pair = 0.9, r_floor = 0.9, t_c = 1e-5;
  std::int64_t collapse_limit = 100000;
  EngineTuning tuning;
  ScanLevel scan = ScanLevel::Scalar;  // tuning.scan resolved against the CPU
};

// When the loop stops for something else than an event: the observers' samples (each at
// the multiples of its interval) and the checking mode's full checks.
struct SampleClock {
  struct Sampler {
    Observer* obs;
    double dt;
    std::int64_t k;  // next sample at k * dt
  };
  std::vector<Sampler> samplers;
  double next_sample = std::numeric_limits<double>::infinity();
  bool checking = false;
  double check_interval = 1.0;
  std::int64_t check_k = 1;
  double next_check = std::numeric_limits<double>::infinity();

  void start(double t);        // the first sample and check after t
  void refresh_next_sample();  // after samplers' k changed
  void set_checking(bool on, double interval, bool started, double t);
  double next() const { return std::min(next_sample, next_check); }
};

struct Simulation::Impl {
  Impl(const Scene& sc, const EngineTuning& tuning) : scene(sc) { cfg.tuning = tuning; }

  Scene scene;
  EngineConfig cfg;
  std::uint64_t seed = 0;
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

  // ---- observers ----
  std::vector<Observer*> observers;
  std::vector<Observer*> event_observers;
  SampleClock clock;
  bool started = false;
  bool resumed = false;
  double t_start = 0;
  double t_end_info = 0;
  std::vector<double> sx, sy, sz, svx, svy, svz;  // synchronised copy for samples

  Prefetcher prefetch;  // early loads (on where the data exceed the L2 cache)

  // ---- engine (simulation.cpp) ----
  void configure();                  // cfg and the grid's x, y geometry from the scene
  void initial_state();              // init.cpp
  void schedule_all();               // predictions for every sphere, calendar built
  // full: search the floor contact now (a recheck), not only bound it by the band entry
  void predict_local(std::int32_t i, bool full = false);
  // earliest pair contact in the 27 cells around i (in the cell with coordinates ci) before
  // `cut` (pair_prediction.cpp)
  void scan_pairs(std::int32_t i, const std::array<int, 3>& ci, double tn, double cut,
                  double& best_t, std::int32_t& best_j);
  // earliest event of sphere i (local, cell crossing or pair), recorded in ev[i]; its time
  double predict(std::int32_t i, double tn);
  void reschedule(std::int32_t i, double tn) { queue.update(i, predict(i, tn)); }
  void process(std::int32_t i, double te);
  // ---- event handlers (collisions.cpp) ----
  void collide_pair(std::int32_t i, std::int32_t j, double te);
  void collide_floor(std::int32_t i, double te);
  void collide_wall(std::int32_t i, int axis, double te);
  void cross_cell(std::int32_t i, double te);
  double restitution(std::int32_t i, std::int32_t j, double te, double r) const;
  // ---- sampling ----
  Sample synchronise(double at);
  void start();
  void deliver_samples();
  // checking (checking.cpp)
  void check_sphere(std::int32_t i, double at) const;
  void check_all(double at) const;
};

// The wall event of an axis.
inline constexpr EventKind wall_event(int axis) {
  return axis == 0 ? EventKind::WallX : axis == 1 ? EventKind::WallY : EventKind::WallZ;
}

}  // namespace lf::granular
