#include "granular/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <unistd.h>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <fmt/format.h>

#include "common/error.hpp"
#include "common/interrupt.hpp"
#include "granular/roots.hpp"
#include "granular/simulation_impl.hpp"

namespace lf::granular {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

// ------------------------------------------------------------------------------------
// configuration
// ------------------------------------------------------------------------------------

void Simulation::Impl::configure() {
  const Scene& sc = scene;
  const std::string origin = sc.origin();
  auto bad = [&](const std::string& key, const std::string& why) {
    return InputError(fmt::format("{}: {}: {}", origin, key, why));
  };
  Box& box = cfg.box;
  DriveParams& drive_params = cfg.drive_params;
  const std::string kinds[3] = {sc.str("box.x_boundary"), sc.str("box.y_boundary"),
                                sc.str("box.z_boundary")};
  box.x_boundary = kinds[0] == "pbc" ? XBoundary::Periodic : kinds[0] == "dbc" ? XBoundary::Dissipative
                                                                               : XBoundary::Elastic;
  box.y_periodic = kinds[1] == "pbc";
  box.z_periodic = kinds[2] == "pbc";
  box.wall_restitution = sc.real("box.wall_restitution");
  box.lx = sc.real("box.lx");
  box.ly = sc.real("box.ly");
  cfg.g = sc.real("gravity.g");
  cfg.r_pair = sc.real("particles.restitution");
  cfg.r_floor = sc.real("floor.restitution") < 0 ? cfg.r_pair : sc.real("floor.restitution");
  cfg.t_c = sc.real("particles.tc");
  cfg.collapse_limit = sc.integer("run.collapse_events");
  seed = static_cast<std::uint64_t>(sc.integer("run.seed"));

  std::int64_t n = sc.integer("particles.n");
  const double phi = sc.real("particles.packing_fraction");
  const double dens = sc.real("particles.number_density");
  if (box.z_periodic) {
    if (cfg.g != 0.0) throw bad("gravity.g", "must be 0 with box.z_boundary = \"pbc\"");
    if (n <= 0) throw bad("particles.n", "must be given (> 0) for a periodic box");
    if (phi > 0 && dens > 0)
      throw bad("particles.packing_fraction",
                "give either particles.packing_fraction or particles.number_density, not both");
    const double nd = phi > 0 ? 6.0 * phi / M_PI : dens;
    if (nd > 0) {
      const double L = std::cbrt(static_cast<double>(n) / nd);
      box.lx = box.ly = box.lz = L;
    } else {
      box.lz = sc.real("box.lz");
      if (box.lz <= 0)
        throw bad("box.lz", "must be > 0 (or set particles.packing_fraction / number_density)");
    }
    drive_params.kind = DriveKind::None;
  } else {
    if (phi > 0 || dens > 0)
      throw bad("particles.packing_fraction",
                "only for box.z_boundary = \"pbc\"; the vibrated bed uses particles.layers or particles.n");
    if (n <= 0) n = std::llround(sc.real("particles.layers") * box.lx * box.ly);
    box.lz = kInf;
    const std::string dk = sc.str("drive.kind");
    drive_params.kind = dk == "sine" ? DriveKind::Sine : dk == "none" ? DriveKind::None
                                                                      : DriveKind::BiParabolic;
    drive_params.amplitude = sc.real("drive.amplitude");
    drive_params.omega = sc.real("drive.omega");
    if (drive_params.kind != DriveKind::None && drive_params.omega <= 0)
      throw bad("drive.omega", "must be > 0 for a moving floor (or drive.kind = \"none\")");
  }
  if (n <= 0) throw bad("particles.n", "no spheres: N = 0");
  if (n > 100000000) throw bad("particles.n", "at most 1e8 spheres");
  cfg.drive = make_drive(drive_params);

  const double L[3] = {box.lx, box.ly, box.lz};
  const char* key[3] = {"box.lx", "box.ly", "box.lz"};
  const double cs = sc.real("cells.size");
  cfg.n_wall_axes = 0;
  for (int d = 0; d < 3; ++d) {
    cfg.boundary[d] = make_boundary(kinds[d], BoundarySite{sc, d, L[d]});
    cfg.wrap[d] = cfg.boundary[d]->wrap();
    if (cfg.boundary[d]->has_walls()) cfg.wall_axes[cfg.n_wall_axes++] = d;
    const bool per = cfg.wrap[d].periodic;
    if (per && L[d] < 3.0 * cs)
      throw bad(key[d], fmt::format("a periodic length must be >= 3 cells.size = {} (is {})",
                                    3.0 * cs, L[d]));
    if (!per && d < 2 && L[d] < 1.0) throw bad(key[d], "must be >= 1 (one diameter)");
  }
  if (box.has_floor() && !cfg.boundary[2]->contains(cfg.drive->z_max() + 0.5, 0.0))
    throw bad("box.lid_height", "leaves no room for a sphere above the floor's highest position");
  cfg.scan = scan_level(cfg.tuning.scan);
  grid.periodic = {cfg.wrap[0].periodic, cfg.wrap[1].periodic, cfg.wrap[2].periodic};
  for (int d = 0; d < 2; ++d) {
    grid.n[d] = std::max(1, static_cast<int>(std::floor(L[d] / cs)));
    grid.size[d] = L[d] / grid.n[d];
    grid.lo[d] = 0.0;
    grid.length[d] = L[d];
  }
  s.resize(static_cast<std::size_t>(n));
  ev.assign(static_cast<std::size_t>(n),
            Pending{kInf, -kInf, -1, 0, EventKind::None, EventKind::None});
  s.g = cfg.g;
}

void Simulation::Impl::schedule_all() {
  const std::size_t n = s.size();
  for (Pending& e : ev) {  // (the TC clocks keep their times)
    e.partner = -1, e.count = 0, e.kind = EventKind::None;
    e.loc_time = kInf, e.loc_kind = EventKind::None;
  }
  std::vector<double> times(n);
  for (std::size_t k = 0; k < n; ++k) predict_local(static_cast<std::int32_t>(k));
  for (std::size_t k = 0; k < n; ++k) times[k] = predict(static_cast<std::int32_t>(k), s.p[k].t);
  queue.init(n, times.data());
}

// ------------------------------------------------------------------------------------
// prediction
// ------------------------------------------------------------------------------------

// Floor, wall and recheck events depend on the sphere's trajectory only: computed once per
// trajectory (after each collision of the sphere), reused across cell crossings. Above the
// band the floor sweeps, the floor contact is bounded by a recheck at the band entry
// (Drive::bound_contact); the recheck event searches it in full.
void Simulation::Impl::predict_local(std::int32_t i, bool full) {
  double best = kInf;
  EventKind kind = EventKind::None;
  const Sphere& p = s.p[i];
  const double pos[3] = {p.x, p.y, p.z}, vel[3] = {p.vx, p.vy, p.vz};
  for (int w = 0; w < cfg.n_wall_axes; ++w) {
    const int d = cfg.wall_axes[w];
    const double tau = cfg.boundary[d]->time_to_contact(pos[d], vel[d], d == 2 ? -cfg.g : 0.0);
    if (p.t + tau < best) best = p.t + tau, kind = wall_event(d);
  }
  if (cfg.box.has_floor()) {
    const FloorHit h = full ? cfg.drive->next_contact(p.t, p.z, p.vz, cfg.g)
                            : cfg.drive->bound_contact(p.t, p.z, p.vz, cfg.g);
    if (h.t < best) best = h.t, kind = h.recheck ? EventKind::Recheck : EventKind::Floor;
  }
  ev[i].loc_time = best;
  ev[i].loc_kind = kind;
}

// Earliest event of sphere i, whose coordinates are at time tn (s.p[i].t == tn): its local
// event, its next cell crossing or a pair contact; ties go to the local event, then to the
// crossing, then to the pair with the smaller partner index.
double Simulation::Impl::predict(std::int32_t i, double tn) {
  double best = ev[i].loc_time;
  EventKind kind = ev[i].loc_kind;
  const Sphere& me = s.p[i];
  // The cell faces ahead, without branches on the signs of the velocities (as likely
  // either way): x and y (and z without gravity) are crossed along a line. An open end
  // (face at +-inf) or a velocity 0 gives no crossing. SSE2 max/min select as
  // std::max(0.0, tau) and "tc < t_cell" would, without the jumps a compiler makes of them.
  const double g = cfg.g;
  const int nlin = g == 0.0 ? 3 : 2;
  const double pos[3] = {me.x, me.y, me.z};
  const double vel[3] = {me.vx, me.vy, me.vz};
  const std::array<int, 3> ci = grid.coords(me.cell);
  double t_cell_d = kInf;
  int code = -1;
#if defined(__SSE2__)
  __m128d t_cell = _mm_set_sd(kInf);
  const __m128d zero = _mm_setzero_pd(), tnv = _mm_set_sd(tn), inf = _mm_set_sd(kInf);
  for (int d = 0; d < nlin; ++d) {
    const double v = vel[d];
    const int up = v > 0;
    const __m128d vv = _mm_set_sd(v);
    const double face = grid.faces[d][2 * ci[d] + up];
    const __m128d tau = _mm_max_sd(_mm_div_sd(_mm_set_sd(face - pos[d]), vv), zero);
    const __m128d moving = _mm_cmpneq_sd(vv, zero);
    const __m128d tc = _mm_or_pd(_mm_and_pd(moving, _mm_add_sd(tnv, tau)), _mm_andnot_pd(moving, inf));
    const int earlier = _mm_comilt_sd(tc, t_cell);
    t_cell = _mm_min_sd(tc, t_cell);
    code += (2 * d + up - code) & -earlier;
  }
  t_cell_d = _mm_cvtsd_f64(t_cell);
#else
  for (int d = 0; d < nlin; ++d) {
    const double v = vel[d];
    const int up = v > 0;
    const double face = grid.faces[d][2 * ci[d] + up];
    const double tc = v != 0.0 ? tn + std::max(0.0, (face - pos[d]) / v) : kInf;
    if (tc < t_cell_d) t_cell_d = tc, code = 2 * d + up;
  }
#endif
  if (nlin == 2) {
    const int c = ci[2];
    const double lo = grid.faces[2][2 * c], hi = grid.faces[2][2 * c + 1];
    if (hi != kInf) {
      const double tau = entering_root(hi - me.z, -me.vz, 0.5 * g);
      if (tn + tau < t_cell_d) t_cell_d = tn + tau, code = 5;
    }
    if (lo != -kInf) {
      const double tau = entering_root(me.z - lo, me.vz, -0.5 * g);
      if (tn + tau < t_cell_d) t_cell_d = tn + tau, code = 4;
    }
  }
  std::int32_t partner = -1;
  if (t_cell_d < best) best = t_cell_d, kind = EventKind::Cell, partner = code;
  double pair_t;
  std::int32_t pair_j;
  scan_pairs(i, ci, tn, best, pair_t, pair_j);
  std::uint32_t count = 0;
  if (pair_j >= 0) best = pair_t, kind = EventKind::Pair, partner = pair_j, count = s.p[pair_j].counter;
  ev[i].kind = kind;
  ev[i].partner = partner;
  ev[i].count = count;
  return best;
}

// ------------------------------------------------------------------------------------
// processing
// ------------------------------------------------------------------------------------

void Simulation::Impl::process(std::int32_t i, double te) {
  prefetch.event_starts(i, queue, ev, s, grid, cfg.scan);
  const EventKind kind = ev[i].kind;
  const std::int32_t partner = kind == EventKind::Pair ? ev[i].partner : -1;
  if (kind == EventKind::Pair) {
    const std::int32_t j = partner;
    if (s.p[j].counter != ev[i].count) {  // the partner moved on: stale, predict again
      ++counts.invalid;
      s.advance(i, te);
      reschedule(i, te);
      return;
    }
    collide_pair(i, j, te);
  } else if (kind == EventKind::Floor) {
    collide_floor(i, te);
  } else if (kind == EventKind::WallX) {
    collide_wall(i, 0, te);
  } else if (kind == EventKind::WallY) {
    collide_wall(i, 1, te);
  } else if (kind == EventKind::WallZ) {
    collide_wall(i, 2, te);
  } else if (kind == EventKind::Cell) {
    cross_cell(i, te);
  } else if (kind == EventKind::Recheck) {
    s.advance(i, te);
    predict_local(i, true);
    reschedule(i, te);
  } else {
    return;
  }
  ++counts.by_kind[static_cast<int>(kind)];
  // inelastic collapse: events piling up at one instant (time advancing by a few ulps at
  // most: a ball whose bounces are below round-off steps the clock one ulp per event)
  if (te - last_event_t <= 8.0 * std::numeric_limits<double>::epsilon() * std::abs(te)) {
    if (++same_time_run >= cfg.collapse_limit)
      throw CollapseError(
          fmt::format("inelastic collapse at t = {:.17g}: {} events in a row without time "
                      "advancing (last: {} of sphere {}); use the TC model (particles.tc > 0) "
                      "or a restitution closer to 1",
                      te, same_time_run, event_kind_name(kind), i),
          te, i);
  } else {
    same_time_run = 0;
  }
  last_event_t = te;
  if (clock.checking) {
    check_sphere(i, te);
    if (partner >= 0) check_sphere(partner, te);
  }
  if (!event_observers.empty()) {
    const EventInfo info{kind, i, partner, te};
    for (Observer* o : event_observers) o->on_event(info, s);
  }
}

// ------------------------------------------------------------------------------------
// sampling and the loop
// ------------------------------------------------------------------------------------

Sample Simulation::Impl::synchronise(double at) {
  const std::size_t n = s.size();
  sx.resize(n), sy.resize(n), sz.resize(n), svx.resize(n), svy.resize(n), svz.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    sx[k] = s.x_at(k, at);
    sy[k] = s.y_at(k, at);
    sz[k] = s.z_at(k, at);
    svx[k] = s.p[k].vx;
    svy[k] = s.p[k].vy;
    svz[k] = s.vz_at(k, at);
  }
  Sample out;
  out.t = at;
  out.n = n;
  out.x = sx, out.y = sy, out.z = sz, out.vx = svx, out.vy = svy, out.vz = svz;
  out.floor_z = cfg.box.has_floor() ? cfg.drive->z(at) : 0.0;
  out.floor_vz = cfg.box.has_floor() ? cfg.drive->vz(at) : 0.0;
  out.box = &cfg.box;
  out.drive = &cfg.drive_params;
  out.g = cfg.g;
  return out;
}

namespace {
// Smallest k >= 1 with k * dt > t (the same comparison the loop uses).
std::int64_t first_index_after(double t, double dt) {
  auto k = static_cast<std::int64_t>(std::floor(t / dt));
  if (k < 0) k = 0;
  while (static_cast<double>(k) * dt > t && k > 0) --k;
  while (static_cast<double>(k) * dt <= t) ++k;
  return std::max<std::int64_t>(k, 1);
}
}  // namespace

void SampleClock::refresh_next_sample() {
  next_sample = kInf;
  for (const auto& sp : samplers) next_sample = std::min(next_sample, static_cast<double>(sp.k) * sp.dt);
}

void SampleClock::start(double t) {
  for (auto& sp : samplers) sp.k = first_index_after(t, sp.dt);
  refresh_next_sample();
  check_k = first_index_after(t, check_interval);
  next_check = checking ? static_cast<double>(check_k) * check_interval : kInf;
}

void SampleClock::set_checking(bool on, double interval, bool started, double t) {
  checking = on;
  check_interval = interval > 0 ? interval : 1.0;
  if (started) {
    check_k = first_index_after(t, check_interval);
    next_check = on ? static_cast<double>(check_k) * check_interval : kInf;
  }
}

void Simulation::Impl::start() {
  started = true;
  t_start = t;
  clock.start(t);
  RunInfo info;
  info.scene = &scene;
  info.n_particles = s.size();
  info.box = cfg.box;
  info.drive = cfg.drive_params;
  info.g = cfg.g;
  info.t_start = t;
  info.t_end = t_end_info;
  info.seed = seed;
  info.resumed = resumed;
  const Sample s0 = synchronise(t);
  for (Observer* o : observers) o->on_start(info, s0);
}

void Simulation::Impl::deliver_samples() {
  const Sample smp = synchronise(t);
  for (auto& sp : clock.samplers) {
    if (static_cast<double>(sp.k) * sp.dt == t) {
      sp.obs->on_sample(smp);
      ++sp.k;
    }
  }
  clock.refresh_next_sample();
}

namespace {
// Starting an event's loads early (Prefetcher) pays where the engine's data exceed a core's
// L2 cache; where they fit, it costs a few percent (bench/results/granular_engine.md).
bool prefetch_pays(EngineTuning::Prefetch p, std::size_t engine_bytes) {
  if (p != EngineTuning::Prefetch::Auto) return p == EngineTuning::Prefetch::On;
  const long l2 = sysconf(_SC_LEVEL2_CACHE_SIZE);
  return engine_bytes > static_cast<std::size_t>(l2 > 0 ? l2 : 1L << 20);
}
}  // namespace

Simulation::Stop Simulation::run_until(double t_end) {
  Impl& m = *impl_;
  if (!m.started) {
    m.start();
    m.prefetch.set_on(prefetch_pays(m.cfg.tuning.prefetch, memory_bytes()));
  }
  if (t_end < m.t) t_end = m.t;
  std::uint32_t polls = 0;
  while (true) {
    const std::int32_t i = m.queue.top();
    const double te = m.queue.top_time();
    const double aux = m.clock.next();
    if (te <= t_end && te <= aux) {
      m.process(i, te);
      m.t = te;
      if ((++polls & 255u) == 0 && interrupted()) return Stop::Interrupted;
      continue;
    }
    if (aux <= t_end) {
      m.t = aux;
      if (m.clock.next_check == aux) {
        m.check_all(aux);
        ++m.clock.check_k;
        m.clock.next_check = static_cast<double>(m.clock.check_k) * m.clock.check_interval;
      }
      if (m.clock.next_sample == aux) m.deliver_samples();
      continue;
    }
    m.t = t_end;
    return Stop::Reached;
  }
}

// ------------------------------------------------------------------------------------
// the public face
// ------------------------------------------------------------------------------------

Simulation::Simulation(const Scene& scene, const EngineTuning& tuning)
    : impl_(std::make_unique<Impl>(scene, tuning)) {
  impl_->configure();
  impl_->rng.reseed(impl_->seed, 0);
  impl_->initial_state();
  impl_->schedule_all();
  const EnergyBalance e = energy();
  impl_->e_initial = e.kinetic + e.potential;
  impl_->t_end_info = scene.real("run.duration");
  if (scene.boolean("run.check")) set_checking(true, scene.real("run.check_interval"));
}

Simulation::~Simulation() = default;
Simulation::Simulation(Simulation&&) noexcept = default;
Simulation& Simulation::operator=(Simulation&&) noexcept = default;

void Simulation::attach(Observer& obs) {
  Impl& m = *impl_;
  if (m.started) throw std::logic_error("Simulation::attach: attach observers before running");
  m.observers.push_back(&obs);
  const double dt = obs.sample_interval();
  if (dt > 0) m.clock.samplers.push_back({&obs, dt, 1});
  if (obs.wants_events()) m.event_observers.push_back(&obs);
}

void Simulation::place(const std::vector<Placement>& spheres) {
  Impl& m = *impl_;
  if (m.started) throw std::logic_error("Simulation::place: place spheres before running");
  if (spheres.size() != m.s.size())
    throw std::logic_error(fmt::format("Simulation::place: {} spheres for a run of {}",
                                       spheres.size(), m.s.size()));
  for (std::size_t k = 0; k < spheres.size(); ++k) {
    const Placement& q = spheres[k];
    Sphere& p = m.s.p[k];
    m.grid.remove(static_cast<std::int32_t>(k), p.cell);
    p.x = q.x, p.y = q.y, p.z = q.z, p.vx = q.vx, p.vy = q.vy, p.vz = q.vz;
    p.t = m.t;
    p.cell = m.grid.cell_id(m.grid.coord(0, p.x), m.grid.coord(1, p.y), m.grid.coord(2, p.z));
    m.grid.insert(static_cast<std::int32_t>(k), p.cell);
  }
  m.schedule_all();
  m.floor_work = m.dissipated = 0;
  const EnergyBalance e = energy();
  m.e_initial = e.kinetic + e.potential;
}

void Simulation::set_end_time(double t_end) { impl_->t_end_info = t_end; }

void Simulation::finish() {
  Impl& m = *impl_;
  if (!m.started) m.start();
  const Sample smp = m.synchronise(m.t);
  for (Observer* o : m.observers) o->on_finish(smp);
}

double Simulation::time() const { return impl_->t; }
std::size_t Simulation::n_particles() const { return impl_->s.size(); }
const State& Simulation::state() const { return impl_->s; }
Sample Simulation::sample() { return impl_->synchronise(impl_->t); }
const Box& Simulation::box() const { return impl_->cfg.box; }
const DriveParams& Simulation::drive() const { return impl_->cfg.drive_params; }
double Simulation::floor_z(double t) const {
  return impl_->cfg.box.has_floor() ? impl_->cfg.drive->z(t) : 0.0;
}
double Simulation::floor_vz(double t) const {
  return impl_->cfg.box.has_floor() ? impl_->cfg.drive->vz(t) : 0.0;
}
const EventCounts& Simulation::events() const { return impl_->counts; }
std::uint64_t Simulation::seed() const { return impl_->seed; }

EnergyBalance Simulation::energy() const {
  const Impl& m = *impl_;
  const State& s = m.s;
  EnergyBalance e;
  double ke = 0, pe = 0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    const double vz = s.vz_at(k, m.t);
    ke += s.p[k].vx * s.p[k].vx + s.p[k].vy * s.p[k].vy + vz * vz;
    pe += s.z_at(k, m.t);
  }
  e.kinetic = 0.5 * ke;
  e.potential = m.cfg.g * pe;
  e.initial = m.e_initial;
  e.floor_work = m.floor_work;
  e.dissipated = m.dissipated;
  return e;
}

double Simulation::kinetic_temperature() const {
  const Impl& m = *impl_;
  const State& s = m.s;
  const std::size_t n = s.size();
  double mx = 0, my = 0, mz = 0, sq = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double vz = s.vz_at(k, m.t);
    mx += s.p[k].vx, my += s.p[k].vy, mz += vz;
    sq += s.p[k].vx * s.p[k].vx + s.p[k].vy * s.p[k].vy + vz * vz;
  }
  const double dn = static_cast<double>(n);
  mx /= dn, my /= dn, mz /= dn;
  return (sq / dn - (mx * mx + my * my + mz * mz)) / 3.0;
}

void Simulation::set_checking(bool on, double check_interval) {
  impl_->clock.set_checking(on, check_interval, impl_->started, impl_->t);
}

void Simulation::check() const { impl_->check_all(impl_->t); }

std::size_t Simulation::memory_bytes() const {
  const Impl& m = *impl_;
  const std::size_t n = m.s.size();
  std::size_t b = n * sizeof(Sphere);  // State
  b += m.grid.memory_bytes() + m.queue.memory_bytes();
  b += n * sizeof(Pending);
  b += m.sx.capacity() * 6 * sizeof(double);
  return b;
}

}  // namespace lf::granular
