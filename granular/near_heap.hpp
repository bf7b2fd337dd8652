#pragma once
// The sorted part of the event calendar (event_queue.hpp): an indexed 4-ary min-heap of the
// spheres whose events fall in the current time bucket, ordered by (time, sphere). It holds
// a few tens of entries at a time, so it stays in the L1 cache whatever N is.
//
// Each slot holds its time next to its sphere (16 bytes), and the array is placed so that
// the four children of a node fill one 64-byte cache line. Sentinel slots after the last
// (time +inf, index max: after every entry) let the sift take the smallest child without
// bounds branches, and the pick is arithmetic, not a jump. A sphere's slot is written into
// its QueueNode (where >= 0), which the calendar shares.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <new>
#include <vector>

namespace lf::granular {

// Per sphere, owned by the calendar: its event time, its links in a bucket list, and where
// it is (where >= 0: heap slot; where < 0: bucket list -where - 1).
struct QueueNode {
  double t;
  std::int32_t next, prev, where;
};

class NearHeap {
 public:
  // Room for `capacity` entries (every sphere at worst): nothing allocates afterwards.
  void init(std::size_t capacity, QueueNode* nodes) {
    nodes_ = nodes;
    n_ = 0;
    buf_.assign(capacity + kShift + 4 * kArity, kSentinel);
  }
  bool empty() const { return n_ == 0; }
  std::int32_t top() const { return heap()[0].k; }
  double top_time() const { return heap()[0].t; }
  // Slot c (1 to 4) of the first row: with the root, the next few entries (an index past
  // every sphere, the sentinel's, where the heap holds fewer).
  std::int32_t first_row(int c) const { return heap()[c].k; }
  // Sphere k (time nodes[k].t) joins.
  void insert(std::int32_t k) { up(n_++, Entry{nodes_[k].t, k}); }
  // Sphere k (in the heap) leaves.
  void erase(std::int32_t k) {
    Entry* h = heap();
    const std::int32_t p = nodes_[k].where;
    const Entry gone = h[p];
    const Entry last = h[--n_];
    h[n_] = kSentinel;
    if (p == n_) return;
    if (less(last, gone))
      up(p, last);
    else
      down(p, last);
  }
  // Sphere k (in the heap) moves to time nodes[k].t.
  void update(std::int32_t k) {
    const std::int32_t p = nodes_[k].where;
    const Entry e{nodes_[k].t, k};
    if (less(e, heap()[p]))
      up(p, e);
    else
      down(p, e);
  }
  std::size_t memory_bytes() const { return buf_.size() * sizeof(Entry); }

 private:
  static constexpr int kArity = 4;
  static constexpr std::size_t kShift = 3;  // slot s at buf_[s + 3]: children 4p+1.. aligned
  struct Entry {
    double t;
    std::int32_t k;
  };
  static constexpr Entry kSentinel{std::numeric_limits<double>::infinity(),
                                   std::numeric_limits<std::int32_t>::max()};
  // 64-byte aligned storage, so that a node's children share one cache line
  template <class T>
  struct Aligned {
    using value_type = T;
    Aligned() = default;
    template <class U>
    Aligned(const Aligned<U>&) noexcept {}
    T* allocate(std::size_t n) {
      return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t{64}));
    }
    void deallocate(T* p, std::size_t) noexcept { ::operator delete(p, std::align_val_t{64}); }
    bool operator==(const Aligned&) const { return true; }
  };
  Entry* heap() { return buf_.data() + kShift; }
  const Entry* heap() const { return buf_.data() + kShift; }
  // Equal times (rare: two spheres predicting their common pair, or both at +inf) fall
  // back to the index; the common case is one compare feeding the arithmetic pick.
  static bool less(const Entry& a, const Entry& b) {
    if (a.t != b.t) [[likely]]
      return a.t < b.t;
    return a.k < b.k;
  }
  void place(std::int32_t p, const Entry& e) {
    heap()[p] = e;
    nodes_[e.k].where = p;
  }
  // Sift entry e, to be placed at slot p, towards the root.
  void up(std::int32_t p, Entry e) {
    Entry* h = heap();
    while (p > 0) {
      const std::int32_t parent = (p - 1) / kArity;
      if (!less(e, h[parent])) break;
      place(p, h[parent]);
      p = parent;
    }
    place(p, e);
  }
  // Sift entry e, to be placed at slot p, towards the leaves.
  void down(std::int32_t p, Entry e) {
    Entry* h = heap();
    while (true) {
      const std::int32_t first = kArity * p + 1;
      if (first >= n_) break;
      // the smallest of the four (slots past the last are sentinels)
      const std::int32_t a = first + static_cast<std::int32_t>(less(h[first + 1], h[first]));
      const std::int32_t b = first + 2 + static_cast<std::int32_t>(less(h[first + 3], h[first + 2]));
      const std::int32_t child = a + (b - a) * static_cast<std::int32_t>(less(h[b], h[a]));
      if (!less(h[child], e)) break;
      place(p, h[child]);
      p = child;
    }
    place(p, e);
  }
  QueueNode* nodes_ = nullptr;
  std::int32_t n_ = 0;
  std::vector<Entry, Aligned<Entry>> buf_;
};

}  // namespace lf::granular
