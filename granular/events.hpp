#pragma once
// Event kinds of the hard-sphere engine and their counts.
#include <array>
#include <cstdint>
#include <string_view>

namespace lf::granular {

// What a scheduled event is. Collisions change velocities; the others are bookkeeping.
enum class EventKind : std::uint8_t {
  Pair = 0,      // two spheres touch (restitution + TC model)
  WallX = 1,     // a sphere hits an x wall (elastic for ebc, r_w for dbc)
  WallY = 2,     // a sphere hits a y wall (the same)
  Floor = 3,     // a sphere hits the (moving) floor
  Cell = 4,      // a sphere crosses a cell face (and, where periodic, wraps)
  Recheck = 5,   // the floor search stopped at a horizon: predict again from there
  None = 6,      // nothing scheduled (a sphere that will never meet anything)
  WallZ = 7,     // a sphere hits a wall above the floor (the lid)
};
inline constexpr int kEventKinds = 8;

inline constexpr std::string_view event_kind_name(EventKind k) {
  constexpr std::array<std::string_view, kEventKinds> names{
      "pair", "wall_x", "wall_y", "floor", "cell", "recheck", "none", "wall_z"};
  return names[static_cast<int>(k)];
}

// Per sphere, what the event loop keeps besides its trajectory: the scheduled event, the
// cached local (floor/wall) event and the TC clock. One 32-byte record, so that an event
// brings one cache line per sphere where six arrays brought six (in the wide bed most of
// them come from outside the L2 cache).
struct alignas(32) Pending {
  double loc_time;         // cached floor/wall/recheck event: valid until the trajectory changes
  double last_collision;   // time of the sphere's last collision (TC model)
  std::int32_t partner;    // pair: partner; cell: 2 * dim + (up ? 1 : 0)
  std::uint32_t count;     // pair: the partner's counter when predicted
  EventKind kind;          // the scheduled event
  EventKind loc_kind;      // the cached local event's kind
};
static_assert(sizeof(Pending) == 32, "two records per cache line");

inline constexpr bool is_collision(EventKind k) {
  return k == EventKind::Pair || k == EventKind::WallX || k == EventKind::WallY ||
         k == EventKind::WallZ || k == EventKind::Floor;
}

// Events processed, by kind, plus the stale ones discarded (partner changed meanwhile).
struct EventCounts {
  std::array<std::uint64_t, kEventKinds> by_kind{};
  std::uint64_t invalid = 0;
  std::uint64_t of(EventKind k) const { return by_kind[static_cast<int>(k)]; }
  // pair + wall + floor collisions (the "collisions" of the speed targets)
  std::uint64_t collisions() const {
    return of(EventKind::Pair) + of(EventKind::WallX) + of(EventKind::WallY) +
           of(EventKind::WallZ) + of(EventKind::Floor);
  }
  // every valid event (collisions + cell crossings + rechecks)
  std::uint64_t total() const {
    std::uint64_t s = 0;
    for (auto c : by_kind) s += c;
    return s;
  }
};

}  // namespace lf::granular
