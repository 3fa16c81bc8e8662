// Footstep planner: rules of planner.hpp, both searches on hand-built worlds, the live walker.
#include "stride/planner.hpp"

#include <gtest/gtest.h>

#include "walk_checks.hpp"

namespace stride {
namespace {

Terrain flat_ground(double length) {
  return Terrain::from_features(std::vector{TerrainFeature::flat(length)}).value();
}

PlannerSettings settings_for(Search search, int lookahead = 3) {
  PlannerSettings s;
  s.search = search;
  s.lookahead = lookahead;
  return s;
}

TEST(Planner, ValidatesSettingsAndRoute) {
  EXPECT_TRUE(validate(PlannerSettings{}).ok());
  PlannerSettings s;
  s.lookahead = 7;
  EXPECT_FALSE(validate(s).ok());
  s = {};
  s.resolution = 0;
  EXPECT_EQ(validate(s).error().field, "resolution");
  s = {};
  s.weights.climb = -1;
  EXPECT_EQ(validate(s).error().field, "weights.climb");
  s = {};
  s.time_budget = std::nan("");
  EXPECT_FALSE(validate(s).ok());
  EXPECT_FALSE(validate(Route{0, std::nan("")}).ok());
  const Terrain terrain = flat_ground(5);
  const Result<Plan> off = plan_route(terrain, Body{}, PlannerSettings{}, Route{-1, 3});
  ASSERT_FALSE(off.ok());
  EXPECT_EQ(off.error().kind, ErrorKind::invalid_argument);
}

TEST(Planner, StepRangeFollowsTheBody) {
  const Body body;
  const StepRange r = step_range(body);
  EXPECT_NEAR(r.min, 0.13, 1e-12);
  EXPECT_NEAR(r.max, body.leg_length(), 1e-9);  // 2 L sin 30 deg
  Body tall = body;
  tall.thigh = tall.shank = 0.6;
  EXPECT_GT(step_range(tall).max, r.max);
}

TEST(Planner, FlatGroundBothSearchesReachTheGoalAndWalk) {
  const Terrain terrain = flat_ground(10);
  const Body body;
  for (Search search : {Search::paper, Search::optimal}) {
    SCOPED_TRACE(to_string(search));
    const Result<Plan> plan = plan_route(terrain, body, settings_for(search), Route{0.5, 8.0});
    ASSERT_TRUE(plan.ok()) << plan.error().message;
    EXPECT_NEAR(plan->footholds.back().x, 8.0, 0.011);
    EXPECT_EQ(plan->stats.seconds_per_step.size(), plan->footholds.size() - 1);
    const Result<Motion> motion = walk_route(terrain, body, settings_for(search), Route{0.5, 8.0});
    ASSERT_TRUE(motion.ok()) << motion.error().message;
    EXPECT_EQ(motion->footsteps.size(), plan->footholds.size() + 2);
    const auto failures = testing::check_walk(terrain, *motion);
    EXPECT_TRUE(failures.empty()) << testing::join(failures);
  }
}

}  // namespace
}  // namespace stride
