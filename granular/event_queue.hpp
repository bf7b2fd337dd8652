#pragma once
// The event calendar: one entry per sphere (its earliest scheduled event), an indexed
// binary min-heap ordered by (time, sphere). The total order makes the processing order
// independent of the heap's shape, so a calendar rebuilt from a checkpoint pops the same
// sequence. update() moves an entry up or down in O(log N); nothing allocates after init.
#include <cstdint>
#include <vector>

namespace lf::granular {

class EventQueue {
 public:
  void init(std::size_t n, const double* times) {
    time_.assign(times, times + n);
    heap_.resize(n);
    pos_.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      heap_[k] = static_cast<std::int32_t>(k);
      pos_[k] = static_cast<std::int32_t>(k);
    }
    for (std::size_t k = n / 2; k-- > 0;) down(static_cast<std::int32_t>(k));
  }
  std::int32_t top() const { return heap_[0]; }
  double top_time() const { return time_[heap_[0]]; }
  double time(std::int32_t k) const { return time_[k]; }
  bool empty() const { return heap_.empty(); }
  void update(std::int32_t k, double t) {
    const double old = time_[k];
    time_[k] = t;
    if (t < old)
      up(pos_[k]);
    else
      down(pos_[k]);
  }
  std::size_t memory_bytes() const {
    return time_.size() * sizeof(double) + (heap_.size() + pos_.size()) * sizeof(std::int32_t);
  }

 private:
  bool less(std::int32_t a, std::int32_t b) const {
    return time_[a] < time_[b] || (time_[a] == time_[b] && a < b);
  }
  void up(std::int32_t p) {
    const std::int32_t k = heap_[p];
    while (p > 0) {
      const std::int32_t parent = (p - 1) >> 1;
      if (!less(k, heap_[parent])) break;
      heap_[p] = heap_[parent];
      pos_[heap_[p]] = p;
      p = parent;
    }
    heap_[p] = k;
    pos_[k] = p;
  }
  void down(std::int32_t p) {
    const std::int32_t n = static_cast<std::int32_t>(heap_.size());
    const std::int32_t k = heap_[p];
    while (true) {
      std::int32_t child = 2 * p + 1;
      if (child >= n) break;
      if (child + 1 < n && less(heap_[child + 1], heap_[child])) ++child;
      if (!less(heap_[child], k)) break;
      heap_[p] = heap_[child];
      pos_[heap_[p]] = p;
      p = child;
    }
    heap_[p] = k;
    pos_[k] = p;
  }
  std::vector<double> time_;
  std::vector<std::int32_t> heap_, pos_;
};

}  // namespace lf::granular
