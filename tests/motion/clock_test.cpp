// The phase clocks (step.hpp): a step keeps its preferred timing where its joints turn slowly enough, and
// takes longer exactly where they would turn faster than the body's max_joint_speed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "walk_checks.hpp"

namespace stride {
namespace {

using F = TerrainFeature;

TEST(PhaseClock, SlowTurnsKeepThePreferredTimingEvenInProgress) {
  const Body body;
  // A joint turning 30 degrees evenly through the phase: 100 deg/s over 0.3 s.
  std::vector<double> turns;
  for (int i = 0; i < pieces_per_phase; ++i)
    turns.push_back(30 * degrees * (piece_edge(i + 1) - piece_edge(i)));
  const PhaseClock clock = phase_clock(body, turns, 0.3);
  EXPECT_NEAR(clock.duration(), 0.3, 1e-12);
  for (double t = 0; t <= 0.3; t += 0.01) EXPECT_NEAR(clock.progress_at(t), t / 0.3, 1e-9) << t;
}

TEST(PhaseClock, FastTurnsStretchOnlyTheirOwnPieces) {
  Body body;
  body.limits.max_joint_speed = 100 * degrees;
  std::vector<double> turns(pieces_per_phase, 0.0);
  turns[10] = 20 * degrees;  // needs 0.2 s at 100 deg/s
  const PhaseClock clock = phase_clock(body, turns, 0.3);
  const double preferred_piece_10 = 0.3 * (piece_edge(11) - piece_edge(10));
  EXPECT_NEAR(clock.duration(), 0.3 - preferred_piece_10 + 0.2, 1e-12);
  EXPECT_NEAR(clock.knots[11] - clock.knots[10], 0.2, 1e-12);
  // Progress runs from 0 to 1, never backwards, and meets each piece's edge at its knot.
  double last = -1;
  for (double t = -0.1; t <= clock.duration() + 0.1; t += 0.001) {
    const double s = clock.progress_at(t);
    EXPECT_GE(s, last);
    EXPECT_GE(s, 0.0);
    EXPECT_LE(s, 1.0);
    last = s;
  }
  EXPECT_EQ(clock.progress_at(0), 0.0);
  EXPECT_EQ(clock.progress_at(clock.duration()), 1.0);
  for (int i = 0; i <= pieces_per_phase; ++i)
    EXPECT_NEAR(clock.progress_at(clock.knots[i]), piece_edge(i), 1e-12);
}

TEST(PhaseClock, BadArgumentsGiveTheDocumentedClock) {
  const Body body;
  // Turns of the wrong size, or NaN turns: the preferred timing alone.
  EXPECT_NEAR(phase_clock(body, std::vector<double>(5, 1.0), 0.3).duration(), 0.3, 1e-12);
  EXPECT_NEAR(phase_clock(body, std::vector<double>(pieces_per_phase, std::nan("")), 0.3).duration(), 0.3,
              1e-12);
  // A negative or non-finite duration counts as 0: the phase is over at once.
  for (double bad : {-1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
    const PhaseClock clock = phase_clock(body, {}, bad);
    EXPECT_EQ(clock.duration(), 0.0) << bad;
    EXPECT_EQ(clock.progress_at(0.0), 1.0) << bad;
  }
  const PhaseClock clock = phase_clock(body, {}, 0.3);
  EXPECT_EQ(clock.progress_at(std::nan("")), 0.0);
  EXPECT_EQ(clock.progress_at(-5), 0.0);
  EXPECT_EQ(clock.progress_at(5), 1.0);
  EXPECT_EQ(PhaseClock{}.progress_at(0.1), 1.0);
  EXPECT_EQ(piece_edge(-3), 0.0);
  EXPECT_EQ(piece_edge(pieces_per_phase + 3), 1.0);
}

TEST(PhaseClock, PiecesAreFinestAtThePhaseEnds) {
  EXPECT_EQ(piece_edge(0), 0.0);
  EXPECT_EQ(piece_edge(pieces_per_phase), 1.0);
  const double first = piece_edge(1) - piece_edge(0);
  const double middle = piece_edge(pieces_per_phase / 2 + 1) - piece_edge(pieces_per_phase / 2);
  const double last = piece_edge(pieces_per_phase) - piece_edge(pieces_per_phase - 1);
  EXPECT_LT(first, middle / 10);
  EXPECT_NEAR(first, last, 1e-12);
}

// The largest turn of any joint between two frames of a walk, rad.
double largest_frame_turn(const Motion& m) {
  double turn = 0;
  for (std::size_t k = 1; k < m.frames.size(); ++k) {
    for (Foot foot : {Foot::left, Foot::right}) {
      turn = std::max(turn, largest_turn(m.frames[k].leg(foot), m.frames[k - 1].leg(foot)));
    }
  }
  return turn;
}

// Stairs up: the swing knee folds far, so the clocks must slow the step; whatever max_joint_speed asks, no
// joint turns faster than it allows between any two frames, at 30 and at 60 frames per second (the human
// gait's clocks time each piece by its fastest part).
TEST(PhaseClock, NoJointTurnsFasterThanTheBodyAllowsOnStairs) {
  const Terrain terrain =
      Terrain::from_features(std::vector{F::flat(2), F::stairs(6, 0.17, 0.30), F::flat(2)}).value();
  std::vector<double> holds{0.5, 1.1, 1.755};
  for (int i = 0; i < 6; ++i) holds.push_back(2.055 + 0.30 * i);
  holds.push_back(holds.back() + 0.5);
  for (double speed : {120.0, 250.0, 450.0}) {
    for (double fps : {30.0, 60.0}) {
      SCOPED_TRACE(::testing::Message() << speed << " deg/s at " << fps << " fps");
      Body body;
      body.limits.max_joint_speed = speed * degrees;
      const Result<Motion> m = walk(terrain, body, holds, WalkOptions{fps});
      ASSERT_TRUE(m.ok()) << m.error().message;
      EXPECT_LE(largest_frame_turn(*m),
                testing::WalkCheckLimits{}.speed_overshoot * body.limits.max_joint_speed / fps + 1e-12);
      const std::vector<std::string> failures = testing::check_walk(terrain, *m);
      EXPECT_TRUE(failures.empty()) << testing::join(failures);
    }
  }
}

// On level ground at the preferred step the clocks change little: the step as a whole keeps within 10% of its
// preferred time.
TEST(PhaseClock, LevelWalkKeepsCloseToItsPreferredTiming) {
  const Terrain terrain = Terrain::from_features(std::vector{F::flat(10)}).value();
  const Body body;
  const Foothold a{1.0, 0.0}, b{1.65, 0.0};
  const StepGeometry g = synthesise_step(terrain, body, a, b).value();
  const StepTiming preferred = step_timing(body, a, b);
  const StepClocks clocks = step_clocks(body, g);
  EXPECT_GE(clocks.land.duration(), preferred.land - 1e-12);
  EXPECT_GE(clocks.double_support.duration(), preferred.double_support - 1e-12);
  EXPECT_GE(clocks.pass.duration(), preferred.pass - 1e-12);
  EXPECT_LE(clocks.total(), 1.1 * preferred.total());
}

}  // namespace
}  // namespace stride
