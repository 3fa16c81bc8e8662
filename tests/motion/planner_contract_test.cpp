// The footstep planner (planner.hpp): settings, routes, budgets, the live walker, walk_route;
// planning with a node or time budget always ends; the same input always gives the same walk.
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

// ---------------------------------------------------------------------------------------------------------------
// Planner settings and routes (planner.hpp): validate() enforces each written rule.

TEST(PlannerContract, SettingsRules) {
  EXPECT_TRUE(validate(PlannerSettings{}).ok());
  auto refused = [](auto change) {
    PlannerSettings s;
    change(s);
    auto status = validate(s);
    if (status.ok()) return false;
    EXPECT_EQ(status.error().kind, ErrorKind::invalid_argument);
    EXPECT_FALSE(status.error().field.empty()) << status.error().message;
    return true;
  };
  EXPECT_TRUE(refused([](PlannerSettings& s) { s.lookahead = -1; }));
  EXPECT_TRUE(refused([](PlannerSettings& s) { s.lookahead = 7; }));
  EXPECT_TRUE(refused([](PlannerSettings& s) { s.lookahead = std::numeric_limits<int>::min(); }));
  EXPECT_TRUE(refused([](PlannerSettings& s) { s.resolution = 0; }));
  EXPECT_TRUE(refused([](PlannerSettings& s) { s.resolution = 0.004; }));
  EXPECT_TRUE(refused([](PlannerSettings& s) { s.resolution = 0.21; }));
  EXPECT_TRUE(refused([](PlannerSettings& s) { s.node_budget = 0; }));
  EXPECT_TRUE(refused([](PlannerSettings& s) { s.time_budget = 0; }));
  EXPECT_TRUE(refused([](PlannerSettings& s) { s.time_budget = -1; }));
  EXPECT_TRUE(refused([](PlannerSettings& s) { s.time_budget = 3601; }));
  for (double v : hostile_values) {
    EXPECT_TRUE(refused([v](PlannerSettings& s) { s.resolution = v; })) << v;
    EXPECT_TRUE(refused([v](PlannerSettings& s) { s.time_budget = v; })) << v;
    if (v == 1e308) continue;  // a finite weight >= 0, however large, is allowed (tested below)
    EXPECT_TRUE(refused([v](PlannerSettings& s) { s.weights.per_step = v; })) << v;
    EXPECT_TRUE(refused([v](PlannerSettings& s) { s.weights.length_deviation = v; })) << v;
    EXPECT_TRUE(refused([v](PlannerSettings& s) { s.weights.climb = v; })) << v;
    EXPECT_TRUE(refused([v](PlannerSettings& s) { s.weights.drop = v; })) << v;
  }
  EXPECT_TRUE(refused([](PlannerSettings& s) { s.weights.climb = -1; }));
  // The edges of the documented ranges are allowed.
  EXPECT_FALSE(refused([](PlannerSettings& s) { s.lookahead = 0; }));
  EXPECT_FALSE(refused([](PlannerSettings& s) { s.lookahead = 6; }));
  EXPECT_FALSE(refused([](PlannerSettings& s) { s.resolution = 0.005; }));
  EXPECT_FALSE(refused([](PlannerSettings& s) { s.node_budget = 1; }));
  EXPECT_FALSE(refused([](PlannerSettings& s) { s.time_budget = 3600; }));
}

TEST(PlannerContract, HugeWeightsPlanWithoutOverflowTrouble) {
  // Costs of 1e308 per step overflow to infinity when added up; the optimal search must still end, either
  // with a plan or saying why not.
  const TerrainFeature features[] = {TerrainFeature::flat(1.5), TerrainFeature::step(0.1),
                                     TerrainFeature::flat(1.5)};
  const Terrain t = *Terrain::from_features(features);
  PlannerSettings s;
  s.search = Search::optimal;
  s.weights = {1e308, 1e308, 1e308, 1e308};
  auto plan = plan_route(t, Body{}, s, Route{0.3, 2.7});
  if (!plan.ok()) {
    EXPECT_EQ(plan.error().kind, ErrorKind::no_plan);
    EXPECT_FALSE(plan.error().message.empty());
  }
}

TEST(PlannerContract, InvalidSearchEnumIsRefused) {
  const Terrain t = flat_terrain();
  for (int search : {7, -1, 2}) {
    PlannerSettings s;
    s.search = static_cast<Search>(search);
    const Status status = validate(s);
    ASSERT_FALSE(status.ok()) << "search = " << search << " was accepted";
    EXPECT_EQ(status.error().kind, ErrorKind::invalid_argument);
    EXPECT_EQ(status.error().field, "search");
    EXPECT_NE(status.error().message.find(std::to_string(search)), std::string::npos)
        << status.error().message;
    EXPECT_EQ(plan_route(t, Body{}, s, Route{0.5, 3}).error().kind, ErrorKind::invalid_argument);
    EXPECT_EQ(LiveWalker::start(t, Body{}, s, Route{0.5, 3}).error().field, "search");
  }
}

TEST(PlannerContract, RouteRules) {
  EXPECT_TRUE(validate(Route{0, 1}).ok());
  for (double v : hostile_values) {
    EXPECT_FALSE(validate(Route{v, 1}).ok()) << v;
    EXPECT_FALSE(validate(Route{0, v}).ok()) << v;
  }
  EXPECT_FALSE(validate(Route{0, max_terrain_extent * 2}).ok());
}

TEST(PlannerContract, PlanRouteRefusesBadArguments) {
  const Terrain t = flat_terrain();
  PlannerSettings bad_settings;
  bad_settings.node_budget = 0;
  EXPECT_EQ(plan_route(t, Body{}, bad_settings, Route{0.5, 3}).error().kind, ErrorKind::invalid_argument);
  EXPECT_EQ(plan_route(t, Body{}, {}, Route{nan_value, 3}).error().kind, ErrorKind::invalid_argument);
  EXPECT_EQ(plan_route(t, Body{}, {}, Route{0.5, inf_value}).error().kind, ErrorKind::invalid_argument);
  Body bad_body;
  bad_body.gait.speed = -1;
  EXPECT_EQ(plan_route(t, bad_body, {}, Route{0.5, 3}).error().kind, ErrorKind::invalid_argument);
  // No foot can stand at the start: off the terrain, or over a gap.
  EXPECT_EQ(plan_route(t, Body{}, {}, Route{-3, 3}).error().kind, ErrorKind::invalid_argument);
  const TerrainFeature gap[] = {TerrainFeature::flat(1), TerrainFeature::gap(1), TerrainFeature::flat(2)};
  EXPECT_EQ(plan_route(*Terrain::from_features(gap), Body{}, {}, Route{1.5, 3.5}).error().kind,
            ErrorKind::invalid_argument);
}

TEST(PlannerContract, GoalAtOrBehindTheStartHasNoSteps) {
  const Terrain t = flat_terrain();
  for (double to : {3.0, 2.0, 0.5}) {
    auto plan = plan_route(t, Body{}, {}, Route{3.0, to});
    ASSERT_TRUE(plan.ok()) << to << ": " << plan.error().message;
    EXPECT_EQ(plan->footholds.size(), 1u) << to;
  }
}

TEST(PlannerContract, CacheMadeForAnotherRouteIsRefused) {
  const Terrain t = flat_terrain();
  StepCache cache(t, Body{}, 1.0, 0.02);
  EXPECT_EQ(plan_route(t, Body{}, {}, Route{0.5, 3}, cache).error().kind, ErrorKind::invalid_argument);
  StepCache other_resolution(t, Body{}, 0.5, 0.05);
  EXPECT_EQ(plan_route(t, Body{}, {}, Route{0.5, 3}, other_resolution).error().kind,
            ErrorKind::invalid_argument);
  StepCache fits(t, Body{}, 0.5, 0.02);
  EXPECT_TRUE(plan_route(t, Body{}, {}, Route{0.5, 3}, fits).ok());
}

// rebind keeps the known steps exactly when the new body differs only in what synthesise_step does not read
// (the gait's speed and step_length, the joint speed limit) and forgets them on any other change.
TEST(PlannerContract, RebindKeepsStepsOnlyForTimingAndPreferredLength) {
  const Terrain t = flat_terrain();
  using Change = void (*)(Body&);
  const std::pair<const char*, Change> kept[] = {
      {"speed", [](Body& b) { b.gait.speed = 0.8; }},
      {"step_length", [](Body& b) { b.gait.step_length = 0.5; }},
      {"max_joint_speed", [](Body& b) { b.limits.max_joint_speed = 100 * degrees; }},
  };
  const std::pair<const char*, Change> forgotten[] = {
      {"thigh", [](Body& b) { b.geometry.thigh = 0.43; }},
      {"shank", [](Body& b) { b.geometry.shank = 0.43; }},
      {"ankle_height", [](Body& b) { b.geometry.ankle_height = 0.07; }},
      {"heel_length", [](Body& b) { b.geometry.heel_length = 0.06; }},
      {"toe_length", [](Body& b) { b.geometry.toe_length = 0.18; }},
      {"hip_width", [](Body& b) { b.geometry.hip_width = 0.2; }},
      {"hip", [](Body& b) { b.limits.hip.max = 90 * degrees; }},
      {"knee", [](Body& b) { b.limits.knee.max = 130 * degrees; }},
      {"ankle", [](Body& b) { b.limits.ankle.min = -35 * degrees; }},
      {"max_heel_rise", [](Body& b) { b.limits.max_heel_rise = 45 * degrees; }},
      {"lift_height", [](Body& b) { b.gait.lift_height = 0.04; }},
      {"clearance", [](Body& b) { b.gait.clearance = 0.03; }},
      {"edge_margin", [](Body& b) { b.gait.edge_margin = 0.01; }},
  };
  auto known_after = [&](Change change) {
    StepCache cache(t, Body{}, 0.5, 0.02);
    EXPECT_TRUE(cache.feasible(0, 30));
    EXPECT_EQ(cache.known_steps(), 1u);
    Body body;
    change(body);
    cache.rebind(body);
    return cache.known_steps();
  };
  for (const auto& [name, change] : kept) EXPECT_EQ(known_after(change), 1u) << name;
  for (const auto& [name, change] : forgotten) EXPECT_EQ(known_after(change), 0u) << name;
}

// ---------------------------------------------------------------------------------------------------------------
// Budgets (planner.hpp, "Budgets"): every planning call stops after node_budget nodes or time_budget seconds
// with no_plan saying which ran out; so planning always ends.

TEST(PlannerBudget, OneNodeEndsAtOnceSayingSo) {
  const Terrain t = flat_terrain();
  for (Search search : {Search::paper, Search::optimal}) {
    PlannerSettings s;
    s.search = search;
    s.node_budget = 1;
    auto plan = plan_route(t, Body{}, s, Route{0.5, 5});
    ASSERT_FALSE(plan.ok()) << to_string(search);
    EXPECT_EQ(plan.error().kind, ErrorKind::no_plan);
    EXPECT_NE(plan.error().message.find("node budget"), std::string::npos) << plan.error().message;
    EXPECT_TRUE(std::isfinite(plan.error().x)) << plan.error().message;
  }
}

TEST(PlannerBudget, NodeBudgetEndsAnExplodingSearch) {
  // The paper planner six steps ahead without reuse just before a wall: no six steps fit before it, and the
  // depth-first search, with tens of candidates per level, takes long to find that out; a small budget ends
  // it at the first call, saying so.
  const Terrain t = walled_terrain(1.0);
  PlannerSettings s;
  s.lookahead = 6;
  s.reuse_feasibility = false;
  s.node_budget = 20;
  s.time_budget = 3600;
  const auto start = std::chrono::steady_clock::now();
  auto plan = plan_route(t, Body{}, s, Route{0.3, 3.5});
  const double seconds = seconds_since(start);
  ASSERT_FALSE(plan.ok());
  EXPECT_EQ(plan.error().kind, ErrorKind::no_plan);
  EXPECT_NE(plan.error().message.find("node budget"), std::string::npos) << plan.error().message;
  EXPECT_LT(seconds, 60 * time_scale());
  EXPECT_LE(plan.error().x, 1.0) << plan.error().message;
  EXPECT_GE(plan.error().x, 0.3) << plan.error().message;
}

TEST(PlannerBudget, ExhaustedSearchEndsWithoutTheBudget) {
  // The same search with a budget large enough: it ends by itself, having tried everything.
  const Terrain t = walled_terrain(1.0);
  PlannerSettings s;
  s.lookahead = 6;
  s.node_budget = 1'000'000;
  auto plan = plan_route(t, Body{}, s, Route{0.3, 3.5});
  ASSERT_FALSE(plan.ok());
  EXPECT_EQ(plan.error().kind, ErrorKind::no_plan);
  EXPECT_LE(plan.error().x, 1.0) << plan.error().message;
}

TEST(PlannerBudget, TimeBudgetEndsTheSearch) {
  const Terrain t = walled_terrain(1.0);
  PlannerSettings s;
  s.lookahead = 6;
  s.reuse_feasibility = false;
  s.node_budget = std::numeric_limits<std::size_t>::max();
  s.time_budget = 0.3;
  const auto start = std::chrono::steady_clock::now();
  auto plan = plan_route(t, Body{}, s, Route{0.3, 3.5});
  const double seconds = seconds_since(start);
  ASSERT_FALSE(plan.ok());
  EXPECT_EQ(plan.error().kind, ErrorKind::no_plan);
  EXPECT_NE(plan.error().message.find("time budget"), std::string::npos) << plan.error().message;
  ASSERT_LT(seconds, 120 * time_scale()) << plan.error().message;
  EXPECT_LT(seconds, 0.3 + 1.0 * time_scale()) << plan.error().message;
}

// The longest single synthesise_step over the steps a search from `from` towards the wall of walled_terrain
// tries: the planner's unit of work between two readings of its clock. The smallest of three rounds, so a
// round in which the process was descheduled does not count.
double longest_step_synthesis(const Terrain& t, double from, double to) {
  const Body body;
  const StepRange range = step_range(body);
  double least_longest = inf_value;
  for (int round = 0; round < 3; ++round) {
    double longest = 0;
    for (double a = from; a <= to; a += 0.1) {
      for (double length = range.min; length <= range.max; length += 0.06) {
        const auto ha = foothold_at(t, body, a), hb = foothold_at(t, body, a + length);
        if (!ha || !hb) continue;
        const auto start = std::chrono::steady_clock::now();
        (void)synthesise_step(t, body, *ha, *hb);
        longest = std::max(longest, seconds_since(start));
      }
    }
    least_longest = std::min(least_longest, longest);
  }
  return least_longest;
}

// planner.hpp, Budgets: the clock is read at every node and after every step synthesis, so a time budget is
// overrun by about one step synthesis at most, however many candidates a node has. Measured with a 1 ms
// budget on a search that needs far longer (six steps ahead to a wall, nothing reused); the bound is two of
// the longest syntheses measured here (so it does not depend on the machine's speed) plus 2 ms for the rest
// of the call (scaled in slow builds). The median of five runs, so one descheduled run does not fail it.
TEST(PlannerBudget, OneMillisecondBudgetIsOverrunByAtMostAboutOneStepSynthesis) {
  const Terrain t = walled_terrain(1.0);
  const double longest = longest_step_synthesis(t, 0.3, 1.0);
  for (Search search : {Search::paper, Search::optimal}) {
    PlannerSettings s;
    s.search = search;
    s.lookahead = 6;
    s.reuse_feasibility = false;
    s.node_budget = std::numeric_limits<std::size_t>::max();
    s.time_budget = 1e-3;
    std::vector<double> overruns;
    for (int run = 0; run < 5; ++run) {
      const auto start = std::chrono::steady_clock::now();
      auto plan = plan_route(t, Body{}, s, Route{0.3, 3.5});
      const double seconds = seconds_since(start);
      ASSERT_FALSE(plan.ok()) << to_string(search);
      EXPECT_EQ(plan.error().kind, ErrorKind::no_plan);
      EXPECT_NE(plan.error().message.find("time budget"), std::string::npos) << plan.error().message;
      overruns.push_back(seconds - s.time_budget);
    }
    std::sort(overruns.begin(), overruns.end());
    const double median = overruns[2], bound = 2 * longest + 2e-3 * time_scale();
    std::printf(
        "%s: 1 ms budget overrun by %.3f ms (median of 5; worst %.3f ms); longest step synthesis "
        "%.3f ms; bound %.3f ms\n",
        to_string(search), median * 1e3, overruns.back() * 1e3, longest * 1e3, bound * 1e3);
    EXPECT_LE(median, bound) << to_string(search) << ": a 1 ms budget took " << (median + 1e-3) * 1e3
                             << " ms; the longest step synthesis is " << longest * 1e3 << " ms";
  }
}

TEST(PlannerBudget, OptimalSearchEndsWithoutABudgetOnABlockedRoute) {
  // "The optimal search only considers footholds from route.from to one longest step beyond the goal, so it
  // ends even with an unlimited budget."
  const Terrain t = walled_terrain(1.5);
  PlannerSettings s;
  s.search = Search::optimal;
  s.node_budget = std::numeric_limits<std::size_t>::max();
  s.time_budget = 3600;
  const auto start = std::chrono::steady_clock::now();
  auto plan = plan_route(t, Body{}, s, Route{0.3, 3.5});
  ASSERT_FALSE(plan.ok());
  EXPECT_EQ(plan.error().kind, ErrorKind::no_plan);
  EXPECT_LT(seconds_since(start), 120 * time_scale());
  EXPECT_LE(plan.error().x, 1.5) << plan.error().message;
}

// ---------------------------------------------------------------------------------------------------------------
// The live walker and walk_route (planner.hpp).

TEST(LiveWalkerContract, BadStartIsRefused) {
  const Terrain t = flat_terrain();
  EXPECT_FALSE(LiveWalker::start(t, Body{}, {}, Route{nan_value, 3}).ok());
  PlannerSettings s;
  s.time_budget = 0;
  EXPECT_FALSE(LiveWalker::start(t, Body{}, s, Route{0.5, 3}).ok());
  EXPECT_FALSE(LiveWalker::start(t, Body{}, {}, Route{0.5, 3}, WalkOptions{0}).ok());
}

TEST(LiveWalkerContract, BadCommandsAreRefusedAndQueueNothing) {
  const Terrain t = flat_terrain();
  auto walker = LiveWalker::start(t, Body{}, {}, Route{0.5, 4});
  ASSERT_TRUE(walker.ok()) << walker.error().message;
  for (double v : hostile_values) {
    WalkInput speed{0.0, v, {}, {}, {}}, step{0.0, {}, v, {}, {}}, lift{0.0, {}, {}, v, {}},
        goal{0.0, {}, {}, {}, v};
    EXPECT_FALSE(walker->command(speed).ok()) << v;
    EXPECT_FALSE(walker->command(step).ok()) << v;
    EXPECT_FALSE(walker->command(lift).ok()) << v;
    EXPECT_FALSE(walker->command(goal).ok()) << v;
  }
  WalkInput zero_speed{0.0, 0.0, {}, {}, {}};
  EXPECT_FALSE(walker->command(zero_speed).ok());
  // Nothing was queued: the walk goes on with the body it started with.
  auto first = walker->next_step();
  ASSERT_TRUE(first.ok()) << first.error().message;
  EXPECT_DOUBLE_EQ(walker->body().gait.speed, Body{}.gait.speed);
}

TEST(LiveWalkerContract, AfterTheEndNextStepDoesNotCrash) {
  const Terrain t = flat_terrain();
  auto walker = LiveWalker::start(t, Body{}, {}, Route{0.5, 2});
  ASSERT_TRUE(walker.ok());
  int calls = 0;
  while (!walker->done() && calls < 100) {
    ASSERT_TRUE(walker->next_step().ok());
    ++calls;
  }
  ASSERT_TRUE(walker->done());
  const std::size_t frames = walker->motion().frames.size();
  for (int i = 0; i < 3; ++i) {
    auto more = walker->next_step();  // not documented: must not crash, nor add frames
    if (more.ok()) {
      EXPECT_TRUE(more->finished);
    }
  }
  EXPECT_EQ(walker->motion().frames.size(), frames);
}

TEST(WalkRouteContract, NonFiniteInputsAreRefused) {
  const Terrain t = flat_terrain();
  for (double v : hostile_values) {
    std::vector<WalkInput> inputs = {WalkInput{1.0, v, {}, {}, {}}};
    auto m = walk_route(t, Body{}, {}, Route{0.5, 4}, inputs);
    ASSERT_FALSE(m.ok()) << v;
    EXPECT_EQ(m.error().kind, ErrorKind::invalid_argument) << v;
  }
}

// ---------------------------------------------------------------------------------------------------------------
// Determinism: the same arguments give the same walk, value for value.

TEST(Determinism, SameArgumentsSameWalk) {
  const TerrainFeature features[] = {TerrainFeature::flat(2), TerrainFeature::stairs(3, 0.15, 0.32),
                                     TerrainFeature::flat(1.5), TerrainFeature::block(0.1, 0.1),
                                     TerrainFeature::flat(1.5)};
  const Terrain t = *Terrain::from_features(features);
  for (Search search : {Search::paper, Search::optimal}) {
    PlannerSettings s;
    s.search = search;
    s.time_budget = 3600;  // a time budget makes the plan depend on the machine's speed; nodes do not
    const std::vector<WalkInput> inputs = {WalkInput{1.5, 1.0, {}, {}, {}}};
    auto a = walk_route(t, Body{}, s, Route{0.3, 5.4}, inputs);
    auto b = walk_route(t, Body{}, s, Route{0.3, 5.4}, inputs);
    ASSERT_TRUE(a.ok() && b.ok()) << to_string(search) << ": " << (a.ok() ? b : a).error().message;
    ASSERT_EQ(a->frames.size(), b->frames.size());
    ASSERT_EQ(a->footsteps.size(), b->footsteps.size());
    for (std::size_t i = 0; i < a->frames.size(); ++i) {
      const Frame &x = a->frames[i], &y = b->frames[i];
      ASSERT_TRUE(x.time == y.time && x.pelvis == y.pelvis && x.left.hip == y.left.hip &&
                  x.left.knee == y.left.knee && x.left.ankle == y.left.ankle && x.right.hip == y.right.hip &&
                  x.right.knee == y.right.knee && x.right.ankle == y.right.ankle)
          << to_string(search) << ": frame " << i << " differs";
    }
    for (std::size_t i = 0; i < a->footsteps.size(); ++i) {
      EXPECT_EQ(a->footsteps[i].hold.x, b->footsteps[i].hold.x);
    }
  }
}

}  // namespace
