// Steps (step.hpp).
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
#include <random>
#include <span>
#include <vector>

#include "contract_support.hpp"
#include "course.hpp"
#include "stride/stride.hpp"

namespace {

using namespace stride;
using namespace stride::contract;

// ---------------------------------------------------------------------------------------------------------------
// Steps (step.hpp): synthesise_step fails with infeasible; step_pose takes only the three step phases.

TEST(StepContract, BadFootholdsAreInfeasible) {
  const Terrain t = flat_terrain();
  const Body body;
  for (double v : hostile_values) {
    for (const auto& [from, to] : {std::pair<Foothold, Foothold>{{v, 0}, {1.5, 0}},
                                   {{1, 0}, {v, 0}},
                                   {{1, v}, {1.5, 0}},
                                   {{1, 0}, {1.5, v}}}) {
      auto s = synthesise_step(t, body, from, to);
      ASSERT_FALSE(s.ok()) << v;
      EXPECT_EQ(s.error().kind, ErrorKind::infeasible);
    }
  }
  auto backwards = synthesise_step(t, body, {2, 0}, {1.5, 0});
  ASSERT_FALSE(backwards.ok());
  EXPECT_EQ(backwards.error().kind, ErrorKind::infeasible);
  auto in_place = synthesise_step(t, body, {2, 0}, {2, 0});
  EXPECT_FALSE(in_place.ok());
  auto off_terrain = synthesise_step(t, body, {5.8, 0}, {6.4, 0});
  ASSERT_FALSE(off_terrain.ok());
  EXPECT_EQ(off_terrain.error().kind, ErrorKind::infeasible);
  auto wrong_height = synthesise_step(t, body, {1, 0}, {1.6, 0.3});
  EXPECT_FALSE(wrong_height.ok());
}

TEST(StepContract, StepPoseTakesOnlyStepPhasesAndClampsProgress) {
  const Terrain t = flat_terrain();
  const Body body;
  auto step = synthesise_step(t, body, {1, 0}, {1.6, 0});
  ASSERT_TRUE(step.ok()) << step.error().message;
  for (Phase p : {Phase::start, Phase::stop}) {
    auto pose = step_pose(body, *step, p, 0.5);
    ASSERT_FALSE(pose.ok());
    EXPECT_EQ(pose.error().kind, ErrorKind::invalid_argument);
  }
  for (Phase p : {Phase::land, Phase::double_support, Phase::pass}) {
    auto below = step_pose(body, *step, p, -5), at0 = step_pose(body, *step, p, 0);
    auto above = step_pose(body, *step, p, 1e308), at1 = step_pose(body, *step, p, 1);
    ASSERT_TRUE(below.ok() && at0.ok() && above.ok() && at1.ok()) << to_string(p);
    EXPECT_EQ(below->pelvis, at0->pelvis) << to_string(p);
    EXPECT_EQ(above->pelvis, at1->pelvis) << to_string(p);
  }
}

TEST(StepContract, FootholdAtNonFiniteOrOutsideIsNothing) {
  const Terrain t = flat_terrain();
  for (double v : hostile_values) EXPECT_FALSE(foothold_at(t, Body{}, v).has_value()) << v;
  EXPECT_FALSE(foothold_at(t, Body{}, -1.0).has_value());
  EXPECT_FALSE(foothold_at(t, Body{}, 6.5).has_value());
  EXPECT_TRUE(foothold_at(t, Body{}, 3.0).has_value());
}

}  // namespace

// check_step (step.hpp) is synthesise_step without the joint turns: the same verdict and error on every step
// tried over seeded random courses (feasible and not), the same geometry, and with_joint_turns gives back
// synthesise_step's turns exactly.
TEST(CheckStep, AgreesWithSynthesiseStepAndTurnsAreAddedBackExactly) {
  const Body body;
  stride::testing::CourseGenerator generator(23);
  std::mt19937 rng(5);
  int feasible = 0, infeasible = 0;
  for (int i = 0; i < 12; ++i) {
    const stride::testing::Course course = generator.next(2);
    const Terrain terrain = Terrain::from_features(course.features).value();
    for (int j = 0; j < 25; ++j) {
      const double a = course.from + 0.01 * static_cast<double>(rng() % 300);
      const double b = a + 0.2 + 0.01 * static_cast<double>(rng() % 70);
      const std::optional<Foothold> from = foothold_at(terrain, body, a), to = foothold_at(terrain, body, b);
      if (!from || !to) continue;
      const Result<StepGeometry> full = synthesise_step(terrain, body, *from, *to);
      const Result<StepGeometry> checked = check_step(terrain, body, *from, *to);
      ASSERT_EQ(full.ok(), checked.ok()) << course.description << " " << a << " -> " << b;
      if (!full) {
        EXPECT_EQ(full.error().message, checked.error().message);
        ++infeasible;
        continue;
      }
      ++feasible;
      EXPECT_TRUE(checked->land_turns.empty() && checked->double_support_turns.empty() &&
                  checked->pass_turns.empty());
      EXPECT_EQ(checked->pelvis_kf3, full->pelvis_kf3);
      EXPECT_EQ(checked->land_curve.p1, full->land_curve.p1);
      EXPECT_EQ(checked->pass_curve.p2, full->pass_curve.p2);
      const StepGeometry turned = with_joint_turns(body, *checked);
      EXPECT_EQ(turned.land_turns, full->land_turns);
      EXPECT_EQ(turned.double_support_turns, full->double_support_turns);
      EXPECT_EQ(turned.pass_turns, full->pass_turns);
    }
  }
  EXPECT_GT(feasible, 20);
  EXPECT_GT(infeasible, 5);
}
