// Checkpoints: the whole engine state (particles, cells, event calendar, cached local
// events, counters, energy bookkeeping, generator) so that a resumed run is bit-identical.
// The calendar is ordered by (time, sphere), so rebuilding it from the stored times pops
// the same sequence; pair predictions break ties by partner index, so rebuilt cell lists
// (in index order) predict the same events.
//
// Format 2 (attribute format_version): every value is found by name, not by position:
// per-sphere arrays are datasets named after the field; the scalars are datasets whose
// attribute `names` lists what each element is; event kinds are stored as codes with
// their names (attribute `codes`), so adding an event kind leaves old checkpoints
// readable. A checkpoint is refused (InputError, exit 2) when a dataset fails its
// checksum (common/h5.cpp), when a field is missing, or when the state breaks an
// invariant: a non-finite value, a sphere through a wall, the floor or another sphere, an
// event scheduled before the checkpoint's time.
#include <bit>
#include <cmath>
#include <map>
#include <cstring>
#include <type_traits>

#include <fmt/format.h>

#include "common/error.hpp"
#include "common/h5.hpp"
#include "granular/observers/h5_vectors.hpp"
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

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ",") + n;
  return out;
}
std::vector<std::string> split(const std::string& text) { return obs_io::split_names(text); }
std::string kind_codes() {
  std::vector<std::string> names;
  for (int k = 0; k < kEventKinds; ++k) names.emplace_back(event_kind_name(static_cast<EventKind>(k)));
  return joined(names);
}

constexpr std::int64_t kCheckpointFormat = 2;

constexpr const char* kRealScalars =
    "t,initial_energy,floor_work,dissipated,last_event_t,rng_spare";
constexpr const char* kIntScalars =
    "same_time_run,rng_s0,rng_s1,rng_s2,rng_s3,rng_have_spare,seed,n_spheres,invalid_events";
constexpr const char* kGrid =
    "cells_x,lo_x,edge_x,length_x,cells_y,lo_y,edge_y,length_y,cells_z,lo_z,edge_z,length_z";

// A named vector of scalars: values by the names in its attribute `names`.
template <class T>
struct Named {
  std::map<std::string, T> value;
  const H5Reader* in;
  std::string path;
  T operator[](const std::string& name) const {
    const auto it = value.find(name);
    if (it == value.end())
      throw InputError(fmt::format("{}: {} has no field '{}'", in->path().string(), path, name));
    return it->second;
  }
};
template <class T>
Named<T> read_named(const H5Reader& in, const std::string& path, std::vector<T> values) {
  Named<T> out{{}, &in, path};
  const auto names = split(in.attr_string(path, "names"));
  if (names.size() != values.size())
    throw InputError(fmt::format("{}: {} holds {} values for {} names", in.path().string(), path,
                                 values.size(), names.size()));
  for (std::size_t k = 0; k < names.size(); ++k) out.value[names[k]] = values[k];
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

  out.attr(group + "/event_kind", "codes", kind_codes());
  out.attr(group + "/local_kind", "codes", kind_codes());

  const auto rs = m.rng.state();
  out.dimension(group + "/scalar_real", 6);
  out.dataset(group + "/real_scalars",
              std::vector<double>{m.t, m.e_initial, m.floor_work, m.dissipated, m.last_event_t, rs.spare},
              {group + "/scalar_real"}, "", "the scalars named by the attribute names");
  out.attr(group + "/real_scalars", "names", std::string(kRealScalars));
  const std::vector<std::int64_t> ints{m.same_time_run, as_i64(rs.s[0]), as_i64(rs.s[1]), as_i64(rs.s[2]),
                                       as_i64(rs.s[3]), rs.have_spare ? 1 : 0, as_i64(m.seed),
                                       static_cast<std::int64_t>(n), as_i64(m.counts.invalid)};
  out.dimension(group + "/scalar_int", ints.size());
  out.dataset(group + "/int_scalars", ints, {group + "/scalar_int"}, "", "the scalars named by the attribute names");
  out.attr(group + "/int_scalars", "names", std::string(kIntScalars));
  std::vector<std::int64_t> counts;
  for (auto c : m.counts.by_kind) counts.push_back(as_i64(c));
  out.dimension(group + "/event_kind_index", counts.size());
  out.dataset(group + "/event_counts", counts, {group + "/event_kind_index"}, "1",
              "events processed since t = 0, by the kinds named in the attribute names");
  out.attr(group + "/event_counts", "names", kind_codes());
  std::vector<double> geo;
  for (int d = 0; d < 3; ++d) geo.insert(geo.end(), {double(m.grid.n[d]), m.grid.lo[d], m.grid.size[d], m.grid.length[d]});
  out.dimension(group + "/grid_value", geo.size());
  out.dataset(group + "/grid", geo, {group + "/grid_value"}, "", "cell grid: per dim cells, lower edge, edge, length");
  out.attr(group + "/grid", "names", std::string(kGrid));
  out.attr(group, "format_version", static_cast<std::int64_t>(kCheckpointFormat));
}

Simulation::Simulation(const Scene& scene, const H5Reader& in, const std::string& group,
                       const EngineTuning& tuning)
    : impl_(std::make_unique<Impl>(scene, tuning)) {
  Impl& m = *impl_;
  m.configure();
  const std::string file = in.path().string();
  if (!in.exists(group)) throw InputError(fmt::format("{}: no checkpoint {}", file, group));
  const double version = in.has_attr(group, "format_version") ? in.attr_real(group, "format_version") : 1.0;
  if (version != static_cast<double>(kCheckpointFormat))
    throw InputError(fmt::format(
        "{}: {} has checkpoint format_version {}; this build reads format_version {} only{}", file, group,
        version, kCheckpointFormat,
        version < kCheckpointFormat ? " (version 1 stored positional fields and rewrote the whole run file): "
                                      "finish that run with the build that wrote it"
                                    : ": resume it with a newer build"));
  const auto ints = read_named(in, group + "/int_scalars", in.integer(group + "/int_scalars"));
  const auto reals = read_named(in, group + "/real_scalars", in.real(group + "/real_scalars"));
  const auto geo = read_named(in, group + "/grid", in.real(group + "/grid"));
  const auto n = static_cast<std::size_t>(ints["n_spheres"]);
  if (n != m.s.size())
    throw InputError(fmt::format("{}: the checkpoint holds {} spheres but the scene makes {}", file, n, m.s.size()));
  auto real = [&](const std::string& name, std::vector<double>& v) {
    v = in.real(group + "/" + name);
    if (v.size() != n) throw InputError(fmt::format("{}: {}/{} has the wrong size", file, group, name));
  };
  auto integer = [&](const std::string& name) {
    auto v = in.integer(group + "/" + name);
    if (v.size() != n) throw InputError(fmt::format("{}: {}/{} has the wrong size", file, group, name));
    return v;
  };
  auto finite = [&](const char* name, std::size_t k, double v) {
    if (!std::isfinite(v))
      throw InputError(fmt::format("{}: {}/{} of sphere {} is {}: refused (damaged checkpoint)", file, group,
                                   name, k, v));
  };
  {
    std::vector<double> col;
    for (auto [name, field] : {std::pair{"x", &Sphere::x}, {"y", &Sphere::y}, {"z", &Sphere::z},
                               {"vx", &Sphere::vx}, {"vy", &Sphere::vy}, {"vz", &Sphere::vz},
                               {"t", &Sphere::t}}) {
      real(name, col);
      for (std::size_t k = 0; k < n; ++k) {
        finite(name, k, col[k]);
        m.s.p[k].*field = col[k];
      }
    }
  }
  m.ev.assign(n, Pending{});
  std::vector<double> col;
  real("last_collision", col);
  for (std::size_t k = 0; k < n; ++k) m.ev[k].last_collision = col[k];
  const auto cnt = integer("counter");
  for (std::size_t k = 0; k < n; ++k) m.s.p[k].counter = static_cast<std::uint32_t>(cnt[k]);
  const char* axis = "xyz";
  for (int d = 0; d < 3; ++d) {
    const std::string a(1, axis[d]);
    const double cells = geo["cells_" + a];
    if (!(cells >= 1 && cells <= 1e9))
      throw InputError(fmt::format("{}: {}/grid cells_{} is {}, outside [1, 1e9]", file, group, a, cells));
    m.grid.n[d] = static_cast<int>(cells);
    m.grid.lo[d] = geo["lo_" + a];
    m.grid.size[d] = geo["edge_" + a];
    m.grid.length[d] = geo["length_" + a];
  }
  m.grid.setup(n);
  const auto cx = integer("cell_x"), cy = integer("cell_y"), cz = integer("cell_z");
  // indices into arrays must be in range (a damaged file must not crash the run)
  auto within = [&](const char* name, std::size_t k, std::int64_t v, std::int64_t end) {
    if (v < 0 || v >= end)
      throw InputError(fmt::format("{}: {}/{} of sphere {} is {}, outside [0, {})", file, group, name, k, v, end));
  };
  for (std::size_t k = 0; k < n; ++k) {
    within("cell_x", k, cx[k], m.grid.n[0]);
    within("cell_y", k, cy[k], m.grid.n[1]);
    within("cell_z", k, cz[k], m.grid.n[2]);
    m.s.p[k].cell = m.grid.cell_id(static_cast<int>(cx[k]), static_cast<int>(cy[k]), static_cast<int>(cz[k]));
    m.grid.insert(static_cast<std::int32_t>(k), m.s.p[k].cell);
  }
  // event kinds by name: the file's codes mapped onto this build's
  auto kind_map = [&](const std::string& dataset) {
    const auto names = split(in.attr_string(group + "/" + dataset, "codes"));
    std::vector<std::int64_t> to(names.size(), -1);
    for (std::size_t c = 0; c < names.size(); ++c)
      for (int k = 0; k < kEventKinds; ++k)
        if (names[c] == event_kind_name(static_cast<EventKind>(k))) to[c] = k;
    return to;
  };
  const auto kind_of = kind_map("event_kind"), lkind_of = kind_map("local_kind");
  auto mapped = [&](const char* name, const std::vector<std::int64_t>& map, std::size_t k, std::int64_t code) {
    within(name, k, code, static_cast<std::int64_t>(map.size()));
    if (map[static_cast<std::size_t>(code)] < 0)
      throw InputError(fmt::format("{}: {}/{} of sphere {} is an event kind this build does not know", file,
                                   group, name, k));
    return map[static_cast<std::size_t>(code)];
  };
  const double t_ckpt = reals["t"];
  if (!std::isfinite(t_ckpt)) throw InputError(fmt::format("{}: {}/real_scalars t is {}", file, group, t_ckpt));
  const double t_tol = 1e-9 * std::max(1.0, std::abs(t_ckpt));
  std::vector<double> times;
  real("event_time", times);
  real("local_time", col);
  for (std::size_t k = 0; k < n; ++k) m.ev[k].loc_time = col[k];
  const auto kinds = integer("event_kind"), partners = integer("event_partner"),
             counts = integer("event_count"), lkinds = integer("local_kind");
  for (std::size_t k = 0; k < n; ++k) {
    const std::int64_t kind = mapped("event_kind", kind_of, k, kinds[k]);
    const std::int64_t lkind = mapped("local_kind", lkind_of, k, lkinds[k]);
    if (kind == static_cast<std::int64_t>(EventKind::Pair))
      within("event_partner", k, partners[k], static_cast<std::int64_t>(n));
    if (kind == static_cast<std::int64_t>(EventKind::Cell)) within("event_partner", k, partners[k], 6);
    if (!(times[k] >= t_ckpt - t_tol))
      throw InputError(fmt::format("{}: {}/event_time of sphere {} is {:.17g}, before the checkpoint's time "
                                   "{:.17g}: refused (damaged checkpoint)", file, group, k, times[k], t_ckpt));
    if (!(m.s.p[k].t <= t_ckpt + t_tol))
      throw InputError(fmt::format("{}: {}/t of sphere {} is {:.17g}, after the checkpoint's time {:.17g}: "
                                   "refused (damaged checkpoint)", file, group, k, m.s.p[k].t, t_ckpt));
    m.ev[k].kind = static_cast<EventKind>(kind);
    m.ev[k].partner = static_cast<std::int32_t>(partners[k]);
    m.ev[k].count = static_cast<std::uint32_t>(counts[k]);
    m.ev[k].loc_kind = static_cast<EventKind>(lkind);
  }
  m.queue.init(n, times.data());
  m.t = t_ckpt, m.e_initial = reals["initial_energy"], m.floor_work = reals["floor_work"];
  m.dissipated = reals["dissipated"];
  m.last_event_t = reals["last_event_t"];
  Rng::State rs;
  rs.spare = reals["rng_spare"];
  m.same_time_run = ints["same_time_run"];
  for (int w = 0; w < 4; ++w) rs.s[w] = as_u64(ints["rng_s" + std::to_string(w)]);
  rs.have_spare = ints["rng_have_spare"] != 0;
  m.rng.set_state(rs);
  m.seed = as_u64(ints["seed"]);
  m.counts.invalid = as_u64(ints["invalid_events"]);
  {
    const auto ec = in.integer(group + "/event_counts");
    const auto names = split(in.attr_string(group + "/event_counts", "names"));
    if (ec.size() != names.size())
      throw InputError(fmt::format("{}: {}/event_counts holds {} values for {} names", file, group, ec.size(),
                                   names.size()));
    m.counts.by_kind.fill(0);  // a kind the file does not name has not happened
    for (std::size_t c = 0; c < names.size(); ++c) {
      int k = 0;
      while (k < kEventKinds && names[c] != event_kind_name(static_cast<EventKind>(k))) ++k;
      if (k == kEventKinds)
        throw InputError(fmt::format("{}: {}/event_counts names the event kind '{}', which this build does not know",
                                     file, group, names[c]));
      m.counts.by_kind[k] = as_u64(ec[c]);
    }
  }
  // the state must be one an exact run can reach: no overlap, nothing through a wall or
  // the floor, every sphere in its cell (the checking mode's test, at the checkpoint)
  try {
    for (std::size_t k = 0; k < n; ++k) m.check_sphere(static_cast<std::int32_t>(k), t_ckpt);
  } catch (const RunError& e) {
    throw InputError(fmt::format("{}: {} breaks an invariant of the state, refused ({})", file, group, e.what()));
  }
  m.resumed = true;
  m.t_end_info = scene.real("run.duration");
  if (scene.boolean("run.check")) set_checking(true, scene.real("run.check_interval"));
}

}  // namespace lf::granular
