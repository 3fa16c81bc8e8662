// 500 seeded random courses (stairs up and down, landings, blocks, gaps, traps).
//   - An exhaustive breadth-first search over the same candidate footholds (its own search code and candidate
//     rule, written from planner.hpp's comment) decides whether a way to the goal exists. It asks the same
//     StepCache as the planners for each step's feasibility, so a course's steps are synthesised once for all
//     five searches (StepCacheAgreesWithTheEngine checks the cache against synthesise_step itself).
//   - The cost-optimal planner must reach the goal on every course where one does, and report no way (naming
//     the furthest reachable foothold, the same one the exhaustive search finds) on the rest.
//   - The paper's planner with n = 1, 3, 5 runs on the same courses; its success rates are printed; it never
//     succeeds where no way exists.
//   - Every successful plan is synthesised with walk() and the walk must pass check_walk.
// The candidate spacing is 4 cm here (the default is 2 cm) to keep the exhaustive search quick: 500 courses
// in a few tens of seconds.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <map>
#include <random>
#include <set>

#include "course.hpp"
#include "stride/planner.hpp"
#include "walk_checks.hpp"

namespace stride {
namespace {

constexpr int course_count = 500;
constexpr double test_resolution = 0.05;

struct Exhaustive {
  bool reachable = false;
  double furthest = 0;  // furthest foothold reached (before the goal), m
  std::size_t syntheses = 0;
};

// Breadth-first reachability over the candidate footholds of planner.hpp: grid points k (their footholds
// where the cache places them: CandidatesStandWholeWithinTheirCell checks that), step lengths k * resolution
// from ceil(min / res) to floor(max / res) of step_range, the goal reached at a foothold x >= to - res / 2.
// Written apart from the planner's searches on purpose.
Exhaustive exhaustive_search(const Body& body, const Route& route, double res, StepCache& cache) {
  const StepRange range = step_range(body);
  const long shortest = std::max(1L, static_cast<long>(std::ceil(range.min / res - 1e-9)));
  const long longest = std::max(shortest, static_cast<long>(std::floor(range.max / res + 1e-9)));
  auto hold = [&](long k) { return cache.foothold(k); };
  auto x_of = [&](long k) { return hold(k)->x; };
  Exhaustive out;
  out.furthest = route.from;
  if (!hold(0)) return out;
  std::set<long> seen{0};
  std::deque<long> queue{0};
  while (!queue.empty()) {
    const long k = queue.front();
    queue.pop_front();
    if (x_of(k) >= route.to - 0.5 * res) {
      out.reachable = true;
      return out;
    }
    out.furthest = std::max(out.furthest, x_of(k));
    for (long l = shortest; l <= longest; ++l) {
      const long c = k + l;
      if (seen.count(c) || !hold(c)) continue;
      ++out.syntheses;
      if (!cache.feasible(k, c)) continue;
      seen.insert(c);
      queue.push_back(c);
    }
  }
  return out;
}

TEST(PlannerCourses, StepCacheAgreesWithTheEngine) {
  const Body body;
  testing::CourseGenerator generator(7);
  std::mt19937 rng(11);
  int feasible = 0;
  for (int i = 0; i < 10; ++i) {
    const testing::Course course = generator.next(2);
    const Terrain terrain = Terrain::from_features(course.features).value();
    StepCache cache(terrain, body, course.from, test_resolution);
    for (int j = 0; j < 20; ++j) {
      const std::int64_t a = rng() % 80, b = a + 3 + rng() % 14;
      // The cache's footholds (a grid point's foot may stand off it, within its cell: planner.hpp).
      const std::optional<Foothold> fa = cache.foothold(a), fb = cache.foothold(b);
      const bool engine = fa && fb && synthesise_step(terrain, body, *fa, *fb).ok();
      EXPECT_EQ(cache.feasible(a, b), engine) << course.description << " " << a << " -> " << b;
      EXPECT_EQ(cache.feasible(a, b), engine);  // and again, from the cache
      EXPECT_EQ(cache.step(a, b) != nullptr, engine);
      feasible += engine;
    }
  }
  EXPECT_GT(feasible, 0);
}

// planner.hpp, Candidates: a grid point's foot stands at its x if the whole foot fits there, otherwise at the
// nearest x of its cell where it fits, otherwise nowhere. Checked against foothold_at sampled across each cell
// every millimetre.
TEST(PlannerCourses, CandidatesStandWholeWithinTheirCell) {
  const Body body;
  testing::CourseGenerator generator(5);
  int moved = 0;
  for (int i = 0; i < 20; ++i) {
    const testing::Course course = generator.next(2);
    const Terrain terrain = Terrain::from_features(course.features).value();
    StepCache cache(terrain, body, course.from, test_resolution);
    for (std::int64_t k = 1; k < 120; ++k) {
      const double x = cache.x(k);
      const std::optional<Foothold> placed = cache.foothold(k);
      double nearest = std::nan("");  // the sampled x nearest to the grid point where the foot fits
      for (int mm = -25; mm < 25; ++mm) {
        const double at = x + 0.001 * mm;
        if (foothold_at(terrain, body, at) && !(std::abs(at - x) >= std::abs(nearest - x))) nearest = at;
      }
      if (foothold_at(terrain, body, x)) {
        ASSERT_TRUE(placed) << course.description << " k " << k;
        EXPECT_EQ(placed->x, x);
        continue;
      }
      // (A foot may fit over less than the millimetre between two samples: then only the planner sees it.)
      if (!placed) {
        EXPECT_TRUE(std::isnan(nearest)) << course.description << " k " << k << " fits at " << nearest;
        continue;
      }
      ++moved;
      EXPECT_GE(placed->x, x - 0.5 * test_resolution);
      EXPECT_LT(placed->x, x + 0.5 * test_resolution);
      const std::optional<Foothold> whole = foothold_at(terrain, body, placed->x);
      EXPECT_TRUE(whole && whole->height == placed->height) << course.description << " k " << k;
      if (!std::isnan(nearest)) {
        EXPECT_LE(std::abs(placed->x - x), std::abs(nearest - x) + 1e-9);
      }
    }
  }
  EXPECT_GT(moved, 0);
}

constexpr int lookaheads[3] = {1, 3, 5};

// What the course test counts over all courses.
struct Tally {
  int ways = 0, optimal_ok = 0;
  int paper_ok[3] = {0, 0, 0};
  int walks = 0, walk_failures = 0;
  std::size_t syntheses = 0;
  std::map<std::string, int> failing_kinds;
  double exhaustive_seconds = 0, planner_seconds = 0;
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// One course: the exhaustive search's verdict, the optimal planner against it, the paper planner for each n,
// and every distinct plan walked and checked frame by frame.
void run_course(const testing::Course& course, const Body& body, Tally& tally) {
  const Terrain terrain = Terrain::from_features(course.features).value();
  const Route route{course.from, course.to};
  StepCache cache(terrain, body, route.from, test_resolution);
  const auto t0 = std::chrono::steady_clock::now();
  const Exhaustive truth = exhaustive_search(body, route, test_resolution, cache);
  tally.exhaustive_seconds += seconds_since(t0);
  tally.syntheses += truth.syntheses;
  tally.ways += truth.reachable;

  std::set<std::vector<double>> walked;  // plans already walked on this course
  auto check_walk_of = [&](const Plan& plan, const char* who) {
    std::vector<double> xs;
    for (const Foothold& f : plan.footholds) xs.push_back(f.x);
    if (!walked.insert(xs).second) return;
    const Result<Motion> motion = walk(terrain, body, xs);
    ASSERT_TRUE(motion.ok()) << who << ": " << motion.error().message;
    ++tally.walks;
    const auto failures = testing::check_walk(terrain, *motion);
    if (!failures.empty()) {
      ++tally.walk_failures;
      ++tally.failing_kinds[course.description.substr(0, course.description.find(' '))];
    }
    EXPECT_TRUE(failures.empty()) << who << " walk fails check_walk:\n" << testing::join(failures);
  };

  PlannerSettings settings;
  settings.resolution = test_resolution;
  settings.search = Search::optimal;
  const auto t2 = std::chrono::steady_clock::now();
  const Result<Plan> optimal = plan_route(terrain, body, settings, route, cache);
  tally.planner_seconds += seconds_since(t2);
  if (truth.reachable) {
    EXPECT_TRUE(optimal.ok()) << optimal.error().message;
  } else {
    ASSERT_FALSE(optimal.ok());
    EXPECT_EQ(optimal.error().kind, ErrorKind::no_plan);
    EXPECT_NEAR(optimal.error().x, truth.furthest, 1e-9) << optimal.error().message;
  }
  if (optimal.ok()) {
    ++tally.optimal_ok;
    check_walk_of(*optimal, "optimal");
  }
  settings.search = Search::paper;
  for (int n = 0; n < 3; ++n) {
    settings.lookahead = lookaheads[n];
    const auto t3 = std::chrono::steady_clock::now();
    const Result<Plan> paper = plan_route(terrain, body, settings, route, cache);
    tally.planner_seconds += seconds_since(t3);
    if (!paper.ok()) {
      EXPECT_EQ(paper.error().kind, ErrorKind::no_plan);
      continue;
    }
    EXPECT_TRUE(truth.reachable);
    ++tally.paper_ok[n];
    check_walk_of(*paper, "paper");
  }
}

void print_tally(const Tally& t) {
  std::printf("[ courses  ] %d courses, a way exists on %d (exhaustive search, %zu steps asked)\n",
              course_count, t.ways, t.syntheses);
  std::printf(
      "[ time     ] exhaustive search %.1f s, planners %.1f s (all four, sharing one StepCache per course)\n",
      t.exhaustive_seconds, t.planner_seconds);
  std::printf("[ optimal  ] reached the goal on %d of %d\n", t.optimal_ok, t.ways);
  for (int n = 0; n < 3; ++n) {
    std::printf("[ paper n=%d] reached the goal on %d of %d (%.1f%%)\n", lookaheads[n], t.paper_ok[n], t.ways,
                t.ways ? 100.0 * t.paper_ok[n] / t.ways : 0.0);
  }
  std::printf("[ walks    ] %d synthesised, %d fail check_walk", t.walks, t.walk_failures);
  for (const auto& [kind, count] : t.failing_kinds) std::printf(" (%s first: %d)", kind.c_str(), count);
  std::printf("\n");
}

TEST(PlannerCourses, OptimalFindsAWayWhereverOneExistsAndThePaperPlannerIsMeasured) {
  const Body body;
  testing::CourseGenerator generator(20240611);
  Tally tally;
  for (int i = 0; i < course_count; ++i) {
    const testing::Course course = generator.next(i % 10 == 9 ? 2 : 1);
    SCOPED_TRACE("course " + std::to_string(i) + ": " + course.description);
    run_course(course, body, tally);
  }
  print_tally(tally);
  EXPECT_EQ(tally.optimal_ok, tally.ways);
  EXPECT_GT(tally.walks, 0);
}

}  // namespace
}  // namespace stride
