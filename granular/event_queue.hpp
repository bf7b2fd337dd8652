#pragma once
// The event calendar: one entry per sphere (its earliest scheduled event), popped in the
// order of (time, sphere). The total order makes the processing order independent of how
// the calendar is arranged, so one rebuilt from a checkpoint pops the same sequence.
//
// Arrangement (after the calendar of Smallenburg's EDMD, a sorted structure for the near
// future and unsorted lists beyond; the idea goes back to Brown's calendar queues): time is
// cut into buckets of width w. The spheres of the current bucket sit in a small sorted
// heap (near_heap.hpp); those of the next M - 1 buckets in one unsorted, doubly linked list
// per bucket (a ring of M lists); later ones, and +inf, in an overflow list. Most updates
// move the popped sphere from the heap to a list, O(1), so the cost per event no longer
// grows with log N, and the part that is sorted stays small enough for the L1 cache (the
// 4-ary heap of all spheres it replaced sifted through seven levels for 24000 spheres, the
// lower ones out of cache). When the current bucket runs dry, the next non-empty one is poured
// into the heap; when the ring runs dry, a new window starts at the earliest overflow
// entry, and w is set again from the event rate seen (about kPerBucket events per bucket).
// None of this changes the order: the heap holds exactly the entries whose bucket index is
// at most the current one, and a bucket index is a monotone function of the time.
// Nothing allocates after init().
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "granular/near_heap.hpp"

namespace lf::granular {

class EventQueue {
 public:
  // The heap points into nodes_: a copy would write into the original's nodes. A move keeps
  // the vector's buffer, so the pointer stays right.
  EventQueue() = default;
  EventQueue(const EventQueue&) = delete;
  EventQueue& operator=(const EventQueue&) = delete;
  EventQueue(EventQueue&&) noexcept = default;
  EventQueue& operator=(EventQueue&&) noexcept = default;

  void init(std::size_t n, const double* times) {
    std::size_t m = 64;
    while (m < 2 * n / kPerBucket) m <<= 1;  // the ring spans about twice a sphere's interval
    ring_ = static_cast<std::int32_t>(m);
    mask_ = static_cast<std::int64_t>(m) - 1;
    head_.assign(m + 1, -1);  // [ring_] is the overflow list
    nodes_.assign(n, QueueNode{0.0, -1, -1, 0});
    heap_.init(n, nodes_.data());
    ring_count_ = 0;
    cur_ = -kInf, win_end_ = -kInf;  // everything into the overflow list first
    double t_min = kInf, sum = 0;
    std::size_t finite = 0;
    for (std::size_t k = 0; k < n; ++k) {
      nodes_[k].t = times[k];
      link(static_cast<std::int32_t>(k), ring_);
      if (std::isfinite(times[k])) t_min = std::min(t_min, times[k]), sum += times[k], ++finite;
    }
    // first width: each sphere's event is about its mean residual time ahead, so events
    // come at a rate of finite / residual
    const double residual = finite ? sum / static_cast<double>(finite) - t_min : 0.0;
    set_width(residual > 0 ? kPerBucket * residual / static_cast<double>(finite) : 1.0);
    entered_ = 0;
    span_start_ = t_min;
    rewindow();
  }
  std::int32_t top() const { return heap_.top(); }
  double top_time() const { return heap_.top_time(); }
  double time(std::int32_t k) const { return nodes_[k].t; }
  // Start loading sphere k's node for an update to come (where the calendar does not fit
  // the cache, the update would otherwise begin by waiting for it).
  void prefetch(std::int32_t k) const { __builtin_prefetch(&nodes_[k], 1); }
  // Spheres whose events come soon, for prefetching: c = 0 .. kSoon - 1 gives the near
  // heap's first row, where the next event is unless the current one schedules an earlier
  // one (about four times in five in the beds); an index >= N where there are fewer.
  static constexpr int kSoon = 4;
  std::int32_t soon(int c) const { return heap_.first_row(c + 1); }
  bool empty() const { return nodes_.empty(); }
  void update(std::int32_t k, double t) {
    QueueNode& nd = nodes_[k];
    const double b = bucket(t);
    if (nd.where >= 0) {
      nd.t = t;
      if (b <= cur_) {  // stays in the current bucket (then the heap is not empty)
        heap_.update(k);
        return;
      }
      heap_.erase(k);
      link(k, list_of(b));
    } else {
      unlink(k);
      nd.t = t;
      place(k, b);
    }
    if (heap_.empty()) refill();
  }
  std::size_t memory_bytes() const {
    return nodes_.size() * sizeof(QueueNode) + heap_.memory_bytes() +
           head_.size() * sizeof(std::int32_t);
  }

 private:
  static constexpr std::size_t kPerBucket = 16;
  static constexpr double kInf = std::numeric_limits<double>::infinity();

  void set_width(double w) {
    w_ = w;
    inv_w_ = 1.0 / w;
  }
  double bucket(double t) const { return std::floor(t * inv_w_); }  // +inf stays +inf
  // the list of a bucket after the current one: its ring slot, or the overflow list
  std::int32_t list_of(double b) const {
    return b < win_end_ ? static_cast<std::int32_t>(static_cast<std::int64_t>(b) & mask_) : ring_;
  }
  void place(std::int32_t k, double b) {
    if (b <= cur_) {
      heap_.insert(k);
      ++entered_;
    } else {
      link(k, list_of(b));
    }
  }
  void link(std::int32_t k, std::int32_t s) {
    QueueNode& nd = nodes_[k];
    const std::int32_t h = head_[s];
    nd.prev = -1, nd.next = h, nd.where = -s - 1;
    if (h >= 0) nodes_[h].prev = k;
    head_[s] = k;
    ring_count_ += s < ring_;
  }
  void unlink(std::int32_t k) {
    const QueueNode& nd = nodes_[k];
    const std::int32_t s = -nd.where - 1;
    if (nd.prev >= 0)
      nodes_[nd.prev].next = nd.next;
    else
      head_[s] = nd.next;
    if (nd.next >= 0) nodes_[nd.next].prev = nd.prev;
    ring_count_ -= s < ring_;
  }
  // The heap ran dry: pour in the next non-empty bucket (or start a new window).
  void refill() {
    while (heap_.empty()) {
      if (ring_count_ > 0) {
        cur_ += 1.0;
        const auto s = static_cast<std::int32_t>(static_cast<std::int64_t>(cur_) & mask_);
        for (std::int32_t k = head_[s]; k >= 0;) {
          const std::int32_t next = nodes_[k].next;
          heap_.insert(k);
          --ring_count_, ++entered_;
          k = next;
        }
        head_[s] = -1;
      } else if (head_[ring_] >= 0) {
        rewindow();
      } else {
        return;  // no entries at all
      }
    }
  }
  // Heap and ring are empty: the window starts again at the earliest overflow entry. The
  // width is set again from the events that entered the heap since it was last set, once
  // there are enough of them to say.
  void rewindow() {
    double t_min = kInf;
    for (std::int32_t k = head_[ring_]; k >= 0; k = nodes_[k].next) t_min = std::min(t_min, nodes_[k].t);
    if (!std::isfinite(span_start_)) span_start_ = t_min;  // (began with every time at +inf)
    const double span = t_min - span_start_;
    if (entered_ >= static_cast<std::int64_t>(ring_) && span > 0 && std::isfinite(span)) {
      set_width(static_cast<double>(kPerBucket) * span / static_cast<double>(entered_));
      entered_ = 0;
      span_start_ = t_min;
    }
    // Bucket indices must stay exact integers (below 2^53, or cur_ + 1 would not advance):
    // no width finer than 2^-40 of the time, far below any event rate a run can have.
    if (std::isfinite(t_min) && w_ < std::abs(t_min) * 0x1p-40) set_width(std::abs(t_min) * 0x1p-40);
    cur_ = bucket(t_min);
    win_end_ = cur_ + static_cast<double>(ring_);
    std::int32_t k = head_[ring_];
    head_[ring_] = -1;
    while (k >= 0) {
      const std::int32_t next = nodes_[k].next;
      place(k, bucket(nodes_[k].t));
      k = next;
    }
  }

  std::vector<QueueNode> nodes_;
  NearHeap heap_;
  std::vector<std::int32_t> head_;  // first sphere of each ring list, then of the overflow
  std::int32_t ring_ = 64;
  std::int64_t mask_ = 63;
  std::int32_t ring_count_ = 0;  // entries in the ring lists
  double w_ = 1, inv_w_ = 1;
  double cur_ = 0;      // bucket index of the heap's entries (those with index <= cur_)
  double win_end_ = 0;  // ring: indices in (cur_, win_end_); overflow: the rest
  std::int64_t entered_ = 0;  // entries that joined the heap since the width was set
  double span_start_ = 0;     // the earliest event time when it was set
};

}  // namespace lf::granular
