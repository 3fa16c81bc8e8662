#include "stride/skeleton.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "gait_measures.hpp"
#include "walk_checks.hpp"

namespace stride {
namespace {

using F = TerrainFeature;

Motion flat_walk(Gait gait, int steps = 8) {
  const Body body;
  const Terrain terrain = Terrain::from_features(std::vector{F::flat(10)}).value();
  std::vector<double> holds;
  for (int i = 0; i <= steps; ++i) holds.push_back(0.5 + preferred_step_length(body) * i);
  WalkOptions options;
  options.gait = gait;
  return walk(terrain, body, holds, options).value();
}

std::vector<testing::PointsSample> samples_of(const Motion& m) {
  std::vector<testing::PointsSample> out;
  for (const Frame& f : m.frames) out.push_back({f.time, skeleton_points(m.body, skeleton_pose(m.body, f))});
  return out;
}

void expect_near(glm::dvec2 sagittal, glm::dvec3 p, double y, double tolerance = 1e-9) {
  EXPECT_NEAR(p.x, sagittal.x, tolerance);
  EXPECT_NEAR(p.y, y, tolerance);
  EXPECT_NEAR(p.z, sagittal.y, tolerance);
}

// The paper gait: every rotation about the lateral axis and the points those of frame_leg.
TEST(Skeleton, PaperGaitIsSagittalAndMatchesFrameLeg) {
  const Motion m = flat_walk(Gait::paper);
  for (const Frame& f : m.frames) {
    ASSERT_FALSE(has_3d_values(f));
    const SkeletonPose pose = skeleton_pose(m.body, f);
    const SkeletonPoints points = skeleton_points(m.body, pose);
    for (Foot foot : {Foot::left, Foot::right}) {
      const LegPoints p = frame_leg(m.body, f, foot);
      const double y = (foot == Foot::left ? 0.5 : -0.5) * m.body.geometry.hip_width;
      const LegPoints3& q = points.leg(foot);
      expect_near(p.hip, q.hip, y);
      expect_near(p.knee, q.knee, y);
      expect_near(p.ankle, q.ankle, y);
      expect_near(p.heel, q.heel, y);
      expect_near(p.toe, q.toe, y);
      for (const glm::dquat& r : {pose.leg(foot).hip, pose.leg(foot).knee, pose.leg(foot).ankle}) {
        EXPECT_NEAR(r.x, 0, 1e-12);
        EXPECT_NEAR(r.z, 0, 1e-12);
      }
    }
  }
}

// Two ways to the same pose: the 3D IK with (practically) no out-of-plane values gives the sagittal pose.
TEST(Skeleton, ThreeDimensionalIkAgreesWithTheSagittalAngles) {
  const Motion m = flat_walk(Gait::paper, 3);
  for (Frame f : m.frames) {
    const SkeletonPoints sagittal = skeleton_points(m.body, skeleton_pose(m.body, f));
    f.pelvis_shift = 1e-300;  // takes the 3D path
    ASSERT_TRUE(has_3d_values(f));
    const SkeletonPoints solved = skeleton_points(m.body, skeleton_pose(m.body, f));
    for (Foot foot : {Foot::left, Foot::right}) {
      for (auto point : {&LegPoints3::hip, &LegPoints3::knee, &LegPoints3::ankle, &LegPoints3::heel,
                         &LegPoints3::ball, &LegPoints3::toe}) {
        EXPECT_LT(glm::length(sagittal.leg(foot).*point - solved.leg(foot).*point), 1e-6);
      }
    }
  }
}

// The paper gait's frames are the paper's step poses (step_pose of synthesise_step's geometry, with no human
// overlay), and carry no out-of-plane values: each step frame is matched to the progress s at which the paper's
// pose has the frame's pelvis x (it moves forward through every phase) and must then agree in every angle. The
// human gait's sagittal frames differ from them (its pelvis is lowered and raised, its feet rock).
TEST(Skeleton, PaperGaitKeepsItsFrames) {
  const Motion paper = flat_walk(Gait::paper), human = flat_walk(Gait::human);
  const Body& body = paper.body;
  const Terrain terrain = Terrain::from_features(std::vector{F::flat(10)}).value();
  int matched = 0;
  for (const Frame& f : paper.frames) {
    EXPECT_EQ(f.pelvis_rotation, 0);
    EXPECT_EQ(f.pelvis_list, 0);
    EXPECT_EQ(f.pelvis_shift, 0);
    EXPECT_NE(f.left_contact, Contact::heel);
    if (f.phase == Phase::start || f.phase == Phase::stop) continue;
    const double from = 0.5 + preferred_step_length(body) * (f.step - 1);
    const StepGeometry g =
        synthesise_step(terrain, body, {from, 0.0}, {from + preferred_step_length(body), 0.0}).value();
    ASSERT_FALSE(g.human.on);
    double lo = 0, hi = 1;
    for (int i = 0; i < 60; ++i) {
      const double mid = 0.5 * (lo + hi);
      (step_pose(body, g, f.phase, mid).value().pelvis.x < f.pelvis.x ? lo : hi) = mid;
    }
    const StepPose p = step_pose(body, g, f.phase, 0.5 * (lo + hi)).value();
    const Foot leading = f.step % 2 == 1 ? Foot::right : Foot::left;
    EXPECT_NEAR(p.pelvis.y, f.pelvis.y, 1e-6);
    EXPECT_NEAR(p.leading_leg.knee, f.leg(leading).knee, 1e-5);
    EXPECT_NEAR(p.trailing_leg.hip, f.leg(other(leading)).hip, 1e-5);
    EXPECT_NEAR(p.trailing_leg.ankle, f.leg(other(leading)).ankle, 1e-5);
    ++matched;
  }
  EXPECT_GT(matched, 100);
  double largest_difference = 0;
  for (std::size_t k = 0; k < std::min(paper.frames.size(), human.frames.size()); ++k)
    largest_difference =
        std::max(largest_difference, std::abs(paper.frames[k].pelvis.y - human.frames[k].pelvis.y));
  EXPECT_GT(largest_difference, 0.005);
}

// The human gait's feet stand where the sagittal engine put them (x, z), at the step width, and the pelvis
// turns, lists and shifts as Saunders, Inman and Eberhart describe, measured from the points alone
// (gait_measures.hpp).
TEST(Skeleton, HumanGaitDeterminantsFromThePoints) {
  const Motion m = flat_walk(Gait::human);
  for (const Frame& f : m.frames) {
    const SkeletonPoints points = skeleton_points(m.body, skeleton_pose(m.body, f));
    for (Foot foot : {Foot::left, Foot::right}) {
      const LegPoints p = frame_leg(m.body, f, foot);
      const double y = (foot == Foot::left ? 1 : -1) * 0.05;
      expect_near(p.ankle, points.leg(foot).ankle, y, 1e-6);
      expect_near(p.heel, points.leg(foot).heel, y, 1e-6);
      // The toe tip turns with the toe joint about the ball (ball_length ahead of the ankle on the sole).
      const double pitch = foot_pitch(f.leg(foot)), toe = foot == Foot::left ? f.left_toe : f.right_toe;
      const glm::dvec2 ball = p.ankle + ball_length(m.body) * glm::dvec2{std::cos(pitch), std::sin(pitch)} +
                              m.body.geometry.ankle_height * glm::dvec2{std::sin(pitch), -std::cos(pitch)};
      const glm::dvec2 tip = ball + (m.body.geometry.toe_length - ball_length(m.body)) *
                                        glm::dvec2{std::cos(pitch + toe), std::sin(pitch + toe)};
      expect_near(ball, points.leg(foot).ball, y, 1e-6);
      expect_near(tip, points.leg(foot).toe, y, 1e-6);
      EXPECT_LT(std::abs(glm::length(points.leg(foot).knee - points.leg(foot).hip) - m.body.geometry.thigh),
                1e-9);
    }
  }
  const std::vector<testing::PointsSample> s = samples_of(m);
  EXPECT_NEAR(testing::pelvis_rotation_range(s) / degrees, 4, 0.5);
  EXPECT_NEAR(testing::pelvis_list_range(s) / degrees, 5, 0.5);
  const double shift = testing::pelvis_sideways_excursion(s);
  EXPECT_GE(shift, 0.04);
  EXPECT_LE(shift, 0.05);
  EXPECT_TRUE(testing::check_walk(Terrain::from_features(std::vector{F::flat(10)}).value(), m).empty());
}

// Lowering the pelvis keeps every hip within its straight leg of its ankle, and no more than it must.
TEST(Skeleton, PelvisDropsOnlyAsFarAsTheLegsNeed) {
  const Motion m = flat_walk(Gait::human);
  double largest = 0;
  for (const Frame& f : m.frames) {
    const double drop = pelvis_drop(m.body, f);
    EXPECT_GE(drop, 0);
    largest = std::max(largest, drop);
    const SkeletonPoints p = skeleton_points(m.body, skeleton_pose(m.body, f));
    for (Foot foot : {Foot::left, Foot::right})
      EXPECT_LE(glm::length(p.leg(foot).ankle - p.leg(foot).hip), m.body.leg_length() + 1e-9);
  }
  EXPECT_GT(largest, 0.002);  // the listed, shifted pelvis over a straight stance leg must come down
  EXPECT_LT(largest, 0.03);
}

TEST(Skeleton, GaitNames) {
  EXPECT_STREQ(to_string(Gait::human), "human");
  EXPECT_STREQ(to_string(Gait::paper), "paper");
  EXPECT_EQ(gait_from_string("paper"), Gait::paper);
  EXPECT_EQ(gait_from_string("human"), Gait::human);
  EXPECT_FALSE(gait_from_string("Human").has_value());
  EXPECT_EQ(WalkOptions{}.gait, Gait::human);
}

}  // namespace
}  // namespace stride
