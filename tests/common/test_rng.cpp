#include <gtest/gtest.h>

#include <cmath>

#include "common/rng.hpp"

TEST(Rng, StreamsAreReproducibleAndDistinct) {
  lf::Rng a(7, 3), b(7, 3), c(7, 4);
  for (int i = 0; i < 100; ++i) {
    const auto x = a.next();
    EXPECT_EQ(x, b.next());
    EXPECT_NE(x, c.next());
  }
}

TEST(Rng, NormalMomentsAndStateRoundTrip) {
  lf::Rng g(1, 0);
  const int n = 400000;
  double s1 = 0, s2 = 0, s4 = 0;
  for (int i = 0; i < n; ++i) {
    const double x = g.normal();
    s1 += x, s2 += x * x, s4 += x * x * x * x;
  }
  // Standard errors: mean 1/sqrt(n), variance sqrt(2/n), fourth moment sqrt(96/n).
  EXPECT_NEAR(s1 / n, 0.0, 5 / std::sqrt(n));
  EXPECT_NEAR(s2 / n, 1.0, 5 * std::sqrt(2.0 / n));
  EXPECT_NEAR(s4 / n, 3.0, 5 * std::sqrt(96.0 / n));
  g.normal();  // leave a spare in the state
  const auto st = g.state();
  lf::Rng h;
  h.set_state(st);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(g.normal(), h.normal());
}
