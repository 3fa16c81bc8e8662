// Swing curves (swing_curve.hpp).
// The contract for bad arguments (every public function whose header comment says what it does with bad
// input is called with NaN, infinities, 1e308, zero, negative values, empty spans, invalid enums and zero
// budgets, and must do exactly that: return the documented error kind, naming the field where the header
// says so, never crash, never hang, never return NaN).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <span>
#include <vector>

#include "contract_support.hpp"
#include "stride/stride.hpp"

namespace {

using namespace stride;
using namespace stride::contract;

// swing_curve.hpp: a problem without its functions is invalid_argument (never std::bad_function_call); a
// curve through non-finite points never counts as clear.
TEST(SwingCurveContract, ProblemWithoutItsFunctionsIsInvalidArgument) {
  const Terrain t = flat_terrain();
  const Body body;
  SwingProblem problem;
  const Result<CubicBezier> none = find_swing_curve(t, body, problem);
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.error().kind, ErrorKind::invalid_argument);
  EXPECT_EQ(none.error().field, "problem");
}

TEST(SwingCurveContract, NonFiniteCurvesAreNeverClear) {
  const Terrain t = flat_terrain();
  const Body body;
  for (double v : hostile_values) {
    if (std::isfinite(v)) continue;  // 1e308 above the ground is clear, rightly
    SwingProblem problem;
    problem.candidate = [&](double raise, double widen, double level) {
      return raised_curve({1.0, v}, {1.6, 0.1}, raise, widen, level);
    };
    problem.ankle_at = [](double s, const CubicBezier& curve) { return curve.at(s); };
    problem.foot = [](double, glm::dvec2) { return SwingFoot{}; };
    problem.leave_from = 0.0, problem.leave_to = 6.0, problem.land_from = 0.0, problem.land_to = 6.0;
    EXPECT_FALSE(find_swing_curve(t, body, problem).ok()) << v;
  }
}

}  // namespace
