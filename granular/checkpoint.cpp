// Checkpoints: the whole engine state (particles, cells, event calendar, cached local
// events, counters, energy bookkeeping, generator) so that a resumed run is bit-identical.
// The calendar is ordered by (time, sphere), so rebuilding it from the stored times pops
// the same sequence; pair predictions break ties by partner index, so rebuilt cell lists
// (in index order) predict the same events.
#include <bit>
#include <cstring>
#include <type_traits>

#include <fmt/format.h>

#include "common/error.hpp"
#include "common/h5.hpp"
#include "granular/simulation_impl.hpp"

namespace lf::granular {

namespace {

std::int64_t as_i64(std::uint64_t u) { return std::bit_cast<std::int64_t>(u); }
std::uint64_t as_u64(std::int64_t i) { return std::bit_cast<std::uint64_t>(i); }

template <class T>
std::vector<std::int64_t> to_i64(const std::vector<T>& v) {
  std::vector<std::int64_t> out(v.size());
  for (std::size_t k = 0; k < v.size(); ++k) out[k] = static_cast<std::int64_t>(v[k]);
  return out;
}

}  // namespace

void Simulation::save_checkpoint(H5Writer& out, const std::string& group) const {
  const Impl& m = *impl_;
  const std::size_t n = m.s.size();
  out.group(group);
  const std::string dim = group + "/sphere";
  out.dimension(dim, n);
  auto real = [&](const std::string& name, const std::vector<double>& v, const std::string& doc) {
    out.dataset(group + "/" + name, v, {dim}, "", doc);
  };
  auto integer = [&](const std::string& name, const std::vector<std::int64_t>& v, const std::string& doc) {
    out.dataset(group + "/" + name, v, {dim}, "", doc);
  };
  real("x", m.s.column(&Sphere::x), "x at the sphere's own time");
  real("y", m.s.column(&Sphere::y), "y at the sphere's own time");
  real("z", m.s.column(&Sphere::z), "z at the sphere's own time");
  real("vx", m.s.column(&Sphere::vx), "v_x at the sphere's own time");
  real("vy", m.s.column(&Sphere::vy), "v_y at the sphere's own time");
  real("vz", m.s.column(&Sphere::vz), "v_z at the sphere's own time");
  real("t", m.s.column(&Sphere::t), "the sphere's own time");
  auto column = [&](auto field) {
    std::vector<std::remove_cvref_t<decltype(m.ev[0].*field)>> v(n);
    for (std::size_t k = 0; k < n; ++k) v[k] = m.ev[k].*field;
    return v;
  };
  real("last_collision", column(&Pending::last_collision), "time of the sphere's last collision (TC model)");
  integer("counter", to_i64(m.s.column(&Sphere::counter)), "collisions of the sphere (invalidation counter)");
  {
    std::vector<std::int64_t> cell[3];
    for (auto& c : cell) c.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      const auto c = m.grid.coords(m.s.p[k].cell);
      for (int d = 0; d < 3; ++d) cell[d][k] = c[d];
    }
    integer("cell_x", cell[0], "cell coordinate x");
    integer("cell_y", cell[1], "cell coordinate y");
    integer("cell_z", cell[2], "cell coordinate z");
  }
  std::vector<double> times(n);
  std::vector<std::int64_t> kinds(n), lkinds(n);
  for (std::size_t k = 0; k < n; ++k) {
    times[k] = m.queue.time(static_cast<std::int32_t>(k));
    kinds[k] = static_cast<std::int64_t>(m.ev[k].kind);
    lkinds[k] = static_cast<std::int64_t>(m.ev[k].loc_kind);
  }
  real("event_time", times, "time of the sphere's scheduled event");
  integer("event_kind", kinds, "kind of the scheduled event (EventKind)");
  integer("event_partner", to_i64(column(&Pending::partner)), "partner (pair) or face code (cell)");
  integer("event_count", to_i64(column(&Pending::count)), "partner's counter when the pair event was predicted");
  real("local_time", column(&Pending::loc_time), "cached floor/wall event time");
  integer("local_kind", lkinds, "cached floor/wall event kind");

  const auto rs = m.rng.state();
  out.dimension(group + "/scalar_real", 6);
  out.dataset(group + "/scalars_real",
              std::vector<double>{m.t, m.e_initial, m.floor_work, m.dissipated, m.last_event_t, rs.spare},
              {group + "/scalar_real"}, "",
              "t, initial energy, floor work, dissipated, last event time, generator spare");
  std::vector<std::int64_t> ints{m.same_time_run, as_i64(rs.s[0]), as_i64(rs.s[1]), as_i64(rs.s[2]),
                                 as_i64(rs.s[3]), rs.have_spare ? 1 : 0, as_i64(m.seed),
                                 static_cast<std::int64_t>(n), as_i64(m.counts.invalid)};
  for (auto c : m.counts.by_kind) ints.push_back(as_i64(c));
  out.dimension(group + "/scalar_int", ints.size());
  out.dataset(group + "/scalars_int", ints, {group + "/scalar_int"}, "",
              "same-time run, generator state (4), spare flag, seed, N, invalid, counts by kind");
  std::vector<double> geo;
  for (int d = 0; d < 3; ++d) geo.insert(geo.end(), {double(m.grid.n[d]), m.grid.lo[d], m.grid.size[d], m.grid.length[d]});
  out.dimension(group + "/grid_value", geo.size());
  out.dataset(group + "/grid", geo, {group + "/grid_value"}, "", "per dim: cells, lower edge, edge, length");
}

Simulation::Simulation(const Scene& scene, const H5Reader& in, const std::string& group,
                       const EngineTuning& tuning)
    : impl_(std::make_unique<Impl>(scene, tuning)) {
  Impl& m = *impl_;
  m.configure();
  const auto ints = in.integer(group + "/scalars_int");
  const auto reals = in.real(group + "/scalars_real");
  const auto geo = in.real(group + "/grid");
  const std::size_t kinds_stored = ints.size() - 9;  // 7 before the lid's wall_z events
  if (ints.size() < 9 + 7 || kinds_stored > kEventKinds || reals.size() != 6 || geo.size() != 12)
    throw InputError(fmt::format("{}: {} is not a granular checkpoint", in.path().string(), group));
  const auto n = static_cast<std::size_t>(ints[7]);
  if (n != m.s.size())
    throw InputError(fmt::format("{}: the checkpoint holds {} spheres but the scene makes {}",
                                 in.path().string(), n, m.s.size()));
  auto real = [&](const std::string& name, std::vector<double>& v) {
    v = in.real(group + "/" + name);
    if (v.size() != n) throw InputError(fmt::format("{}: {}/{} has the wrong size", in.path().string(), group, name));
  };
  auto integer = [&](const std::string& name) {
    auto v = in.integer(group + "/" + name);
    if (v.size() != n) throw InputError(fmt::format("{}: {}/{} has the wrong size", in.path().string(), group, name));
    return v;
  };
  {
    std::vector<double> col;
    for (auto [name, field] : {std::pair{"x", &Sphere::x}, {"y", &Sphere::y}, {"z", &Sphere::z},
                               {"vx", &Sphere::vx}, {"vy", &Sphere::vy}, {"vz", &Sphere::vz},
                               {"t", &Sphere::t}}) {
      real(name, col);
      for (std::size_t k = 0; k < n; ++k) m.s.p[k].*field = col[k];
    }
  }
  m.ev.assign(n, Pending{});
  std::vector<double> col;
  real("last_collision", col);
  for (std::size_t k = 0; k < n; ++k) m.ev[k].last_collision = col[k];
  const auto cnt = integer("counter");
  for (std::size_t k = 0; k < n; ++k) m.s.p[k].counter = static_cast<std::uint32_t>(cnt[k]);
  for (int d = 0; d < 3; ++d) {
    m.grid.n[d] = static_cast<int>(geo[4 * d]);
    m.grid.lo[d] = geo[4 * d + 1];
    m.grid.size[d] = geo[4 * d + 2];
    m.grid.length[d] = geo[4 * d + 3];
  }
  m.grid.setup(n);
  const auto cx = integer("cell_x"), cy = integer("cell_y"), cz = integer("cell_z");
  // indices into arrays must be in range (a damaged file must not crash the run)
  auto within = [&](const char* name, std::size_t k, std::int64_t v, std::int64_t end) {
    if (v < 0 || v >= end)
      throw InputError(fmt::format("{}: {}/{} of sphere {} is {}, outside [0, {})",
                                   in.path().string(), group, name, k, v, end));
  };
  for (std::size_t k = 0; k < n; ++k) {
    within("cell_x", k, cx[k], m.grid.n[0]);
    within("cell_y", k, cy[k], m.grid.n[1]);
    within("cell_z", k, cz[k], m.grid.n[2]);
    m.s.p[k].cell = m.grid.cell_id(static_cast<int>(cx[k]), static_cast<int>(cy[k]), static_cast<int>(cz[k]));
    m.grid.insert(static_cast<std::int32_t>(k), m.s.p[k].cell);
  }
  std::vector<double> times;
  real("event_time", times);
  real("local_time", col);
  for (std::size_t k = 0; k < n; ++k) m.ev[k].loc_time = col[k];
  const auto kinds = integer("event_kind"), partners = integer("event_partner"),
             counts = integer("event_count"), lkinds = integer("local_kind");
  for (std::size_t k = 0; k < n; ++k) {
    within("event_kind", k, kinds[k], kEventKinds);
    within("local_kind", k, lkinds[k], kEventKinds);
    if (kinds[k] == static_cast<std::int64_t>(EventKind::Pair))
      within("event_partner", k, partners[k], static_cast<std::int64_t>(n));
    if (kinds[k] == static_cast<std::int64_t>(EventKind::Cell)) within("event_partner", k, partners[k], 6);
    m.ev[k].kind = static_cast<EventKind>(kinds[k]);
    m.ev[k].partner = static_cast<std::int32_t>(partners[k]);
    m.ev[k].count = static_cast<std::uint32_t>(counts[k]);
    m.ev[k].loc_kind = static_cast<EventKind>(lkinds[k]);
  }
  m.queue.init(n, times.data());
  m.t = reals[0], m.e_initial = reals[1], m.floor_work = reals[2], m.dissipated = reals[3];
  m.last_event_t = reals[4];
  Rng::State rs;
  rs.spare = reals[5];
  m.same_time_run = ints[0];
  for (int w = 0; w < 4; ++w) rs.s[w] = as_u64(ints[1 + w]);
  rs.have_spare = ints[5] != 0;
  m.rng.set_state(rs);
  m.seed = as_u64(ints[6]);
  m.counts.invalid = as_u64(ints[8]);
  for (std::size_t k = 0; k < kinds_stored; ++k) m.counts.by_kind[k] = as_u64(ints[9 + k]);
  m.resumed = true;
  m.t_end_info = scene.real("run.duration");
  if (scene.boolean("run.check")) set_checking(true, scene.real("run.check_interval"));
}

}  // namespace lf::granular
