// Footsteps people would take (planner.hpp: Stairs and gradual steps): one tread per step on generated
// staircases up and down with landings, successive level steps within max_length_change on the shipped
// worlds' terrains and on random courses wherever the terrain leaves a way to keep it, two risers a step when
// the settings ask for it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <deque>
#include <optional>
#include <set>

#include "course.hpp"
#include "stride/planner.hpp"
#include "walk_checks.hpp"

namespace stride {
namespace {

// A flight of `count` steps, a 1.2 m landing, another flight, all going up (rise > 0) or down.
Terrain staircase(double rise, double tread, int count) {
  return Terrain::from_features(
             std::vector{TerrainFeature::flat(2), TerrainFeature::stairs(count, rise, tread),
                         TerrainFeature::flat(1.2), TerrainFeature::stairs(count, rise, tread),
                         TerrainFeature::flat(2)})
      .value();
}

// The level runs of the terrain (treads, landings, floors), in order of x.
std::vector<std::pair<double, double>> surfaces_of(const Terrain& terrain) {
  std::vector<std::pair<double, double>> out;
  double z = std::nan("");
  for (const TerrainSegment& s : terrain.segments()) {
    if (!out.empty() && s.z0 == z && out.back().second == s.x0) {
      out.back().second = s.x1;
    } else {
      out.push_back({s.x0, s.x1});
      z = s.z0;
    }
  }
  return out;
}

// Checks a plan on a staircase: no step changes height by more than one riser, and every tread (a surface
// shorter than a metre) carries exactly one foothold, so the treads are used once each by alternating feet.
void expect_one_tread_per_step(const Terrain& terrain, const Plan& plan, double rise,
                               const std::string& what) {
  for (std::size_t i = 1; i < plan.footholds.size(); ++i) {
    EXPECT_LE(std::abs(plan.footholds[i].height - plan.footholds[i - 1].height), std::abs(rise) + 1e-9)
        << what << ": step " << i << " to x = " << plan.footholds[i].x;
  }
  for (const auto& [x0, x1] : surfaces_of(terrain)) {
    if (x1 - x0 > 1.0) continue;  // a floor or landing
    int on_it = 0;
    for (const Foothold& f : plan.footholds) on_it += f.x > x0 && f.x < x1;
    EXPECT_EQ(on_it, 1) << what << ": tread " << x0 << " - " << x1;
  }
}

// Rise 0.10-0.20 m by 0.02, tread 0.25-0.40 m by 0.03, up and down, with a landing. A 0.25 m tread holds the
// default foot with its margins at one x only: the planner places the foot there from the grid point whose
// cell holds it (planner.hpp, Candidates), and every foothold has the whole foot on its tread.
TEST(PlannerGaitRules, GeneratedStaircasesUseEveryTreadOnce) {
  const Body body;
  int plans = 0;
  for (double direction : {1.0, -1.0}) {
    for (int r = 0; r <= 5; ++r) {
      for (int t = 0; t <= 5; ++t) {
        const double rise = direction * (0.10 + 0.02 * r), tread = 0.25 + 0.03 * t;
        const Terrain terrain = staircase(rise, tread, 4);
        const Route route{0.3, terrain.end_x() - 1.0};
        PlannerSettings settings;
        for (Search search : {Search::paper, Search::optimal}) {
          if (search == Search::optimal && (r + t) % 3 != 0) continue;  // a third of the grid, for time
          settings.search = search;
          char what[120];
          std::snprintf(what, sizeof what, "%s rise %.2f tread %.2f", to_string(search), rise, tread);
          const Result<Plan> plan = plan_route(terrain, body, settings, route);
          ASSERT_TRUE(plan.ok()) << what << ": " << plan.error().message;
          expect_one_tread_per_step(terrain, *plan, rise, what);
          for (const Foothold& f : plan->footholds) {
            const std::optional<Foothold> whole = foothold_at(terrain, body, f.x);
            EXPECT_TRUE(whole && whole->height == f.height) << what << ": foot at x = " << f.x;
          }
          ++plans;
        }
      }
    }
  }
  EXPECT_GE(plans, 96);
}

// The stairs grid of the CLI's tests (stride stairs --count 5: 1.5 m lead-in, the flight, for up-down a 1.2 m
// landing and the flight down, 1.5 m run-out, the route from 0.3 m to 0.5 m before the end), with 0.25 and
// 0.40 m treads added, planned and walked with the default settings: one tread per step, and every frame
// passes the per-frame checks (walk_checks.hpp).
TEST(PlannerGaitRules, CliStairsGridWalksOneTreadPerStepWithThePerFrameChecks) {
  const Body body;
  int walks = 0;
  for (int mode = 0; mode < 3; ++mode) {  // up, down, up-down
    for (double rise : {0.10, 0.15, 0.20}) {
      for (double tread : {0.25, 0.26, 0.30, 0.35, 0.40}) {
        std::vector<TerrainFeature> features{TerrainFeature::flat(1.5),
                                             TerrainFeature::stairs(5, mode == 1 ? -rise : rise, tread)};
        if (mode == 2) {
          features.push_back(TerrainFeature::flat(1.2));
          features.push_back(TerrainFeature::stairs(5, -rise, tread));
        }
        features.push_back(TerrainFeature::flat(1.5));
        const Terrain terrain = Terrain::from_features(features).value();
        const Route route{0.3, std::round((terrain.end_x() - 0.5) * 1000) / 1000};
        char what[120];
        std::snprintf(what, sizeof what, "%s rise %.2f tread %.2f",
                      mode == 0   ? "up"
                      : mode == 1 ? "down"
                                  : "up-down",
                      rise, tread);
        const Result<Plan> plan = plan_route(terrain, body, PlannerSettings{}, route);
        ASSERT_TRUE(plan.ok()) << what << ": " << plan.error().message;
        expect_one_tread_per_step(terrain, *plan, rise, what);
        const Result<Motion> motion = walk_route(terrain, body, PlannerSettings{}, route);
        ASSERT_TRUE(motion.ok()) << what << ": " << motion.error().message;
        const auto failures = testing::check_walk(terrain, *motion);
        EXPECT_TRUE(failures.empty()) << what << ":\n" << testing::join(failures);
        ++walks;
      }
    }
  }
  EXPECT_EQ(walks, 45);
}

TEST(PlannerGaitRules, TwoRisersAStepWhenTheSettingsAskForIt) {
  const Body body;
  const Terrain terrain =
      Terrain::from_features(std::vector{TerrainFeature::flat(2), TerrainFeature::stairs(8, 0.15, 0.30),
                                         TerrainFeature::flat(2)})
          .value();
  PlannerSettings settings;
  settings.stair_stride = 2;
  for (Search search : {Search::paper, Search::optimal}) {
    settings.search = search;
    const Result<Plan> plan = plan_route(terrain, body, settings, Route{0.3, 5.9});
    ASSERT_TRUE(plan.ok()) << plan.error().message;
    int double_risers = 0;
    for (std::size_t i = 1; i < plan->footholds.size(); ++i) {
      double_risers += std::abs(plan->footholds[i].height - plan->footholds[i - 1].height - 0.30) < 1e-9;
    }
    EXPECT_GE(double_risers, 3) << to_string(search);
  }
  settings.stair_stride = 3;
  EXPECT_FALSE(validate(settings).ok());
}

// Pairs of successive level steps whose lengths differ by more than max_length_change.
int abrupt_changes(const Plan& plan) {
  int count = 0;
  const auto& f = plan.footholds;
  for (std::size_t i = 2; i < f.size(); ++i) {
    const bool level = f[i].height == f[i - 1].height && f[i - 1].height == f[i - 2].height;
    if (level && std::abs((f[i].x - f[i - 1].x) - (f[i - 1].x - f[i - 2].x)) > max_length_change + 1e-9) {
      ++count;
    }
  }
  return count;
}

// The shipped worlds' terrains (worlds/*.xml), each with its route.
struct Shipped {
  const char* name;
  std::vector<TerrainFeature> features;
  Route route;
};
std::vector<Shipped> shipped_worlds() {
  using F = TerrainFeature;
  return {
      {"flat", {F::flat(6)}, {0.3, 5.0}},
      {"trap", {F::flat(2), F::step(-0.2), F::flat(0.36), F::step(0.4), F::flat(2)}, {0.3, 4.0}},
      {"gaps",
       {F::flat(2), F::gap(0.2), F::flat(1.5), F::gap(0.3), F::flat(1.5), F::gap(0.35), F::flat(2)},
       {0.3, 7.3}},
      {"stairs-up", {F::flat(2), F::stairs(8, 0.15, 0.30), F::flat(2)}, {0.3, 5.9}},
      {"stairs-down", {F::flat(2), F::stairs(8, -0.15, 0.30), F::flat(2)}, {0.3, 5.9}},
  };
}

TEST(PlannerGaitRules, LevelStepsChangeGraduallyOnTheShippedWorlds) {
  const Body body;
  for (const Shipped& world : shipped_worlds()) {
    const Terrain terrain = Terrain::from_features(world.features).value();
    PlannerSettings settings;
    for (Search search : {Search::paper, Search::optimal}) {
      settings.search = search;
      const Result<Plan> plan = plan_route(terrain, body, settings, world.route);
      ASSERT_TRUE(plan.ok()) << world.name << " " << to_string(search) << ": " << plan.error().message;
      EXPECT_EQ(abrupt_changes(*plan), 0) << world.name << " " << to_string(search);
    }
  }
}

// Whether a plan keeping the gradual-step rule reaches the goal: breadth-first over (foothold, length of the
// level step that led there), written apart from the planner.
bool gradual_way_exists(StepCache& cache, const Body& body, const Route& route) {
  const double res = cache.resolution();
  const StepRange range = step_range(body);
  const long shortest = std::max(1L, static_cast<long>(std::ceil(range.min / res - 1e-9)));
  const long longest = std::max(shortest, static_cast<long>(std::floor(range.max / res + 1e-9)));
  if (!cache.foothold(0)) return false;
  std::set<std::pair<long, long>> seen{{0, 0}};
  std::deque<std::pair<long, long>> queue{{0, 0}};
  while (!queue.empty()) {
    const auto [k, led] = queue.front();
    queue.pop_front();
    if (cache.x(k) >= route.to - 0.5 * res) return true;
    for (long l = shortest; l <= longest; ++l) {
      const long c = k + l;
      const std::optional<Foothold> a = cache.foothold(k), b = cache.foothold(c);
      if (!b) continue;
      const bool level = a->height == b->height;
      // The lengths are the footholds' distances (a foot may stand off its grid point, within its cell).
      if (level && led > 0 &&
          std::abs((b->x - a->x) - (a->x - cache.foothold(k - led)->x)) > max_length_change + 1e-9)
        continue;
      const std::pair<long, long> next{c, level ? l : 0};
      if (seen.count(next) || !cache.feasible(k, c)) continue;
      seen.insert(next);
      queue.push_back(next);
    }
  }
  return false;
}

TEST(PlannerGaitRules, RandomCoursesKeepTheGradualRuleWhereTheyCan) {
  const Body body;
  testing::CourseGenerator generator(424242);
  int kept_possible = 0, optimal_kept = 0, paper_kept = 0, paper_plans = 0;
  for (int i = 0; i < 100; ++i) {
    const testing::Course course = generator.next(1);
    const Terrain terrain = Terrain::from_features(course.features).value();
    const Route route{course.from, course.to};
    PlannerSettings settings;
    settings.resolution = 0.05;  // coarser than the default, for time (as the course test)
    StepCache cache(terrain, body, route.from, settings.resolution);
    const bool possible = gradual_way_exists(cache, body, route);
    kept_possible += possible;
    settings.search = Search::optimal;
    const Result<Plan> optimal = plan_route(terrain, body, settings, route, cache);
    if (possible) {
      ASSERT_TRUE(optimal.ok()) << course.description;
      EXPECT_EQ(abrupt_changes(*optimal), 0) << "course " << i << ": " << course.description;
      optimal_kept += abrupt_changes(*optimal) == 0;
    }
    settings.search = Search::paper;
    const Result<Plan> paper = plan_route(terrain, body, settings, route, cache);
    if (paper.ok() && possible) {
      ++paper_plans;
      paper_kept += abrupt_changes(*paper) == 0;
    }
  }
  std::printf(
      "[ gradual  ] a rule-keeping way on %d of 100 courses; optimal keeps it on %d, paper n=3 on %d of %d\n",
      kept_possible, optimal_kept, paper_kept, paper_plans);
  EXPECT_GT(kept_possible, 50);
  EXPECT_GE(paper_kept * 10, paper_plans * 9);  // the paper planner's look-ahead sees most ways
}

}  // namespace
}  // namespace stride
