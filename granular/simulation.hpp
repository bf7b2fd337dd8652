#pragma once
// The event-driven hard-sphere engine for the vibrated bed (and for periodic test boxes).
//
//   lf::Scene scene = lf::Scene::load(lf::granular::granular_schema(), "configs/granular/narrow_ebc.toml");
//   lf::granular::Simulation sim(scene);      // initial state from run.seed
//   MyObserver obs;  sim.attach(obs);          // any number, before the first run_until
//   sim.run_until(100.0);                      // events up to t = 100 (absolute time)
//   sim.finish();                              // observers' on_finish
//   sim.events().of(lf::granular::EventKind::Pair);
//
// The loop knows nothing about what is measured: observers (observer.hpp) get synchronised
// copies of the state at their sample times. Same scene + seed + build = same trajectory,
// bit for bit, with or without observers, and across a checkpoint/resume.
// One Simulation is used by one thread; several can run side by side (no global state).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "granular/box.hpp"
#include "granular/engine_tuning.hpp"
#include "granular/events.hpp"
#include "granular/observer.hpp"
#include "granular/state.hpp"

namespace lf {
class H5Writer;
class H5Reader;
class Scene;
}  // namespace lf

namespace lf::granular {

// Energy bookkeeping: kinetic + potential = initial + floor_work - dissipated (to round-off).
struct EnergyBalance {
  double kinetic = 0;     // sum v^2 / 2 at time t
  double potential = 0;   // sum g z at time t
  double initial = 0;     // kinetic + potential at t = 0
  double floor_work = 0;  // work done by the moving floor on the spheres (impulse x u_f)
  double dissipated = 0;  // lost in inelastic pair, floor and wall collisions
  double residual() const { return kinetic + potential - (initial + floor_work - dissipated); }
};

// Thrown when events pile up without time advancing (inelastic collapse, e.g. one ball
// with r < 1 and t_c = 0 bouncing on a static floor).
struct CollapseError : RunError {
  CollapseError(const std::string& what, double t, std::int64_t particle)
      : RunError(what), time(t), particle(particle) {}
  double time;
  std::int64_t particle;
};

class Simulation {
 public:
  // A fresh run: initial state (jittered lattice, Gaussian velocities) from the scene's
  // run.seed. Throws InputError for an impossible scene (too many spheres for the box...).
  // `tuning` chooses how the engine runs (never what it computes: engine_tuning.hpp).
  explicit Simulation(const Scene& scene, const EngineTuning& tuning = {});
  // A resumed run: the whole state (particles, event calendar, counters, energy
  // bookkeeping, generator) from a checkpoint group written by save_checkpoint(). The
  // scene must be the one stored with the checkpoint (run.duration and run.* may differ).
  Simulation(const Scene& scene, const H5Reader& checkpoint,
             const std::string& group = "/checkpoint", const EngineTuning& tuning = {});
  ~Simulation();
  Simulation(Simulation&&) noexcept;
  Simulation& operator=(Simulation&&) noexcept;

  // Positions and velocities of the caller's choosing (a prepared initial condition, a
  // test's collision), all at time(), before the first run_until: the spheres are binned
  // again, every prediction made anew and the energy bookkeeping restarted. Not validated:
  // check() says whether the state is possible. Throws std::logic_error after a run has
  // started or when the count differs from n_particles().
  struct Placement {
    double x, y, z, vx, vy, vz;
  };
  void place(const std::vector<Placement>& spheres);

  // Observers are not owned and must outlive the runs. Attach before the first run_until.
  void attach(Observer& obs);
  // The time observers are told the run will reach (RunInfo::t_end); default run.duration.
  void set_end_time(double t_end);

  enum class Stop { Reached, Interrupted };
  // Process every event with time <= t_end, deliver the samples due, stop at t_end.
  // Polls lf::interrupted() every few thousand events: returns Interrupted at an event
  // boundary (state consistent, ready for save_checkpoint). Throws CollapseError on
  // inelastic collapse and RunError when the checking mode finds a violation.
  Stop run_until(double t_end);
  Stop run(double duration) { return run_until(time() + duration); }
  // Observers' on_finish with the state synchronised to time().
  void finish();

  double time() const;  // current simulation time (the last event's, or the stop time)
  std::size_t n_particles() const;
  const State& state() const;  // raw lazy state (each sphere at its own time)
  // The whole state synchronised to time() (a copy owned by the Simulation; valid until
  // the next call into the Simulation).
  Sample sample();
  const Box& box() const;
  const DriveParams& drive() const;
  double floor_z(double t) const;   // z_f(t), 0 without a floor
  double floor_vz(double t) const;  // dz_f/dt
  const EventCounts& events() const;
  EnergyBalance energy() const;       // synchronised to time()
  double kinetic_temperature() const; // (1/3N) sum |v - <v>|^2 at time(), m = 1
  std::uint64_t seed() const;

  // Checking mode (on in the tests; scene key run.check): after every event the partners
  // are tested against their neighbours (overlap > 1e-9 d), the floor and the walls, and
  // every check_interval time units the whole state and the energy balance.
  void set_checking(bool on, double check_interval = 1.0);
  void check() const;  // full check now; throws RunError naming the violation

  // The whole state into `group` of an open writer (HDF5), for resume.
  void save_checkpoint(H5Writer& out, const std::string& group = "/checkpoint") const;

  // Approximate heap memory of the engine (state, cells, calendar), for the benchmarks.
  std::size_t memory_bytes() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace lf::granular
