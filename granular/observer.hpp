#pragma once
// Observers: what is measured during a run, attached to a Simulation without touching the
// event loop. The engine calls, in this order:
//
//   on_start(info, s0)            once, before the first event (s0: the state at the start)
//   on_sample(s)                  every sample_interval() time units, at t_k = k * dt
//                                 (absolute simulation time, k = 1, 2, ...; a resumed run
//                                 continues the same grid), with the whole state
//                                 synchronised to t_k; events at times <= t_k come first
//   on_event(e, state)            after each event, only if wants_events() (costly: use
//                                 for diagnostics, not for fields)
//   on_finish(s)                  once, at the end of the run (s: the state at the end)
//   write(out, group)             results into RUN.h5 under `group` (= "/" + name())
//   flush(out, group)             at each checkpoint and at the end: write() into the run
//                                 file, which stays open; series observers append only
//                                 the rows measured since the last flush and then forget
//                                 them, so memory does not grow with the run's length
//   save(out, group) / restore()  the observer's own accumulators into / out of a
//                                 checkpoint, so that a resumed run gives the same output
//
// A Sample is a synchronised COPY: observing never changes the trajectory (the same seed
// gives the same trajectory with or without observers). Its spans are valid only during
// the call. Units: d = m = g = 1, time sqrt(d/g).
#include <cstdint>
#include <span>
#include <string>

#include "granular/box.hpp"
#include "granular/events.hpp"
#include "granular/state.hpp"

namespace lf {
class H5Writer;
class H5Reader;
class Scene;
}  // namespace lf

namespace lf::granular {

struct Sample {
  double t = 0;        // simulation time of this sample
  std::size_t n = 0;   // number of spheres
  // Positions and velocities of all spheres at time t. x in [0, lx) where x is periodic
  // (rounding may put a sphere at -1e-15 or lx + 1e-15); z is the lab-frame height
  // (the floor's mean height is z = 0, so a sphere resting on it has z ~ 0.5).
  std::span<const double> x, y, z, vx, vy, vz;
  double floor_z = 0;   // floor height z_f(t) (0 without a floor)
  double floor_vz = 0;  // floor velocity dz_f/dt
  const Box* box = nullptr;
  const DriveParams* drive = nullptr;
  double g = 1.0;       // gravity
};

struct RunInfo {
  const Scene* scene = nullptr;  // the resolved scene: observers read their observe.* keys
  std::size_t n_particles = 0;
  Box box;
  DriveParams drive;
  double g = 1.0;
  double t_start = 0;  // 0, or the time a resumed run starts from
  double t_end = 0;    // the time the run is meant to reach (run.duration or --duration)
  std::uint64_t seed = 0;
  bool resumed = false;
};

// One processed event: kind, sphere i, partner j (-1 unless kind == Pair), time t.
struct EventInfo {
  EventKind kind = EventKind::None;
  std::int32_t i = -1, j = -1;
  double t = 0;
};

class Observer {
 public:
  virtual ~Observer() = default;
  // Short identifier, also the HDF5 group of its results ("fields", "columns", ...).
  virtual std::string name() const = 0;
  // Time between samples (> 0), or 0 for an observer that wants no periodic samples.
  // Read once when the observer is attached.
  virtual double sample_interval() const { return 0.0; }
  virtual bool wants_events() const { return false; }

  virtual void on_start(const RunInfo& /*info*/, const Sample& /*s*/) {}
  virtual void on_sample(const Sample& /*s*/) {}
  // After the event: spheres i (and j) have been advanced to e.t; others are lazy
  // (use State::x_at etc. to read them at e.t).
  virtual void on_event(const EventInfo& /*e*/, const State& /*state*/) {}
  virtual void on_finish(const Sample& /*s*/) {}

  virtual void write(H5Writer& /*out*/, const std::string& /*group*/) const {}
  // Default: write() everything again (fine for observers that hold little).
  virtual void flush(H5Writer& out, const std::string& group) { write(out, group); }
  virtual void save(H5Writer& /*out*/, const std::string& /*group*/) const {}
  virtual void restore(const H5Reader& /*in*/, const std::string& /*group*/) {}
};

}  // namespace lf::granular
