// The calendar against a brute-force one: after any sequence of updates, top() is the
// (time, sphere)-smallest entry, found here by a linear search over a plain array. The
// sequences drive the calendar through all its arrangements: ties within a bucket, events
// far beyond the ring (the overflow list), +inf, new windows, and event rates that change
// by orders of magnitude (the bucket width set again).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "granular/event_queue.hpp"

namespace {

using lf::granular::EventQueue;

std::int32_t brute_top(const std::vector<double>& t) {
  std::int32_t best = 0;
  for (std::int32_t k = 1; k < static_cast<std::int32_t>(t.size()); ++k)
    if (t[k] < t[best]) best = k;  // ties: the smaller index stays
  return best;
}

// Updates as the engine makes them: the top moves to a later time, others up or down,
// with many equal times (ties are broken by the sphere's index) and some at +inf.
void check_sequence(std::size_t n, std::uint32_t seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> t(n);
  for (auto& x : t) x = std::floor(u(gen) * 50.0);  // coarse: many ties
  EventQueue q;
  q.init(n, t.data());
  double now = 0;
  for (int step = 0; step < 20000; ++step) {
    const std::int32_t want = brute_top(t);
    ASSERT_EQ(q.top(), want) << "n = " << n << ", step " << step;
    ASSERT_EQ(q.top_time(), t[want]);
    now = t[want];
    // the top's next event is later; a random other sphere's moves either way
    const double r = u(gen);
    t[want] = r < 0.02 ? std::numeric_limits<double>::infinity() : now + std::floor(u(gen) * 20.0);
    q.update(want, t[want]);
    const auto other = static_cast<std::int32_t>(gen() % n);
    if (t[other] != std::numeric_limits<double>::infinity() || r > 0.5) {
      t[other] = now + std::floor(u(gen) * 20.0);
      q.update(other, t[other]);
    }
    for (int probe = 0; probe < 3; ++probe) {
      const auto k = static_cast<std::int32_t>(gen() % n);
      ASSERT_EQ(q.time(k), t[k]);
    }
  }
}

TEST(EventQueue, TopIsTheEarliestByTimeThenIndex) {
  // sizes around powers of four and their neighbours (partly filled last levels)
  for (std::size_t n : {1u, 2u, 3u, 4u, 5u, 6u, 16u, 17u, 21u, 22u, 64u, 85u, 86u, 1000u, 4000u})
    check_sequence(n, static_cast<std::uint32_t>(n));
}

// Continuous times, as in a run: each update puts the top (or a random other sphere) an
// exponential time ahead, at a mean that jumps between 1e-4 and 1e3 every few thousand
// steps; now and then far ahead (many windows) or at +inf.
void check_rates(std::size_t n, std::uint32_t seed, bool start_at_inf) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::exponential_distribution<double> ex(1.0);
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> t(n);
  for (auto& x : t) x = start_at_inf ? inf : ex(gen);
  EventQueue q;
  q.init(n, t.data());
  double now = 0, mean = 1.0;
  for (int step = 0; step < 30000; ++step) {
    if (step % 3000 == 0) mean = std::pow(10.0, std::floor(u(gen) * 8.0) - 4.0);
    const std::int32_t want = brute_top(t);
    ASSERT_EQ(q.top(), want) << "n = " << n << ", step " << step;
    ASSERT_EQ(q.top_time(), t[want]);
    if (t[want] != inf) now = t[want];
    const double r = u(gen);
    const auto k = r < 0.3 ? static_cast<std::int32_t>(gen() % n) : want;
    t[k] = r > 0.995 ? inf : now + (r > 0.98 ? 1e4 * mean : mean) * ex(gen);
    q.update(k, t[k]);
    ASSERT_EQ(q.time(k), t[k]);
  }
}

TEST(EventQueue, FollowsChangingRatesAcrossWindows) {
  for (std::size_t n : {1u, 3u, 50u, 1000u, 5000u}) {
    check_rates(n, static_cast<std::uint32_t>(n + 7), false);
    check_rates(n, static_cast<std::uint32_t>(n + 11), true);
  }
}

// Events piling up at one instant, as in an inelastic collapse: intervals shrinking by 0.7
// until the time no longer advances at all. The calendar must stay correct and never
// stall (bucket indices must stay exact integers however fine the rate makes the width).
TEST(EventQueue, EventsPilingUpAtOneInstant) {
  const std::size_t n = 8;
  std::vector<double> t(n);
  for (std::size_t k = 0; k < n; ++k) t[k] = 100.0 + static_cast<double>(k);
  EventQueue q;
  q.init(n, t.data());
  double gap = 1.0;
  for (int step = 0; step < 30000; ++step) {
    const std::int32_t want = brute_top(t);
    ASSERT_EQ(q.top(), want) << "step " << step;
    ASSERT_EQ(q.top_time(), t[want]);
    gap *= 0.7;
    t[want] += gap;
    q.update(want, t[want]);
  }
}

// Events a few ulps apart for many windows: the width the rate asks for is below the
// resolution of the times, and the bucket indices must still advance.
TEST(EventQueue, EventsUlpsApart) {
  for (std::size_t n : {16u, 600u}) {
    std::mt19937 gen(static_cast<std::uint32_t>(n));
    std::vector<double> t(n);
    for (std::size_t k = 0; k < n; ++k) t[k] = 1000.0 + 1e-3 * static_cast<double>(k);
    EventQueue q;
    q.init(n, t.data());
    for (int step = 0; step < 30000; ++step) {
      const std::int32_t want = brute_top(t);
      ASSERT_EQ(q.top(), want) << "n = " << n << ", step " << step;
      ASSERT_EQ(q.top_time(), t[want]);
      double next = t[want];
      for (int u = static_cast<int>(gen() % 4); u-- > 0;)
        next = std::nextafter(next, std::numeric_limits<double>::infinity());
      t[want] = step < 2000 ? next + 1e-9 : next;
      q.update(want, t[want]);
    }
  }
}

TEST(EventQueue, InitOrdersAnyInput) {
  for (std::size_t n : {7u, 100u, 4096u}) {
    std::vector<double> t(n);
    for (std::size_t k = 0; k < n; ++k) t[k] = static_cast<double>((k * 7919) % 13);
    EventQueue q;
    q.init(n, t.data());
    // pop everything by pushing each top to +inf: the order is (time, index)
    double last_t = -1;
    std::int32_t last_k = -1;
    for (std::size_t m = 0; m < n; ++m) {
      const std::int32_t k = q.top();
      const double tk = q.top_time();
      ASSERT_TRUE(tk > last_t || (tk == last_t && k > last_k)) << "n = " << n << ", pop " << m;
      last_t = tk, last_k = k;
      q.update(k, std::numeric_limits<double>::infinity());
    }
  }
}

}  // namespace
