// The planner's step limits (planner.hpp: Step limits) and the turning limits of a path (turning_step_limits):
// both searches keep every step within the limits it touches, the optimal one says where a limit blocks the
// walk, and a step within a path's limits turns the heading by at most half of max_turn_per_step.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "stride/path.hpp"
#include "stride/plane_walk.hpp"
#include "stride/planner.hpp"

namespace stride {
namespace {

PlannerSettings settings_for(Search search) {
  PlannerSettings s;
  s.search = search;
  s.lookahead = 3;
  return s;
}

// The longest step of `footholds` that touches (from, to), and the longest that does not, m.
struct Longest {
  double inside = 0, outside = 0;
};
Longest longest_steps(const std::vector<Foothold>& footholds, double from, double to) {
  Longest l;
  for (std::size_t i = 1; i < footholds.size(); ++i) {
    const double a = footholds[i - 1].x, b = footholds[i].x;
    double& longest = a < to && b > from ? l.inside : l.outside;
    longest = std::max(longest, b - a);
  }
  return l;
}

TEST(PlannerStepLimits, BothSearchesKeepEveryStepWithinTheLimitItTouches) {
  const Terrain terrain = Terrain::from_features(std::vector{TerrainFeature::flat(12)}).value();
  const Body body;
  // Short steps from 3 m to 5 m, the preferred 0.65 m elsewhere.
  const Route route{0.5, 9.0, {{3.0, 5.0, 0.40}}};
  for (Search search : {Search::paper, Search::optimal}) {
    SCOPED_TRACE(to_string(search));
    const Result<Plan> plan = plan_route(terrain, body, settings_for(search), route);
    ASSERT_TRUE(plan.ok()) << plan.error().message;
    EXPECT_GE(plan->footholds.back().x, route.to - 0.01);
    const Longest l = longest_steps(plan->footholds, 3.0, 5.0);
    EXPECT_LE(l.inside, 0.40 + 1e-9);
    EXPECT_GT(l.outside, 0.55) << "the limit should shorten only the steps that touch it";
    // The same with the live walker (walk_route): the committed steps keep the limit too.
    const Result<Motion> motion = walk_route(terrain, body, settings_for(search), route);
    ASSERT_TRUE(motion.ok()) << motion.error().message;
    std::vector<Foothold> walked;  // the standing feet first (steps of 0), then one per step
    for (const Footstep& step : motion->footsteps) walked.push_back(step.hold);
    EXPECT_LE(longest_steps(walked, 3.0, 5.0).inside, 0.40 + 1e-9);
  }
}

TEST(PlannerStepLimits, ALimitThatLeavesNoWayIsNamedWhereTheWalkStops) {
  // A 0.5 m gap at 4 m needs a step of about 0.8 m; steps touching (3.5, 5) may be 0.3 m at most.
  const Terrain terrain =
      Terrain::from_features(
          std::vector{TerrainFeature::flat(4), TerrainFeature::gap(0.5), TerrainFeature::flat(4)})
          .value();
  const Body body;
  const Route open{0.5, 7.0};
  const Route limited{0.5, 7.0, {{3.5, 5.0, 0.3}}};
  for (Search search : {Search::paper, Search::optimal}) {
    SCOPED_TRACE(to_string(search));
    ASSERT_TRUE(plan_route(terrain, body, settings_for(search), open).ok()) << "the gap alone is passable";
    const Result<Plan> blocked = plan_route(terrain, body, settings_for(search), limited);
    ASSERT_FALSE(blocked.ok());
    EXPECT_EQ(blocked.error().kind, ErrorKind::no_plan);
    // Stopped before the gap, no further than one limited step into the limit.
    EXPECT_LT(blocked.error().x, 4.0);
    EXPECT_GT(blocked.error().x, 3.0);
  }
}

TEST(PlannerStepLimits, RouteLimitsAreValidated) {
  EXPECT_TRUE(validate(Route{0, 5, {{1, 2, 0.4}, {2, 3, 0.5}}}).ok());
  for (const std::vector<StepLengthLimit>& bad : {std::vector<StepLengthLimit>{{1, 2, 0}},
                                                  {{1, 2, -0.4}},
                                                  {{1, 2, std::nan("")}},
                                                  {{2, 1, 0.4}},
                                                  {{std::nan(""), 1, 0.4}},
                                                  {{1, 3, 0.4}, {2, 4, 0.4}}}) {
    const Status s = validate(Route{0, 5, bad});
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error().field, "route.step_limits");
  }
  const Terrain terrain = Terrain::from_features(std::vector{TerrainFeature::flat(5)}).value();
  EXPECT_EQ(plan_route(terrain, Body{}, PlannerSettings{}, Route{0.5, 3, {{1, 2, 0}}}).error().kind,
            ErrorKind::invalid_argument);
}

// The heading change of a path from arc length a to b, rad (b - a under half a turn of heading: no wrap).
double heading_change(const GroundPath& path, double a, double b) {
  return std::remainder(path.at(b).heading - path.at(a).heading, 2 * 3.14159265358979323846);
}

TEST(TurningStepLimits, OneLimitPerArcAndStepsWithinThemTurnAtMostHalfTheLimit) {
  // Corners of 90 and -60 degrees and a split 150 degrees (two arcs), radius 2 m.
  const std::vector<glm::dvec2> points{{0, 0}, {6, 0}, {6, 6}, {12, 9.4641016151377535}, {12, 16}, {9, 19}};
  const Result<GroundPath> path = GroundPath::from_waypoints(points, 2.0);
  ASSERT_TRUE(path.ok()) << path.error().message;
  const std::vector<StepLengthLimit> limits = turning_step_limits(*path);
  std::size_t arcs = 0;
  for (const PathPiece& piece : path->pieces()) {
    if (piece.curvature == 0) continue;
    ASSERT_LT(arcs, limits.size());
    EXPECT_DOUBLE_EQ(limits[arcs].from, piece.s0);
    EXPECT_DOUBLE_EQ(limits[arcs].to, piece.s0 + piece.length);
    EXPECT_NEAR(limits[arcs].longest, 2.0 * max_turn_per_step / 2, 1e-12);
    ++arcs;
  }
  EXPECT_EQ(limits.size(), arcs);
  EXPECT_GE(arcs, 4u);
  ASSERT_TRUE(validate(Route{0, path->length(), limits}).ok());
  // Steps of random places and lengths: those within the limits turn the heading by at most half the limit,
  // and some of those outside them turn it by more (the limits are not vacuous).
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> at(0, path->length()), length(0.1, 1.6);
  int within = 0, beyond_half = 0;
  for (int i = 0; i < 20000; ++i) {
    const double a = at(rng), b = a + length(rng);
    const double turn = std::abs(heading_change(*path, a, b));
    if (within_step_limits(limits, a, b)) {
      ++within;
      EXPECT_LE(turn, max_turn_per_step / 2 + 1e-9) << "a step from " << a << " to " << b << " m";
    } else if (turn > max_turn_per_step / 2) {
      ++beyond_half;
    }
  }
  EXPECT_GT(within, 10000);
  EXPECT_GT(beyond_half, 100);
  // A straight path has none.
  const std::vector<glm::dvec2> straight{{0, 0}, {5, 0}};
  EXPECT_TRUE(turning_step_limits(GroundPath::from_waypoints(straight, 1.0).value()).empty());
}

}  // namespace
}  // namespace stride
