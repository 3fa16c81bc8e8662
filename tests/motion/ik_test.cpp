#include <gtest/gtest.h>

#include <cmath>

#include "contract_support.hpp"
#include "stride/stride.hpp"

namespace stride {
namespace {

// Inverse kinematics checked against forward kinematics over a grid of reachable targets.
TEST(LegIk, MatchesForwardKinematicsOverAGrid) {
  const Body body;
  const glm::dvec2 hip{0.3, 0.9};
  int solved = 0;
  for (double dx = -0.8; dx <= 0.8; dx += 0.02) {
    for (double dz = -0.85; dz <= 0.0; dz += 0.02) {
      const double r = std::hypot(dx, dz);
      if (r > body.leg_length() || r < std::abs(body.geometry.thigh - body.geometry.shank) + 1e-6) continue;
      for (double pitch : {-0.5, 0.0, 0.3}) {
        const glm::dvec2 ankle = hip + glm::dvec2{dx, dz};
        const Result<LegAngles> a = solve_leg(body, hip, ankle, pitch);
        ASSERT_TRUE(a.ok()) << dx << " " << dz;
        const LegPoints p = leg_points(body, hip, *a);
        EXPECT_NEAR(p.ankle.x, ankle.x, 1e-9);
        EXPECT_NEAR(p.ankle.y, ankle.y, 1e-9);
        EXPECT_NEAR(foot_pitch(*a), pitch, 1e-12);
        EXPECT_GE(a->knee, 0.0) << "the knee must never bend backwards";
        // The knee bends forward: it lies ahead of (or on) the hip-ankle line.
        const glm::dvec2 line = ankle - hip, to_knee = p.knee - hip;
        EXPECT_GE(line.x * to_knee.y - line.y * to_knee.x, -1e-12);
        ++solved;
      }
    }
  }
  EXPECT_GT(solved, 1000);
}

TEST(LegIk, StraightLegAtFullReach) {
  const Body body;
  const Result<LegAngles> a = solve_leg(body, {0, body.leg_length()}, {0, 0}, 0.0);
  ASSERT_TRUE(a.ok());
  EXPECT_NEAR(a->hip, 0, 1e-12);
  EXPECT_NEAR(a->knee, 0, 1e-6);
  EXPECT_NEAR(a->ankle, 0, 1e-6);
}

TEST(LegIk, UnreachableTargetsAreRejectedNeverNaN) {
  const Body body;
  const glm::dvec2 hip{0, 1};
  for (const glm::dvec2 ankle :
       {glm::dvec2{0, 1 - body.leg_length() - 1e-6}, glm::dvec2{2, 0}, glm::dvec2{0, 1}, glm::dvec2{0.001, 1},
        glm::dvec2{std::nan(""), 0}, glm::dvec2{INFINITY, 0}}) {
    const Result<LegAngles> a = solve_leg(body, hip, ankle, 0.0);
    ASSERT_FALSE(a.ok()) << ankle.x << " " << ankle.y;
    EXPECT_EQ(a.error().kind, ErrorKind::unreachable);
    EXPECT_FALSE(a.error().message.empty());
  }
  EXPECT_FALSE(solve_leg(body, hip, {0, 0.5}, std::nan("")).ok());
}

TEST(LegIk, LimitsNameTheJoint) {
  const Body body;
  LegAngles bent_backwards{0.0, -0.1, 0.0};
  EXPECT_FALSE(within_limits(body, bent_backwards));
  EXPECT_NE(limit_violation(body, bent_backwards).find("knee"), std::string::npos);
  EXPECT_TRUE(within_limits(body, LegAngles{0.2, 0.5, 0.1}));
}

TEST(Body, DefaultsAreValidAndRulesNameTheField) {
  EXPECT_TRUE(Body{}.broken_rules().empty());
  Body bad;
  bad.geometry.thigh = -1;
  bad.gait.speed = std::nan("");
  bad.limits.knee.min = -0.1;
  const std::vector<Error> errors = bad.broken_rules();
  ASSERT_GE(errors.size(), 3u);
  EXPECT_EQ(errors[0].field, "body.thigh");
  bool saw_speed = false, saw_knee = false;
  for (const Error& e : errors) {
    saw_speed |= e.field == "body.speed";
    saw_knee |= e.field == "body.knee_min";
  }
  EXPECT_TRUE(saw_speed);
  EXPECT_TRUE(saw_knee);
}

}  // namespace
}  // namespace stride

// ---- The contract for bad arguments ----

namespace {

using namespace stride;
using namespace stride::contract;

// ---------------------------------------------------------------------------------------------------------------
// Leg IK (leg_ik.hpp): unreachable, never NaN, when the target is out of reach or an input is not finite.

TEST(LegIkContract, NonFiniteInputsAreUnreachableNeverNan) {
  const Body body;
  const glm::dvec2 hip{0, 0.9}, ankle{0.1, 0.1};
  for (double v : hostile_values) {
    for (const auto& r : {solve_leg(body, {v, 0.9}, ankle, 0), solve_leg(body, hip, {0.1, v}, 0)}) {
      ASSERT_FALSE(r.ok()) << v;
      EXPECT_EQ(r.error().kind, ErrorKind::unreachable) << v;
    }
    auto pitched = solve_leg(body, hip, ankle, v);
    if (std::isfinite(v)) {
      // A finite pitch, however large, is solved (joint limits are within_limits()'s business), never NaN.
      ASSERT_TRUE(pitched.ok()) << v;
      EXPECT_TRUE(std::isfinite(pitched->ankle)) << v;
      EXPECT_FALSE(within_limits(body, *pitched)) << v;
      EXPECT_FALSE(limit_violation(body, *pitched).empty()) << v;
    } else {
      ASSERT_FALSE(pitched.ok()) << v;
      EXPECT_EQ(pitched.error().kind, ErrorKind::unreachable) << v;
    }
  }
}

// leg_ik.hpp: forward kinematics and the foot points check nothing (NaN in, NaN out, never a crash);
// within_limits() never accepts a NaN angle and limit_violation() names it.
TEST(LegIkContract, ForwardKinematicsPassNanThroughAndLimitsRefuseIt) {
  const Body body;
  const LegPoints p = leg_points(body, {0, 0.9}, LegAngles{nan_value, 0.1, 0});
  EXPECT_TRUE(std::isnan(p.knee.x) && std::isnan(p.ankle.x) && std::isnan(p.toe.x));
  EXPECT_TRUE(std::isnan(heel_point(body, {nan_value, 0}, 0).x));
  EXPECT_TRUE(std::isnan(toe_point(body, {0, 0}, nan_value).y));
  EXPECT_TRUE(std::isnan(ankle_from_toe(body, {0, nan_value}, 0).y));
  EXPECT_TRUE(std::isnan(foot_pitch(LegAngles{0, nan_value, 0})));
  for (const LegAngles& a :
       {LegAngles{nan_value, 0.2, 0}, LegAngles{0, nan_value, 0}, LegAngles{0, 0.2, nan_value}}) {
    EXPECT_FALSE(within_limits(body, a));
    EXPECT_NE(limit_violation(body, a).find("nan"), std::string::npos) << limit_violation(body, a);
  }
  EXPECT_TRUE(within_limits(body, LegAngles{0, 0.2, 0}));
  EXPECT_EQ(limit_violation(body, LegAngles{0, 0.2, 0}), "");
}

TEST(LegIkContract, OutOfReachIsUnreachable) {
  Body body;
  auto far = solve_leg(body, {0, 0.9}, {0, 0.9 - body.leg_length() - 0.01}, 0);
  ASSERT_FALSE(far.ok());
  EXPECT_EQ(far.error().kind, ErrorKind::unreachable);
  body.geometry.thigh = 0.5;
  body.geometry.shank = 0.3;  // |thigh - shank| = 0.2: nearer than that cannot be reached
  auto near = solve_leg(body, {0, 0.9}, {0, 0.85}, 0);
  ASSERT_FALSE(near.ok());
  EXPECT_EQ(near.error().kind, ErrorKind::unreachable);
  auto ok = solve_leg(Body{}, {0, 0.9}, {0.05, 0.9 - 0.8}, 0);
  ASSERT_TRUE(ok.ok());
  EXPECT_TRUE(std::isfinite(ok->hip) && std::isfinite(ok->knee) && std::isfinite(ok->ankle));
}

}  // namespace
