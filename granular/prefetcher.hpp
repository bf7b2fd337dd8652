#pragma once
// Early loads, for beds whose data exceed a core's L2 cache (EngineTuning::prefetch). An
// event starts at once the loads that would otherwise each wait for memory in turn: its
// spheres' calendar nodes and bookkeeping, the records and bookkeeping of the spheres of
// the next few events, and its candidates, gathered from the cells with their records
// requested (the event's sphere at its start, the partner's when it is known). The records
// then arrive during the collision and the other scan. It changes nothing but speed.
//
// Two hooks, called by the event loop: event_starts() and partner_known(). The pair scan
// takes a sphere's gathered list through gathered(), which holds only within one event and
// only for the cell it was gathered in (a list of another cell is never used).
#include <cassert>
#include <cstdint>
#include <vector>

#include "granular/cells.hpp"
#include "granular/event_queue.hpp"
#include "granular/events.hpp"
#include "granular/pair_test.hpp"
#include "granular/state.hpp"

namespace lf::granular {

class Prefetcher {
 public:
  static constexpr int kMaxCandidates = 256;  // more: not gathered early (the scan gathers)
  struct Gathered {
    std::vector<std::int32_t> cand = std::vector<std::int32_t>(kMaxCandidates + 8);
    std::int32_t sphere = -1;  // whose candidates cand holds, -1
    std::int32_t cell = -1;    // the cell they were gathered around
    int n = 0;
  };

  bool on() const { return on_; }
  void set_on(bool on) { on_ = on; }

  // Sphere i's event begins (called before the event reads i's bookkeeping, so that the
  // next events' loads start before that one may have to wait for memory).
  void event_starts(std::int32_t i, const EventQueue& queue, const std::vector<Pending>& ev,
                    const State& s, const CellGrid& grid, ScanLevel level) {
    if (!on_) return;
    fetch_soon(i, queue, ev, s);
    const EventKind kind = ev[i].kind;
    slot_[0].sphere = slot_[1].sphere = -1;
    // every kind but a crossing scans i in the cell it is in now (a stale pair too)
    if (kind != EventKind::Cell && kind != EventKind::None) collect(slot_[1], i, s, grid, level);
  }
  // The pair event's partner j is known (i's candidates were gathered at the start).
  void partner_known(std::int32_t j, const EventQueue& queue, const std::vector<Pending>& ev,
                     const State& s, const CellGrid& grid, ScanLevel level) {
    if (!on_) return;
    queue.prefetch(j);
    __builtin_prefetch(&ev[j]);  // its TC clock sets the restitution: the scans wait for it
    collect(slot_[0], j, s, grid, level);
  }
  // Sphere i's candidates in cell `cell` if gathered in this event (then used up), else null.
  Gathered* gathered(std::int32_t i, std::int32_t cell) {
    Gathered* g = slot_[0].sphere == i ? &slot_[0] : slot_[1].sphere == i ? &slot_[1] : nullptr;
    if (!g) return nullptr;
    g->sphere = -1;
    // A list holds for the cell it was gathered around: an event kind that moved the
    // sphere to another cell since must not use it (none does; this keeps a new one honest).
    assert(g->cell == cell);
    return g->cell == cell ? g : nullptr;
  }

 private:
  // Sphere i's calendar node for its update to come, and the records and bookkeeping of
  // the calendar's next entries, an event ahead.
  static void fetch_soon(std::int32_t i, const EventQueue& queue, const std::vector<Pending>& ev,
                         const State& s) {
    queue.prefetch(i);
    const auto n = static_cast<std::int32_t>(ev.size());
    for (int c = 0; c < EventQueue::kSoon; ++c) {
      const std::int32_t k = queue.soon(c);
      if (k < n) {
        __builtin_prefetch(&ev[k]);
        __builtin_prefetch(&s.p[k]);
      }
    }
  }
  // j's candidates from the 27 cells around it, their records requested (pair_prediction.cpp)
  static void collect(Gathered& slot, std::int32_t j, const State& s, const CellGrid& grid,
                     ScanLevel level);

  bool on_ = false;
  Gathered slot_[2];  // [0]: a pair's partner, [1]: the event's sphere
};

}  // namespace lf::granular
