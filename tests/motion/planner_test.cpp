// Footstep planner: rules of planner.hpp, both searches on hand-built worlds, the live walker.
#include "stride/planner.hpp"

#include <gtest/gtest.h>

#include "course.hpp"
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
  EXPECT_NEAR(r.min, 0.5 * body.foot_length(), 1e-12);
  EXPECT_NEAR(r.max, body.leg_length(), 1e-9);  // 2 L sin 30 deg
  Body tall = body;
  tall.geometry.thigh = tall.geometry.shank = 0.6;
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

namespace stride {
namespace {

// The trap of the paper's fig. 18/19: platform A at 0, a ledge 0.36 long 0.20 below it (one foot fits),
// platform B 0.40 above the ledge (0.20 above A): too high to climb from the ledge, a long step up from A.
Terrain trap() { return Terrain::from_features(testing::trap_features(2.0, 0.20, 0.36, 0.40, 2.0)).value(); }

// The world is a trap only if the engine can step down onto the ledge (otherwise the walk without look-ahead
// never reaches it): empty when it can, else the engine's reason.
std::string trap_engine_problem() {
  const Terrain terrain = trap();
  const Body body;
  for (double from = 1.40; from <= 1.56; from += 0.02) {
    if (synthesise_step(terrain, body, {from, 0.0}, {2.10, -0.20}).ok()) return "";
  }
  const Result<StepGeometry> step = synthesise_step(terrain, body, {1.50, 0.0}, {2.10, -0.20});
  return "engine: synthesise_step(trap, Body{}, {1.50, 0}, {2.10, -0.20}) (a 0.20 m step down onto the "
         "ledge) "
         "fails: " +
         step.error().message;
}
constexpr double ledge_start = 2.0, ledge_end = 2.36;
const Route trap_route{0.3, 4.0};

bool on_ledge(const Foothold& f) { return f.x > ledge_start && f.x < ledge_end; }

TEST(Planner, TrapWithoutLookAheadLandsOnTheLedgeAndIsStuck) {
  const Terrain terrain = trap();
  const Body body;
  ASSERT_EQ(trap_engine_problem(), "")
      << "the trap is a trap only if the engine can step down onto the ledge";
  const Result<Plan> plan = plan_route(terrain, body, settings_for(Search::paper, 1), trap_route);
  ASSERT_FALSE(plan.ok());
  EXPECT_EQ(plan.error().kind, ErrorKind::no_plan);
  EXPECT_GT(plan.error().x, ledge_start) << plan.error().message;
  EXPECT_LT(plan.error().x, ledge_end) << plan.error().message;
  EXPECT_NE(plan.error().message.find("stuck"), std::string::npos) << plan.error().message;
}

TEST(Planner, TrapWithThreeStepsAheadStepsOverTheLedge) {
  const Terrain terrain = trap();
  const Body body;
  for (const PlannerSettings& settings : {settings_for(Search::paper, 3), settings_for(Search::paper, 5),
                                          settings_for(Search::paper, 0), settings_for(Search::optimal)}) {
    SCOPED_TRACE(std::string(to_string(settings.search)) + " n=" + std::to_string(settings.lookahead));
    const Result<Plan> plan = plan_route(terrain, body, settings, trap_route);
    ASSERT_TRUE(plan.ok()) << plan.error().message;
    EXPECT_GE(plan->footholds.back().x, trap_route.to - 0.01);
    for (const Foothold& f : plan->footholds) EXPECT_FALSE(on_ledge(f)) << f.x;
    std::vector<double> xs;
    for (const Foothold& f : plan->footholds) xs.push_back(f.x);
    const Result<Motion> motion = walk(terrain, body, xs);
    ASSERT_TRUE(motion.ok()) << motion.error().message;
    const auto failures = testing::check_walk(terrain, *motion);
    EXPECT_TRUE(failures.empty()) << testing::join(failures);
  }
}

TEST(Planner, AutomaticLookAheadFollowsTheRoughness) {
  const Body body;
  EXPECT_EQ(automatic_lookahead(flat_ground(10), body, 1.0), 5);
  EXPECT_EQ(automatic_lookahead(trap(), body, 0.0), 5);  // the trap is more than 3 steps ahead
  EXPECT_EQ(automatic_lookahead(trap(), body, 1.0), 3);  // the ledge's two edges in view
  const Terrain stairs =
      Terrain::from_features(std::vector{TerrainFeature::flat(1), TerrainFeature::stairs(5, 0.12, 0.36),
                                         TerrainFeature::flat(2)})
          .value();
  EXPECT_EQ(automatic_lookahead(stairs, body, 0.5), 2);
}

TEST(Planner, PlainAndReusingSearchesMakeTheSamePlan) {
  const Terrain terrain = trap();
  const Body body;
  PlannerSettings plain = settings_for(Search::paper, 3);
  plain.reuse_feasibility = false;
  const Result<Plan> a = plan_route(terrain, body, settings_for(Search::paper, 3), trap_route);
  const Result<Plan> b = plan_route(terrain, body, plain, trap_route);
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_EQ(a->footholds.size(), b->footholds.size());
  for (std::size_t i = 0; i < a->footholds.size(); ++i) EXPECT_EQ(a->footholds[i].x, b->footholds[i].x);
  EXPECT_LT(a->stats.feasibility_checks, b->stats.feasibility_checks);
  // Reuse: no step is synthesised twice.
  EXPECT_LE(a->stats.feasibility_checks, a->stats.nodes * 64);
}

TEST(Planner, StepGeometryDoesNotDependOnSpeedOrStepLength) {
  // StepCache keeps steps across changes of speed and step_length on the strength of this.
  const Terrain terrain = flat_ground(5);
  Body a, b;
  b.gait.speed = 0.7;
  b.gait.step_length = 0.4;
  b.limits.max_joint_speed = 100 * degrees;  // the timing's, not the geometry's
  const Result<StepGeometry> ga = synthesise_step(terrain, a, {1.0, 0}, {1.6, 0});
  const Result<StepGeometry> gb = synthesise_step(terrain, b, {1.0, 0}, {1.6, 0});
  ASSERT_TRUE(ga.ok() && gb.ok());
  EXPECT_EQ(ga->pelvis_kf3.x, gb->pelvis_kf3.x);
  EXPECT_EQ(ga->land_curve.p1.y, gb->land_curve.p1.y);
  EXPECT_EQ(ga->pass_curve.p2.x, gb->pass_curve.p2.x);
}

TEST(Planner, BudgetsEndTheSearchWithAClearResult) {
  const Terrain terrain = trap();
  const Body body;
  for (Search search : {Search::paper, Search::optimal}) {
    PlannerSettings s = settings_for(search, 5);
    s.node_budget = 3;
    const Result<Plan> plan = plan_route(terrain, body, s, trap_route);
    ASSERT_FALSE(plan.ok());
    EXPECT_EQ(plan.error().kind, ErrorKind::no_plan);
    EXPECT_NE(plan.error().message.find("node budget"), std::string::npos) << plan.error().message;
  }
}

TEST(Planner, OptimalSaysWhereTheWalkCannotGoOn) {
  // A gap no step spans.
  const Terrain terrain =
      Terrain::from_features(
          std::vector{TerrainFeature::flat(2), TerrainFeature::gap(1.2), TerrainFeature::flat(2)})
          .value();
  const Body body;
  const Result<Plan> plan = plan_route(terrain, body, settings_for(Search::optimal), Route{0.3, 4.5});
  ASSERT_FALSE(plan.ok());
  EXPECT_EQ(plan.error().kind, ErrorKind::no_plan);
  // The furthest foothold: the toe (and edge margin) just short of the gap's edge.
  EXPECT_NEAR(plan.error().x, 2.0 - body.geometry.toe_length - body.gait.edge_margin, 0.021)
      << plan.error().message;
  EXPECT_NE(plan.error().message.find("cannot go on"), std::string::npos);
}

TEST(Planner, StepsOverAGapAndLengthsFollowTheTerrain) {
  const Body body;
  // A gap too wide for a preferred step but within the longest: one long step.
  const Terrain gap = Terrain::from_features(std::vector{TerrainFeature::flat(2), TerrainFeature::gap(0.42),
                                                         TerrainFeature::flat(2)})
                          .value();
  const Result<Plan> plan = plan_route(gap, body, settings_for(Search::paper, 3), Route{0.3, 3.9});
  ASSERT_TRUE(plan.ok()) << plan.error().message;
  int spans = 0;
  for (std::size_t i = 1; i < plan->footholds.size(); ++i) {
    const double a = plan->footholds[i - 1].x, b = plan->footholds[i].x;
    if (a < 2.0 && b > 2.42) {
      ++spans;
      EXPECT_GE(b - a, 0.42 + body.foot_length() + 2 * body.gait.edge_margin - 1e-9);
      EXPECT_GT(b - a, preferred_step_length(body));
    }
  }
  EXPECT_EQ(spans, 1);
}

}  // namespace
}  // namespace stride

namespace stride {
namespace {

TEST(LiveWalker, StepAtATimeIsWalkRoute) {
  const Terrain terrain = flat_ground(8);
  const Body body;
  const Route route{0.5, 5.0};
  Result<LiveWalker> walker = LiveWalker::start(terrain, body, settings_for(Search::paper, 3), route);
  ASSERT_TRUE(walker.ok()) << walker.error().message;
  std::size_t frames = walker->motion().frames.size();
  int steps = 0;
  while (!walker->done()) {
    const Result<LiveStep> step = walker->next_step();
    ASSERT_TRUE(step.ok()) << step.error().message;
    EXPECT_EQ(step->first_frame, frames);  // the frames continue where the last step's ended
    EXPECT_GT(step->end_frame, step->first_frame);
    frames = step->end_frame;
    if (!step->finished) {
      ++steps;
      EXPECT_GT(step->to.x, step->from.x);
    }
  }
  EXPECT_FALSE(walker->next_step().ok());  // nothing after the stop
  const Result<Motion> whole = walk_route(terrain, body, settings_for(Search::paper, 3), route);
  ASSERT_TRUE(whole.ok());
  ASSERT_EQ(whole->frames.size(), walker->motion().frames.size());
  for (std::size_t k = 0; k < whole->frames.size(); ++k) {
    EXPECT_EQ(whole->frames[k].pelvis, walker->motion().frames[k].pelvis);
  }
  EXPECT_EQ(walker->plan().footholds.size(), static_cast<std::size_t>(steps) + 1);
}

TEST(LiveWalker, InputTakesEffectFromTheNextStepAndThePlanStaysFeasible) {
  const Terrain terrain = flat_ground(12);
  const Body body;
  Result<LiveWalker> walker =
      LiveWalker::start(terrain, body, settings_for(Search::paper, 3), Route{0.5, 10.0});
  ASSERT_TRUE(walker.ok());
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(walker->next_step().ok());
  // Shorter, slower steps, a higher lift, a nearer goal: queued now, used from the next step on.
  WalkInput input;
  input.at = 0;  // already past: the next step
  input.step_length = 0.45;
  input.speed = 0.8;
  input.lift_height = 0.06;
  input.goal = 5.0;
  ASSERT_TRUE(walker->command(input).ok());
  EXPECT_EQ(walker->body().gait.step_length, body.gait.step_length);  // not yet
  std::vector<LiveStep> later;
  while (!walker->done()) {
    const Result<LiveStep> step = walker->next_step();
    ASSERT_TRUE(step.ok()) << step.error().message;
    if (!step->finished) later.push_back(*step);
  }
  EXPECT_EQ(walker->body().gait.step_length, 0.45);
  EXPECT_EQ(walker->body().gait.lift_height, 0.06);
  ASSERT_GE(later.size(), 3u);
  for (std::size_t i = 0; i + 1 < later.size(); ++i) {  // the last step may be cut short by the goal
    EXPECT_NEAR(later[i].to.x - later[i].from.x, 0.45, 0.06);
  }
  EXPECT_NEAR(walker->standing().x, 5.0, 0.011);
  const auto failures = testing::check_walk(terrain, walker->motion());
  EXPECT_TRUE(failures.empty()) << testing::join(failures);
  // A bad value is refused when given.
  WalkInput bad;
  bad.lift_height = -1;
  EXPECT_FALSE(walker->command(bad).ok());
}

TEST(LiveWalker, TimedInputsInWalkRoute) {
  const Terrain terrain = flat_ground(12);
  const Body body;
  WalkInput slower;
  slower.at = 2.0;
  slower.speed = 0.7;
  const Result<Motion> motion =
      walk_route(terrain, body, settings_for(Search::optimal), Route{0.5, 8.0}, std::vector{slower});
  ASSERT_TRUE(motion.ok()) << motion.error().message;
  // Steps starting after 2 s take longer for their length.
  const auto& steps = motion->footsteps;
  ASSERT_GE(steps.size(), 6u);
  double before = 0, after = 0;
  for (std::size_t i = 3; i + 1 < steps.size(); ++i) {
    const double duration = steps[i].time - steps[i - 1].time, length = steps[i].length;
    if (steps[i - 1].time + 0.5 < 2.0) before = std::max(before, duration / length);
    if (steps[i - 1].time > 2.5) after = std::max(after, duration / length);
  }
  EXPECT_GT(after, before * 1.3);
  EXPECT_EQ(motion->body.gait.speed, 0.7);
}

TEST(LiveWalker, StuckWalkSaysWhere) {
  ASSERT_EQ(trap_engine_problem(), "")
      << "the trap is a trap only if the engine can step down onto the ledge";
  const Terrain terrain = trap();
  const Body body;
  const Result<Motion> motion = walk_route(terrain, body, settings_for(Search::paper, 1), trap_route);
  ASSERT_FALSE(motion.ok());
  EXPECT_EQ(motion.error().kind, ErrorKind::no_plan);
  EXPECT_LT(motion.error().x, ledge_end);
  EXPECT_GT(motion.error().step, 0);
}

TEST(LiveWalker, PlanningCostPerStepIsBounded) {
  // Each call searches at most one look-ahead tree: on flat ground with reuse, one new step per call after
  // the first, so the work per step is even.
  const Terrain terrain = flat_ground(30);
  const Body body;
  Result<LiveWalker> walker =
      LiveWalker::start(terrain, body, settings_for(Search::paper, 5), Route{0.5, 25.0});
  ASSERT_TRUE(walker.ok());
  std::size_t last_checks = 0;
  int steps = 0;
  while (!walker->done()) {
    ASSERT_TRUE(walker->next_step().ok());
    const std::size_t checks = walker->plan().stats.feasibility_checks;
    if (steps > 0 && !walker->done()) {
      EXPECT_LE(checks - last_checks, 2u) << "step " << steps;
    }
    last_checks = checks;
    ++steps;
  }
}

}  // namespace
}  // namespace stride

namespace stride {
namespace {

TEST(Planner, StairsForceTheTread) {
  const Body body;
  constexpr double tread = 0.36, rise = 0.12;
  const Terrain stairs =
      Terrain::from_features(std::vector{TerrainFeature::flat(2), TerrainFeature::stairs(5, rise, tread),
                                         TerrainFeature::flat(2)})
          .value();
  const double slack =
      tread - body.foot_length() - 2 * body.gait.edge_margin;  // where on a tread an ankle can be
  for (Search search : {Search::paper, Search::optimal}) {
    SCOPED_TRACE(to_string(search));
    const Result<Plan> plan = plan_route(stairs, body, settings_for(search), Route{0.3, 5.2});
    ASSERT_TRUE(plan.ok()) << plan.error().message;
    int on_stairs = 0;
    for (std::size_t i = 1; i < plan->footholds.size(); ++i) {
      const Foothold a = plan->footholds[i - 1], b = plan->footholds[i];
      const bool treads = b.x > 2.0 && b.x < 2.0 + 5 * tread && a.height > 0 && b.height > a.height;
      if (!treads) continue;
      ++on_stairs;
      const double treads_climbed = std::round((b.height - a.height) / rise);
      EXPECT_NEAR(b.x - a.x, treads_climbed * tread, slack + 1e-9) << a.x << " -> " << b.x;
      EXPECT_LT(b.x - a.x, preferred_step_length(body) * (treads_climbed == 1 ? 0.7 : 1.3));
    }
    EXPECT_GE(on_stairs, 1);
  }
}

}  // namespace
}  // namespace stride
