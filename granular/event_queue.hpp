#pragma once
// The event calendar: one entry per sphere (its earliest scheduled event), an indexed
// binary min-heap ordered by (time, sphere). The total order makes the processing order
// independent of the heap's shape, so a calendar rebuilt from a checkpoint pops the same
// sequence. update() moves an entry up or down in O(log N); nothing allocates after init.
// Each heap slot holds its time next to its sphere, so sifting compares without chasing
// an index into a separate time array. A sentinel slot after the last (time +inf, index
// max: after every entry) lets the sift pick the smaller child without a bounds branch,
// and the pick is arithmetic, not a jump: it is as likely left as right.
#include <cstdint>
#include <limits>
#include <vector>

namespace lf::granular {

class EventQueue {
 public:
  void init(std::size_t n, const double* times) {
    heap_.resize(n + 1);
    pos_.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      heap_[k] = Entry{times[k], static_cast<std::int32_t>(k)};
      pos_[k] = static_cast<std::int32_t>(k);
    }
    heap_[n] = Entry{std::numeric_limits<double>::infinity(),
                     std::numeric_limits<std::int32_t>::max()};
    for (std::size_t k = n / 2; k-- > 0;) down(static_cast<std::int32_t>(k), heap_[k]);
  }
  std::int32_t top() const { return heap_[0].k; }
  double top_time() const { return heap_[0].t; }
  double time(std::int32_t k) const { return heap_[pos_[k]].t; }
  bool empty() const { return heap_.size() <= 1; }
  void update(std::int32_t k, double t) {
    const std::int32_t p = pos_[k];
    const double old = heap_[p].t;
    const Entry e{t, k};
    if (t < old)
      up(p, e);
    else
      down(p, e);
  }
  std::size_t memory_bytes() const {
    return heap_.size() * sizeof(Entry) + pos_.size() * sizeof(std::int32_t);
  }

 private:
  struct Entry {
    double t;
    std::int32_t k;
  };
  static bool less(const Entry& a, const Entry& b) {
    return (a.t < b.t) | ((a.t == b.t) & (a.k < b.k));
  }
  // Sift entry e, to be placed at slot p, towards the root.
  void up(std::int32_t p, Entry e) {
    while (p > 0) {
      const std::int32_t parent = (p - 1) >> 1;
      if (!less(e, heap_[parent])) break;
      heap_[p] = heap_[parent];
      pos_[heap_[p].k] = p;
      p = parent;
    }
    heap_[p] = e;
    pos_[e.k] = p;
  }
  // Sift entry e, to be placed at slot p, towards the leaves.
  void down(std::int32_t p, Entry e) {
    const std::int32_t n = static_cast<std::int32_t>(heap_.size()) - 1;  // without sentinel
    while (true) {
      std::int32_t child = 2 * p + 1;
      if (child >= n) break;
      child += static_cast<std::int32_t>(less(heap_[child + 1], heap_[child]));  // [n]: sentinel
      if (!less(heap_[child], e)) break;
      heap_[p] = heap_[child];
      pos_[heap_[p].k] = p;
      p = child;
    }
    heap_[p] = e;
    pos_[e.k] = p;
  }
  std::vector<Entry> heap_;
  std::vector<std::int32_t> pos_;
};

}  // namespace lf::granular
