#include "granular/runner.hpp"

#include <chrono>
#include <cmath>
#include <memory>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "common/error.hpp"
#include "common/h5.hpp"
#include "common/progress.hpp"
#include "common/provenance.hpp"
#include "granular/energy_series.hpp"
#include "granular/scene_schema.hpp"
#include "granular/simulation.hpp"
#include "granular/standard_observers.hpp"

namespace lf::granular {

namespace {

using Clock = std::chrono::steady_clock;

nlohmann::json counts_json(const EventCounts& now, const EventCounts& before) {
  nlohmann::json j;
  std::uint64_t total = 0;
  for (int k = 0; k < kEventKinds; ++k) {
    const auto kind = static_cast<EventKind>(k);
    if (kind == EventKind::None) continue;
    const std::uint64_t c = now.of(kind) - before.of(kind);
    j[std::string(event_kind_name(kind))] = c;
    total += c;
  }
  j["invalid"] = now.invalid - before.invalid;
  j["collisions"] = now.collisions() - before.collisions();
  j["total"] = total;
  return j;
}

void write_run_file(const std::filesystem::path& path, const Scene& scene, const Simulation& sim,
                    Sample final_state, const std::vector<Observer*>& observers, bool complete,
                    double t_end) {
  H5Writer out(path);
  write_provenance(out, Provenance::now(sim.seed()), &scene);
  out.attr("/", "complete", static_cast<std::int64_t>(complete ? 1 : 0));
  out.attr("/", "t_end", t_end);
  out.attr("/", "t", sim.time());
  out.attr("/", "n_particles", static_cast<std::int64_t>(sim.n_particles()));
  out.group("/events");
  const EventCounts& c = sim.events();
  for (int k = 0; k < kEventKinds; ++k) {
    const auto kind = static_cast<EventKind>(k);
    if (kind == EventKind::None) continue;
    out.dataset("/events/" + std::string(event_kind_name(kind)),
                std::vector<std::int64_t>{static_cast<std::int64_t>(c.of(kind))}, {}, "1",
                "events of this kind since t = 0");
  }
  out.dataset("/events/invalid", std::vector<std::int64_t>{static_cast<std::int64_t>(c.invalid)}, {},
              "1", "stale pair events discarded");
  // the state synchronised to time t
  out.dimension("/final/sphere", final_state.n);
  auto put = [&](const char* name, std::span<const double> v, const char* doc) {
    out.dataset(std::string("/final/") + name, std::vector<double>(v.begin(), v.end()),
                {"/final/sphere"}, name[0] == 'v' ? "sqrt(g d)" : "d", doc);
  };
  put("x", final_state.x, "x at time t");
  put("y", final_state.y, "y at time t");
  put("z", final_state.z, "z at time t (lab frame, floor's mean at 0)");
  put("vx", final_state.vx, "v_x at time t");
  put("vy", final_state.vy, "v_y at time t");
  put("vz", final_state.vz, "v_z at time t");
  out.attr("/final", "t", final_state.t);
  out.attr("/final", "floor_z", final_state.floor_z);
  out.attr("/final", "floor_vz", final_state.floor_vz);
  sim.save_checkpoint(out, "/checkpoint");
  for (Observer* o : observers) {
    o->write(out, "/" + o->name());
    out.group("/checkpoint/observers/" + o->name());
    o->save(out, "/checkpoint/observers/" + o->name());
  }
  out.commit();
}

RunResult drive_run(const Scene& scene, Simulation& sim, const RunOptions& opt,
                    const std::vector<Observer*>& extra, const H5Reader* restore_from) {
  const double t_end = opt.duration ? *opt.duration : scene.real("run.duration");
  if (!(t_end >= 0) || !std::isfinite(t_end))
    throw InputError(fmt::format("--duration must be a finite time >= 0 (is {})", t_end));
  if (opt.check) sim.set_checking(true, scene.real("run.check_interval"));
  sim.set_end_time(t_end);

  EnergySeries energy(sim, scene.real("run.energy_dt"));
  std::vector<std::unique_ptr<Observer>> owned;
  if (opt.standard_observers) owned = make_standard_observers(scene);
  std::vector<Observer*> observers{&energy};
  for (auto& o : owned) observers.push_back(o.get());
  for (Observer* o : extra) observers.push_back(o);
  for (Observer* o : observers) {
    if (restore_from) {
      const std::string g = "/checkpoint/observers/" + o->name();
      if (restore_from->exists(g)) o->restore(*restore_from, g);
    }
    sim.attach(*o);
  }

  const std::filesystem::path file = opt.out_dir / opt.file_name;
  const double t0 = sim.time();
  const EventCounts c0 = sim.events();
  const double every = scene.real("run.checkpoint_every");
  Progress progress("granular run", t_end - t0, opt.quiet);
  const auto wall0 = Clock::now();
  const double chunk = std::max((t_end - t0) / 200.0, 1e-9);
  double next_ckpt = every > 0 ? (std::floor(t0 / every) + 1.0) * every : INFINITY;
  RunResult res;
  res.run_file = file;
  while (sim.time() < t_end) {
    const double target = std::min({t_end, next_ckpt, sim.time() + chunk});
    if (sim.run_until(target) == Simulation::Stop::Interrupted) {
      write_run_file(file, scene, sim, sim.sample(), observers, false, t_end);
      res.interrupted = true;
      break;
    }
    progress.update(sim.time() - t0);
    if (sim.time() >= next_ckpt && sim.time() < t_end) {
      write_run_file(file, scene, sim, sim.sample(), observers, false, t_end);
      next_ckpt += every;
    }
  }
  const double wall = std::chrono::duration<double>(Clock::now() - wall0).count();
  if (!res.interrupted) {
    progress.finish();
    sim.finish();
    write_run_file(file, scene, sim, sim.sample(), observers, true, t_end);
  }
  res.summary = run_summary(sim, wall, t0);
  res.summary["events"] = counts_json(sim.events(), c0);
  const double dur = sim.time() - t0;
  const double pairs = static_cast<double>(sim.events().of(EventKind::Pair) - c0.of(EventKind::Pair));
  res.summary["collisions_per_particle_per_time"] =
      dur > 0 ? 2.0 * pairs / (static_cast<double>(sim.n_particles()) * dur) : 0.0;
  const double total = res.summary["events"]["total"].get<double>();
  const double colls = res.summary["events"]["collisions"].get<double>();
  res.summary["events_per_second"] = wall > 0 ? total / wall : 0.0;
  res.summary["collisions_per_second"] = wall > 0 ? colls / wall : 0.0;
  res.summary["file"] = file.string();
  res.summary["complete"] = !res.interrupted;
  return res;
}

}  // namespace

nlohmann::json run_summary(const Simulation& sim, double wall_seconds, double t_start) {
  nlohmann::json j;
  j["n_particles"] = sim.n_particles();
  j["t_start"] = t_start;
  j["t_end"] = sim.time();
  j["duration"] = sim.time() - t_start;
  j["kinetic_temperature"] = sim.kinetic_temperature();
  j["wall_seconds"] = wall_seconds;
  const EnergyBalance e = sim.energy();
  j["energy"] = {{"kinetic", e.kinetic},       {"potential", e.potential},
                 {"floor_work", e.floor_work}, {"dissipated", e.dissipated},
                 {"initial", e.initial},       {"residual", e.residual()}};
  j["seed"] = sim.seed();
  j["memory_bytes_per_particle"] =
      static_cast<double>(sim.memory_bytes()) / static_cast<double>(sim.n_particles());
  return j;
}

RunResult run_scene(const Scene& scene, const RunOptions& opt, const std::vector<Observer*>& extra) {
  Simulation sim(scene, opt.tuning);
  return drive_run(scene, sim, opt, extra, nullptr);
}

RunResult resume_run(const std::filesystem::path& run_file, const RunOptions& opt,
                     const std::vector<std::string>& sets, const std::vector<Observer*>& extra) {
  for (const auto& s : sets)
    if (s.rfind("run.", 0) != 0)
      throw InputError(fmt::format("--resume {}: only run.* keys may change on resume (not '{}')",
                                   run_file.string(), s));
  const std::string text = read_scene_text(run_file.string());
  const Scene scene = Scene::parse(granular_schema(), text, run_file.string(), sets);
  H5Reader in(run_file);
  if (!in.exists("/checkpoint"))
    throw InputError(fmt::format("{}: no /checkpoint to resume from", run_file.string()));
  Simulation sim(scene, in, "/checkpoint", opt.tuning);
  RunOptions o = opt;
  if (!o.duration) o.duration = in.attr_real("/", "t_end");  // the end the run was started for
  return drive_run(scene, sim, o, extra, &in);
}

}  // namespace lf::granular
