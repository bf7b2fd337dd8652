// A blow-up stops the run with a RunError naming the scheme, dt and the stability limit;
// no NaN is ever returned silently.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/error.hpp"
#include "sh_test_util.hpp"

namespace {
using namespace lf::sh;

TEST(Blowup, Rk4BeyondItsLimitStopsWithAMessage) {
  // L = 8 pi, N = 64: max|lambda| = (1 - 64)^2 - 0.1 = 3968.9, limit 2.785/3968.9 = 7.02e-4
  SwiftHohenberg model(0.1, 1.0, 0.0);
  Solver s(model, test::options(8 * std::numbers::pi, 64, "rk4", 1e-3));
  s.set_random_state(0.1);
  try {
    s.advance(100000);
    FAIL() << "no blow-up detected";
  } catch (const lf::RunError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("rk4"), std::string::npos) << m;
    EXPECT_NE(m.find("dt = 0.001"), std::string::npos) << m;
    EXPECT_NE(m.find("0.00070178"), std::string::npos) << m;
  }
}

TEST(Blowup, ExplicitCubicAtHugeDtIsCaughtForEtd1) {
  SwiftHohenberg model(0.1, 1.0, 0.0);
  Solver s(model, test::options(8 * std::numbers::pi, 64, "etd1", 50.0));
  s.set_random_state(3.0);
  EXPECT_THROW(s.advance(1000), lf::RunError);
}

TEST(Blowup, UnknownSchemeIsAnInputError) {
  SwiftHohenberg model(0.1, 1.0, 0.0);
  EXPECT_THROW(Solver(model, test::options(8 * std::numbers::pi, 64, "euler", 0.1)), lf::InputError);
  EXPECT_THROW(Solver(model, test::options(8 * std::numbers::pi, 63, "etd1", 0.1)), lf::InputError);
}

}  // namespace
