// Walking on slopes (issue 14 item 2): the support model (a sole on one straight run, level or sloped), the
// foot pitched to the slope, and walks planned over ramps up and down in both gaits and both searches,
// judged frame by frame (walk_checks.hpp: no sole point 1 mm into the terrain, no standing foot sliding 0.5 mm,
// joints in range and speed) and for the standing sole lying parallel to the slope.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "stride/planner.hpp"
#include "stride/skeleton.hpp"
#include "walk_checks.hpp"

namespace stride {
namespace {

using F = TerrainFeature;

// A ramp of `length` m rising `angle` (negative: down) as a profile.
F ramp_profile(double length, double angle) {
  return F::profile({{0, 0}, {length, length * std::tan(angle)}});
}

// Level, a 3 m ramp at `angle`, level.
Terrain ramp_course(double angle) {
  const F features[] = {F::flat(2), ramp_profile(3, angle), F::flat(2)};
  return Terrain::from_features(features).value();
}

TEST(SupportLine, ASoleOnOneStraightRunGetsThatRunLevelOrSloped) {
  const Terrain t = ramp_course(10 * degrees);
  const std::optional<SupportLine> level = t.support_line(1.0, 1.2, 0.005);
  ASSERT_TRUE(level);
  EXPECT_TRUE(level->level());
  EXPECT_EQ(t.support_height(1.0, 1.2, 0.005), level->z0);
  const std::optional<SupportLine> ramp = t.support_line(3.0, 3.3, 0.005);
  ASSERT_TRUE(ramp);
  EXPECT_NEAR(ramp->pitch(), 10 * degrees, 1e-12);
  EXPECT_NEAR(ramp->height_at(3.5), 1.5 * std::tan(10 * degrees), 1e-12);
  EXPECT_FALSE(t.support_height(3.0, 3.3, 0.005)) << "support_height stays level-only";
  // Across the foot of the ramp, the top edge or beyond the ends: no single run.
  EXPECT_FALSE(t.support_line(1.9, 2.1, 0.005));
  EXPECT_FALSE(t.support_line(4.9, 5.1, 0.005));
  EXPECT_FALSE(t.support_line(1.8, 1.996, 0.005)) << "the margin reaches onto the ramp";
  EXPECT_FALSE(t.support_line(-0.1, 0.1, 0.0));
  EXPECT_FALSE(t.support_line(NAN, 0.1, 0.0));
}

TEST(SupportLine, CollinearSegmentsAreOneRunAndABendIsTwo) {
  // One plane cut in three (as a height field's grid cuts it), then a steeper piece.
  const F features[] = {F::profile({{0, 0}, {0.4, 0.04}, {0.8, 0.08}, {1.5, 0.15}, {2.5, 0.35}})};
  const Terrain t = Terrain::from_features(features).value();
  const std::vector<SupportLine> runs = t.support_surfaces();
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].x0, 0.0);
  EXPECT_EQ(runs[0].x1, 1.5);
  EXPECT_TRUE(t.support_line(0.3, 1.0, 0.005));
  EXPECT_FALSE(t.support_line(1.3, 1.6, 0.005));
  // Level runs merge only at exactly one height, as level_surfaces does.
  const F steps[] = {F::flat(1), F::step(0.1), F::flat(1), F::flat(1)};
  const Terrain s = Terrain::from_features(steps).value();
  EXPECT_EQ(s.support_surfaces().size(), s.level_surfaces().size());
}

TEST(SupportLine, AFootholdOnASlopeIsPitchedToItWithTheWholeSoleOnTheSurface) {
  const Body body;
  for (double angle : {-25.0, -15.0, -5.0, 5.0, 15.0, 25.0}) {
    const Terrain t = ramp_course(angle * degrees);
    int standing = 0;
    for (double x = 1.5; x < 5.5; x += 0.01) {
      const std::optional<Foothold> hold = foothold_at(t, body, x);
      if (!hold) continue;
      ++standing;
      const glm::dvec2 ankle = standing_ankle(body, *hold);
      const SolePoints sole = sole_points(body, ankle, hold->pitch);
      // Heel and toe on the surface, and the sole with its margins on one run of the slope it is pitched to.
      EXPECT_NEAR(t.clearance(sole.heel), 0.0, 1e-9) << angle << " deg at x = " << x;
      EXPECT_NEAR(t.clearance(sole.toe), 0.0, 1e-9) << angle << " deg at x = " << x;
      const std::optional<SupportLine> under = t.support_line(sole.heel.x, sole.toe.x, body.gait.edge_margin);
      ASSERT_TRUE(under) << angle << " deg at x = " << x;
      EXPECT_NEAR(hold->pitch, under->level() ? 0.0 : under->pitch(), 1e-12);
      EXPECT_EQ(hold->pitch == 0, under->level());
    }
    EXPECT_GT(standing, 300) << angle << " deg: the level ground and the ramp hold feet";
  }
}

// The standing sole's pitch from the exported skeleton (heel and toe tip on the sagittal plane) against the
// slope of the run under it, for each frame a foot stands flat: the largest difference, rad.
double worst_sole_tilt(const Terrain& terrain, const Motion& m) {
  double worst = 0;
  for (const Frame& f : m.frames) {
    const SkeletonPoints points = skeleton_points(m.body, skeleton_pose(m.body, f));
    for (Foot foot : {Foot::left, Foot::right}) {
      if (f.contact(foot) != Contact::flat) continue;
      const LegPoints3& q = points.leg(foot);
      const double sole = std::atan2(q.toe.z - q.heel.z, q.toe.x - q.heel.x);
      const std::optional<SupportLine> under = terrain.support_surface_at(0.5 * (q.heel.x + q.toe.x));
      if (!under) return 1.0;  // a flat foot over no run: fails any bound
      worst = std::max(worst, std::abs(sole - under->pitch()));
    }
  }
  return worst;
}

struct SlopeWalk {
  Search search;
  Gait gait;
  const char* name;
};
constexpr SlopeWalk slope_walks[] = {{Search::paper, Gait::human, "paper search, human gait"},
                                     {Search::paper, Gait::paper, "paper search, paper gait"},
                                     {Search::optimal, Gait::human, "optimal search, human gait"},
                                     {Search::optimal, Gait::paper, "optimal search, paper gait"}};

// Walks the terrain from 0.5 m to `goal` and checks the walk; returns how many footholds stood on a slope.
int expect_sound_slope_walk(const Terrain& terrain, double goal, const SlopeWalk& how,
                            const std::string& what, const Body& body = Body{}) {
  PlannerSettings settings;
  settings.search = how.search;
  WalkOptions options;
  options.gait = how.gait;
  const Result<Motion> m = walk_route(terrain, body, settings, Route{0.5, goal}, {}, options);
  EXPECT_TRUE(m.ok()) << what << ", " << how.name << ": " << (m ? "" : m.error().message);
  if (!m) return 0;
  // The paper gait keeps the paper's timing, checked with its documented overshoot (walk_checks.hpp).
  testing::WalkCheckLimits limits;
  if (how.gait == Gait::paper) limits.speed_overshoot = testing::paper_speed_overshoot;
  const auto failures = testing::check_walk(terrain, *m, limits);
  EXPECT_TRUE(failures.empty()) << what << ", " << how.name << "\n" << testing::join(failures);
  EXPECT_LT(worst_sole_tilt(terrain, *m), 1 * degrees) << what << ", " << how.name;
  EXPECT_GE(m->footsteps.back().hold.x, goal - 0.5 * settings.resolution) << what << ", " << how.name;
  int on_slope = 0;
  for (const Footstep& s : m->footsteps) on_slope += s.hold.pitch != 0;
  return on_slope;
}

TEST(SlopeWalk, RampsOfFiveTenAndFifteenDegreesUpAndDownInBothGaitsAndSearches) {
  for (double angle : {5.0, 10.0, 15.0, -5.0, -10.0, -15.0}) {
    const Terrain t = ramp_course(angle * degrees);
    for (const SlopeWalk& how : slope_walks) {
      const std::string what = std::to_string(angle) + " deg ramp";
      // A 3 m ramp takes several steps: the walk must stand on it, not stride over it.
      EXPECT_GE(expect_sound_slope_walk(t, 6.5, how, what), 3) << what << ", " << how.name;
    }
  }
}

// The default body's ankle dorsiflexes 30 degrees: up a ramp steeper than about 16 degrees the landing foot,
// pitched to the slope under a shank leaning forward over it, needs more (and the trailing one too), so no
// step there is feasible and the planner says where the walk is blocked; down, the ankle plantarflexes up to
// 40 degrees and 25 degree ramps are walked. A body whose ankle dorsiflexes 45 degrees walks 25 degrees up.
TEST(SlopeWalk, SteepRampsAreWalkedWhereTheAnkleRangeAllowsAndRefusedWhereNot) {
  for (double angle : {-20.0, -25.0}) {
    for (const SlopeWalk& how : slope_walks) {
      const std::string what = std::to_string(angle) + " deg ramp";
      EXPECT_GE(expect_sound_slope_walk(ramp_course(angle * degrees), 6.5, how, what, Body{}), 3) << what;
    }
  }
  Body supple;
  supple.limits.ankle.max = 45 * degrees;
  for (double angle : {20.0, 25.0}) {
    const Terrain t = ramp_course(angle * degrees);
    const std::string what = std::to_string(angle) + " deg ramp";
    // A step on the ramp is refused for the ankle's range.
    const Result<StepGeometry> on_ramp =
        check_step(t, Body{}, foothold_at(t, Body{}, 3.0).value(), foothold_at(t, Body{}, 3.45).value());
    ASSERT_FALSE(on_ramp.ok()) << what;
    EXPECT_NE(on_ramp.error().message.find("ankle"), std::string::npos) << on_ramp.error().message;
    for (const SlopeWalk& how : slope_walks) {
      PlannerSettings settings;
      settings.search = how.search;
      WalkOptions options;
      options.gait = how.gait;
      const Result<Motion> m = walk_route(t, Body{}, settings, Route{0.5, 6.5}, {}, options);
      ASSERT_FALSE(m.ok()) << what << ", " << how.name;
      EXPECT_EQ(m.error().kind, ErrorKind::no_plan) << m.error().message;
      // Blocked at the ramp's foot (2 m): the last foothold it can reach is on the level before it.
      EXPECT_LT(m.error().x, 2.5) << what << ", " << how.name << ": " << m.error().message;
      EXPECT_GE(expect_sound_slope_walk(t, 6.5, how, what + " (45 deg ankle)", supple), 3) << what;
    }
  }
}

// Seeded random courses of level pieces, ramps of 3-15 degrees up and down (1-3 m), the odd stair and step.
Terrain random_ramp_course(unsigned seed, double& goal, std::string& description) {
  std::mt19937 rng(seed);
  auto uniform = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  std::vector<F> features{F::flat(1.5)};
  description = "seed " + std::to_string(seed) + ":";
  double x = 1.5;
  for (int piece = 0; piece < 4; ++piece) {
    const int kind = std::uniform_int_distribution<int>(0, 4)(rng);
    if (kind <= 2) {
      const double angle = (kind == 0 ? -1 : 1) * uniform(3, 15) * degrees, length = uniform(1, 3);
      features.push_back(ramp_profile(length, angle));
      description += " ramp(" + std::to_string(length) + " m, " + std::to_string(angle / degrees) + " deg)";
      x += length;
    } else if (kind == 3) {
      const double rise = (seed % 2 ? 1 : -1) * uniform(0.08, 0.17), tread = uniform(0.3, 0.4);
      features.push_back(F::stairs(2, rise, tread));
      description += " stairs(2, " + std::to_string(rise) + ", " + std::to_string(tread) + ")";
      x += 2 * tread;
    } else {
      const double rise = uniform(-0.12, 0.12);
      features.push_back(F::step(rise));
      description += " step(" + std::to_string(rise) + ")";
    }
    const double level = uniform(0.8, 1.5);
    features.push_back(F::flat(level));
    x += level;
  }
  features.push_back(F::flat(1.5));
  goal = x + 0.75;
  return Terrain::from_features(features).value();
}

TEST(SlopeWalk, FortySeededRandomCoursesWithRampsInBothGaitsAndSearches) {
  int on_slope = 0;
  for (unsigned seed = 1400; seed < 1440; ++seed) {
    double goal = 0;
    std::string description;
    const Terrain t = random_ramp_course(seed, goal, description);
    // Each course in one of the four ways, in turn.
    on_slope += expect_sound_slope_walk(t, goal, slope_walks[seed % 4], description, Body{});
  }
  EXPECT_GT(on_slope, 100) << "the courses' walks stand on their ramps";
}

}  // namespace
}  // namespace stride
