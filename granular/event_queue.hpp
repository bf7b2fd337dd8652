#pragma once
// The event calendar: one entry per sphere (its earliest scheduled event), an indexed
// 4-ary min-heap ordered by (time, sphere). The total order makes the processing order
// independent of the heap's shape, so a calendar rebuilt from a checkpoint pops the same
// sequence. update() moves an entry up or down in O(log N); nothing allocates after init.
//
// Why 4-ary: nearly every update moves the popped sphere from the root down to a later
// time, and a 4-ary heap is half as deep as a binary one. Each slot holds its time next to
// its sphere (16 bytes), and the array is placed so that the four children of a node fill
// one 64-byte cache line. Sentinel slots after the last (time +inf, index max: after every
// entry) let the sift take the smallest child without bounds branches, and the pick is
// arithmetic, not a jump.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <new>
#include <vector>

namespace lf::granular {

class EventQueue {
 public:
  void init(std::size_t n, const double* times) {
    n_ = static_cast<std::int32_t>(n);
    // slot s of the heap lives at buf_[s + kShift]: the children 4p+1 .. 4p+4 start at
    // buf_[4 (p + 1)], a multiple of four entries
    buf_.assign(n + kShift + 4 * kArity, Entry{kNone, std::numeric_limits<std::int32_t>::max()});
    pos_.resize(n);
    Entry* h = heap();
    for (std::size_t k = 0; k < n; ++k) {
      h[k] = Entry{times[k], static_cast<std::int32_t>(k)};
      pos_[k] = static_cast<std::int32_t>(k);
    }
    for (std::int32_t k = n_ / kArity + 1; k-- > 0;)
      if (k < n_) down(k, h[k]);
  }
  std::int32_t top() const { return heap()[0].k; }
  double top_time() const { return heap()[0].t; }
  double time(std::int32_t k) const { return heap()[pos_[k]].t; }
  bool empty() const { return n_ == 0; }
  void update(std::int32_t k, double t) {
    const std::int32_t p = pos_[k];
    const double old = heap()[p].t;
    const Entry e{t, k};
    if (t < old)
      up(p, e);
    else
      down(p, e);
  }
  std::size_t memory_bytes() const {
    return buf_.size() * sizeof(Entry) + pos_.size() * sizeof(std::int32_t);
  }

 private:
  static constexpr int kArity = 4;
  static constexpr std::size_t kShift = 3;
  static constexpr double kNone = std::numeric_limits<double>::infinity();
  struct Entry {
    double t;
    std::int32_t k;
  };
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
  // Sift entry e, to be placed at slot p, towards the root.
  void up(std::int32_t p, Entry e) {
    Entry* h = heap();
    while (p > 0) {
      const std::int32_t parent = (p - 1) / kArity;
      if (!less(e, h[parent])) break;
      h[p] = h[parent];
      pos_[h[p].k] = p;
      p = parent;
    }
    h[p] = e;
    pos_[e.k] = p;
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
      h[p] = h[child];
      pos_[h[p].k] = p;
      p = child;
    }
    h[p] = e;
    pos_[e.k] = p;
  }
  std::int32_t n_ = 0;
  std::vector<Entry, Aligned<Entry>> buf_;
  std::vector<std::int32_t> pos_;
};

}  // namespace lf::granular
