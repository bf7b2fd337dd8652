#include "granular/runner.hpp"

#include <chrono>
#include <csignal>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <memory>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "common/error.hpp"
#include "common/h5.hpp"
#include "common/progress.hpp"
#include "common/provenance.hpp"
#include "granular/energy_series.hpp"
#include "granular/observers/h5_vectors.hpp"
#include "granular/scene_limits.hpp"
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

// The three checkpoint slots: the newest, the one before it (kept so that one damaged
// write loses at most one interval), and the one being written (renamed to the newest
// only once it is whole on disk; it reuses the storage of the oldest, so the file does
// not grow by a checkpoint each time).
constexpr const char* kLatest = "/checkpoint";
constexpr const char* kPrevious = "/checkpoint_previous";
constexpr const char* kNext = "/checkpoint_next";

// Observers of one run: the energy series, the standard ones, the caller's.
struct RunObservers {
  std::unique_ptr<EnergySeries> energy;
  std::vector<std::unique_ptr<Observer>> owned;
  std::vector<Observer*> all;
};

RunObservers make_run_observers(const Scene& scene, const Simulation& sim, const RunOptions& opt,
                                const std::vector<Observer*>& extra) {
  RunObservers r;
  r.energy = std::make_unique<EnergySeries>(sim, scene.real("run.energy_dt"));
  if (opt.standard_observers) r.owned = make_standard_observers(scene);
  r.all.push_back(r.energy.get());
  for (auto& o : r.owned) r.all.push_back(o.get());
  for (Observer* o : extra) r.all.push_back(o);
  return r;
}

double end_time(const Scene& scene, const RunOptions& opt) {
  const double t_end = opt.duration ? *opt.duration : scene.real("run.duration");
  if (!(t_end >= 0) || !std::isfinite(t_end))
    throw InputError(fmt::format("--duration must be a finite time >= 0 (is {})", t_end));
  return t_end;
}

void write_checkpoint(H5Writer& out, const Simulation& sim, const std::vector<Observer*>& observers,
                      std::uint64_t room) {
  if (!out.exists(kNext) && out.exists(kPrevious)) out.move(kPrevious, kNext);
  out.group(kNext);
  out.attr(kNext, "written", std::int64_t{0});
  sim.save_checkpoint(out, kNext);
  for (Observer* o : observers) {
    const std::string g = std::string(kNext) + "/observers/" + o->name();
    out.group(g);
    o->save(out, g);
  }
  // the length of every series at this checkpoint: a resume cuts what came after
  std::vector<std::int64_t> rows;
  std::string names;
  for (const auto& [name, len] : out.series_lengths()) {
    rows.push_back(static_cast<std::int64_t>(len));
    names += (names.empty() ? "" : ",") + name;
  }
  out.dimension(std::string(kNext) + "/series", rows.size());
  out.dataset(std::string(kNext) + "/series_rows", rows, {std::string(kNext) + "/series"}, "1",
              "rows of each series (attribute names) at this checkpoint");
  out.attr(std::string(kNext) + "/series_rows", "names", names);
  out.attr(kNext, "t", sim.time());
  out.flush();  // the new checkpoint is on disk before it is marked whole
  out.reserve(room / 4);
  out.attr(kNext, "written", std::int64_t{1});
  out.flush();
  // (the renames change only a few links; HDF5 keeps a reservation made here as
  // allocated space, so none is made)
  if (out.exists(kLatest)) out.move(kLatest, kPrevious);
  out.move(kNext, kLatest);
  out.flush();
}

// An upper bound of what one checkpoint adds to the file before its flush gives back
// what it replaced: the state twice (the slot, /final) and the fields, uncompressed; the
// series measured since the last checkpoint; one rewritten partial chunk per series; the
// metadata. The scene's own estimates (scene_limits.hpp) give the sizes.
std::uint64_t checkpoint_room(const SceneSizes& z, std::size_t n_series, double interval) {
  const double state = z.spheres * 21 * 8;
  const double fields = z.field_bins * 7 * 8;
  const double series = z.output_bytes_per_time * std::max(interval, 0.0);
  return static_cast<std::uint64_t>(2 * state + 2 * fields + series + double(n_series) * 65536 + 262144);
}

void write_run_file(H5Writer& out, const Simulation& sim, Sample final_state,
                    const std::vector<Observer*>& observers, bool complete, double t_end, std::uint64_t room) {
  try {
    out.reserve(room);  // no room: refused here, with the last checkpoint untouched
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
    for (Observer* o : observers) o->flush(out, "/" + o->name());
    write_checkpoint(out, sim, observers, room);
  } catch (const RunError& e) {
    // libhdf5 does not pass errno on; the free space tells a full disk from other failures
    std::error_code ec;
    const auto space = std::filesystem::space(out.path().parent_path().empty() ? "." : out.path().parent_path(), ec);
    const std::string cause =
        ec ? "the disk may be full or a file-size limit reached"
           : space.available < (std::uintmax_t{64} << 20)
                 ? fmt::format("the disk is full ({} bytes free)", space.available)
                 : fmt::format("{:.3g} GB are free, so a file-size limit (ulimit -f), a quota or an I/O error",
                               static_cast<double>(space.available) / 1e9);
    if (out.partial_path() != out.path())  // not published: no whole checkpoint yet (H5Writer::publish)
      throw RunError(fmt::format("{}: cannot write the run file ({}); {}. No checkpoint was written yet (the data "
                                 "so far is in {}): start the run again once the cause is removed",
                                 out.path().string(), e.what(), cause, out.partial_path().string()));
    throw RunError(fmt::format("{}: cannot write the run file ({}); {}. Its last whole checkpoint is kept: "
                               "continue with `leidenfrost granular run --resume {}` once the cause is removed",
                               out.path().string(), e.what(), cause, out.path().string()));
  }
}

RunResult drive_run(const Scene& scene, Simulation& sim, const RunOptions& opt, RunObservers& obs,
                    H5Writer& out) {
  const double t_end = end_time(scene, opt);
  if (opt.check) sim.set_checking(true, scene.real("run.check_interval"));
  sim.set_end_time(t_end);
  // a file-size limit (ulimit -f) then makes the write fail with EFBIG, reported like a
  // full disk, instead of killing the process
  std::signal(SIGXFSZ, SIG_IGN);
  write_provenance(out, Provenance::now(sim.seed()), &scene);
  const std::vector<Observer*>& observers = obs.all;
  for (Observer* o : observers) sim.attach(*o);

  const std::filesystem::path file = out.path();
  const double t0 = sim.time();
  const EventCounts c0 = sim.events();
  const double every = scene.real("run.checkpoint_every");
  Progress progress("granular run", t_end - t0, opt.quiet);
  const auto wall0 = Clock::now();
  const double chunk = std::max((t_end - t0) / 200.0, 1e-9);
  double next_ckpt = every > 0 ? (std::floor(t0 / every) + 1.0) * every : INFINITY;
  RunResult res;
  res.run_file = file;
  const SceneSizes sizes = estimate_scene_sizes(scene);
  double last_write = t0;
  auto save = [&](bool complete) {
    const std::uint64_t room = checkpoint_room(sizes, std::max<std::size_t>(out.series_lengths().size(), 32), sim.time() - last_write);
    write_run_file(out, sim, sim.sample(), observers, complete, t_end, room);
    // RUN.h5 appears under its name only now, holding a whole checkpoint: a process killed
    // before (even stopped before HDF5 wrote its first metadata) leaves RUN.h5.partial, and
    // a sweep starts that point afresh instead of failing on an unreadable RUN.h5
    out.publish();
    last_write = sim.time();
  };
  while (sim.time() < t_end) {
    const double target = std::min({t_end, next_ckpt, sim.time() + chunk});
    if (sim.run_until(target) == Simulation::Stop::Interrupted) {
      save(false);
      res.interrupted = true;
      break;
    }
    progress.update(sim.time() - t0);
    if (sim.time() >= next_ckpt && sim.time() < t_end) {
      save(false);
      next_ckpt += every;
    }
  }
  const double wall = std::chrono::duration<double>(Clock::now() - wall0).count();
  if (!res.interrupted) {
    progress.finish();
    sim.finish();
    save(true);
  }
  out.commit();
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

bool slot_written(const H5Reader& in, const std::string& g) {
  return in.exists(g) && in.has_attr(g, "written") && in.attr_real(g, "written") == 1.0;
}

// The engine and the observers restored from checkpoint slot `g` of `in`, with the series
// lengths that slot recorded. Throws InputError (naming file and dataset) if damaged.
struct Restored {
  std::unique_ptr<Simulation> sim;
  RunObservers obs;
  std::vector<std::pair<std::string, std::size_t>> rows;
};
Restored restore_slot(const Scene& scene, const H5Reader& in, const std::string& g, const RunOptions& opt,
                      const std::vector<Observer*>& extra) {
  Restored r;
  r.sim = std::make_unique<Simulation>(scene, in, g, opt.tuning);
  r.obs = make_run_observers(scene, *r.sim, opt, extra);
  for (Observer* o : r.obs.all) {
    const std::string og = g + "/observers/" + o->name();
    if (in.exists(og)) o->restore(in, og);
  }
  const auto rows = in.integer(g + "/series_rows");
  std::vector<std::string> names;
  if (!rows.empty()) names = obs_io::split_names(in.attr_string(g + "/series_rows", "names"));
  if (names.size() != rows.size())
    throw InputError(fmt::format("{}: {}/series_rows holds {} lengths for {} names", in.path().string(), g,
                                 rows.size(), names.size()));
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (rows[k] < 0)
      throw InputError(fmt::format("{}: {}/series_rows of {} is {}", in.path().string(), g, names[k], rows[k]));
    r.rows.emplace_back(names[k], static_cast<std::size_t>(rows[k]));
  }
  // The series' rows up to this checkpoint must read back. A write killed after the
  // checkpoint can tear the chunk that holds its last rows (HDF5 rewrites a partly filled
  // chunk in place): found on a narrow sweep point, /energy/t and /energy/kinetic failing
  // Fletcher32 in rows 32768-40959 under a checkpoint at row 40001. Resuming would lose
  // those rows and fail at the first append; the slot is refused instead.
  for (const auto& [name, n] : r.rows)
    if (in.exists(name) && !in.rows_readable(name, n))
      throw InputError(fmt::format("{}: the series {} is damaged: its rows up to {} (which {} counts) fail the "
                                   "checksum or cannot be decoded",
                                   in.path().string(), name, n, g));
  return r;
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

namespace {
// The final state of `run` as placements for a Simulation of `n` spheres whose floor is at
// `floor_z` now: heights shifted with the floor, so every gap to it is kept.
std::vector<Simulation::Placement> final_state_of(const std::filesystem::path& run, std::size_t n, double floor_z,
                                                  double& t_then) {
  H5Reader in(run);
  if (!in.exists("/final") || !in.has_attr("/final", "floor_z"))
    throw InputError(fmt::format("'{}': no final state (/final) to start from", run.string()));
  std::vector<std::vector<double>> c;
  for (const char* k : {"x", "y", "z", "vx", "vy", "vz"}) c.push_back(in.real(std::string("/final/") + k));
  for (const auto& v : c)
    if (v.size() != n)
      throw InputError(fmt::format("'{}' holds {} spheres in /final; this scene has {}", run.string(), v.size(), n));
  const double dz = floor_z - in.attr_real("/final", "floor_z");
  t_then = in.has_attr("/final", "t") ? in.attr_real("/final", "t") : 0.0;
  std::vector<Simulation::Placement> p(n);
  for (std::size_t k = 0; k < n; ++k) p[k] = {c[0][k], c[1][k], c[2][k] + dz, c[3][k], c[4][k], c[5][k]};
  return p;
}
}  // namespace

RunResult run_scene(const Scene& scene, const RunOptions& opt, const std::vector<Observer*>& extra) {
  check_scene_limits(scene);  // before any allocation: a giant scene is refused at once
  end_time(scene, opt);
  Simulation sim(scene, opt.tuning);
  double t_then = 0;
  if (!opt.start_from.empty())
    sim.place(final_state_of(opt.start_from, sim.n_particles(), sim.sample().floor_z, t_then));
  RunObservers obs = make_run_observers(scene, sim, opt, extra);
  H5Writer out(opt.out_dir / opt.file_name, H5Mode::Create);
  if (!opt.start_from.empty()) {
    out.attr("/", "started_from", std::filesystem::absolute(opt.start_from).lexically_normal().string());
    out.attr("/", "started_from_t", t_then);
  }
  return drive_run(scene, sim, opt, obs, out);
}

RunResult resume_run(const std::filesystem::path& run_file, const RunOptions& opt,
                     const std::vector<std::string>& sets, const std::vector<Observer*>& extra) {
  for (const auto& s : sets)
    if (s.rfind("run.", 0) != 0)
      throw InputError(fmt::format("--resume {}: only run.* keys may change on resume (not '{}')",
                                   run_file.string(), s));
  const std::string text = read_scene_text(run_file.string());
  const Scene scene = Scene::parse(granular_schema(), text, run_file.string(), sets);
  check_scene_limits(scene);
  Restored r;
  std::string slot;
  RunOptions o = opt;
  {
    H5Reader in(run_file);
    // the newest whole checkpoint (a write killed between its two renames left it as
    // checkpoint_next), or the one before it when asked for
    const std::string latest = in.exists(kLatest) ? kLatest : (slot_written(in, kNext) ? kNext : "");
    const std::string previous = slot_written(in, kPrevious) ? kPrevious : "";
    if (opt.checkpoint != "latest" && opt.checkpoint != "previous")
      throw InputError(fmt::format("--checkpoint is '{}': allowed are latest, previous", opt.checkpoint));
    slot = opt.checkpoint == "previous" ? previous : latest;
    if (slot.empty())
      throw InputError(fmt::format("{}: no {}checkpoint to resume from", run_file.string(),
                                   opt.checkpoint == "previous" ? "earlier " : ""));
    try {
      r = restore_slot(scene, in, slot, opt, extra);
    } catch (const InputError& e) {
      std::string msg = fmt::format("{}; the run is not resumed", e.what());
      if (slot != previous && !previous.empty()) {
        try {
          restore_slot(scene, in, previous, opt, {});
          msg += fmt::format(". The file holds an earlier good checkpoint {} (t = {}): continue from it with "
                             "`leidenfrost granular run --resume {} --checkpoint previous`",
                             previous, in.attr_real(previous, "t"), run_file.string());
        } catch (const InputError& e2) {
          msg += fmt::format(". The earlier checkpoint {} is damaged too ({})", previous, e2.what());
        }
      }
      throw InputError(msg);
    }
    if (!o.duration) o.duration = in.attr_real("/", "t_end");  // the end the run was started for
  }
  end_time(scene, o);
  const std::filesystem::path target = opt.out_dir / opt.file_name;
  std::error_code ec;
  if (!std::filesystem::equivalent(target, run_file, ec)) {
    std::filesystem::create_directories(opt.out_dir, ec);
    std::filesystem::copy_file(run_file, target, std::filesystem::copy_options::overwrite_existing, ec);
    if (ec) throw InputError(fmt::format("cannot copy '{}' to '{}': {}", run_file.string(), target.string(), ec.message()));
  }
  H5Writer out(target, H5Mode::Update);
  // the slot resumed from becomes the newest; an unfinished or damaged newer one goes
  if (slot != kLatest) {
    out.remove(kLatest);
    out.move(slot, kLatest);
  }
  out.remove(kNext);
  // the series return to their lengths at that checkpoint (a series it does not name
  // was begun after it)
  for (const auto& [name, len] : out.series_lengths()) {
    std::size_t keep = 0;
    for (const auto& [n, l] : r.rows)
      if (n == name) keep = l;
    if (keep > len)
      throw InputError(fmt::format("{}: {} holds {} rows but the checkpoint counts {}: refused",
                                   target.string(), name, len, keep));
    if (keep != len) out.truncate(name, keep);
  }
  return drive_run(scene, *r.sim, o, r.obs, out);
}

}  // namespace lf::granular
