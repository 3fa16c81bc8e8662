// Body (body.hpp).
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
// Body (body.hpp): validate() gives one Error per broken rule, naming the field; every field must be finite.

TEST(BodyContract, DefaultsAreValid) { EXPECT_TRUE(Body{}.broken_rules().empty()); }

TEST(BodyContract, ValidateIsOneStatusWithALinePerBrokenRule) {
  EXPECT_TRUE(Body{}.validate().ok());
  Body bad;
  bad.geometry.thigh = 3;
  bad.gait.speed = 9;
  const std::vector<Error> rules = bad.broken_rules();
  ASSERT_EQ(rules.size(), 2u);
  const Status status = bad.validate();
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.error().kind, ErrorKind::invalid_argument);
  EXPECT_EQ(status.error().field, "body.thigh");
  EXPECT_EQ(status.error().message, rules[0].message + "\n" + rules[1].message);
  EXPECT_EQ(rules[0].message, "body thigh is 3 m; it must be in [0.1, 2] m");
  EXPECT_EQ(rules[1].message, "body speed is 9 m/s; it must be in [0.1, 5] m/s");
}

TEST(BodyContract, EveryFieldMustBeFinite) {
  struct Field {
    const char* name;
    double& (*member)(Body&);  // the field in its group
  };
  const Field fields[] = {
      {"thigh", [](Body& b) -> double& { return b.geometry.thigh; }},
      {"shank", [](Body& b) -> double& { return b.geometry.shank; }},
      {"ankle_height", [](Body& b) -> double& { return b.geometry.ankle_height; }},
      {"heel_length", [](Body& b) -> double& { return b.geometry.heel_length; }},
      {"toe_length", [](Body& b) -> double& { return b.geometry.toe_length; }},
      {"hip_width", [](Body& b) -> double& { return b.geometry.hip_width; }},
      {"max_heel_rise", [](Body& b) -> double& { return b.limits.max_heel_rise; }},
      {"max_joint_speed", [](Body& b) -> double& { return b.limits.max_joint_speed; }},
      {"step_length", [](Body& b) -> double& { return b.gait.step_length; }},
      {"lift_height", [](Body& b) -> double& { return b.gait.lift_height; }},
      {"speed", [](Body& b) -> double& { return b.gait.speed; }},
      {"clearance", [](Body& b) -> double& { return b.gait.clearance; }},
      {"edge_margin", [](Body& b) -> double& { return b.gait.edge_margin; }},
  };
  for (const Field& f : fields) {
    for (double v : hostile_values) {
      Body body;
      f.member(body) = v;
      const std::vector<Error> errors = body.broken_rules();
      ASSERT_FALSE(errors.empty()) << f.name << " = " << v;
      bool named = false;
      for (const Error& e : errors) named = named || e.field.find(f.name) != std::string::npos;
      EXPECT_TRUE(named) << f.name << " = " << v << ": " << errors.front().field << ": "
                         << errors.front().message;
      for (const Error& e : errors) EXPECT_EQ(e.kind, ErrorKind::invalid_argument);
    }
  }
  for (double v : hostile_values) {
    Body body;
    body.limits.knee.max = v;
    EXPECT_FALSE(body.broken_rules().empty()) << "knee.max = " << v;
    body = Body{};
    body.limits.hip.min = v;
    EXPECT_FALSE(body.broken_rules().empty()) << "hip.min = " << v;
  }
}

TEST(BodyContract, ZeroAndNegativeSegmentsAreRefused) {
  for (double v : {0.0, -0.4, 0.05, 2.5}) {
    Body body;
    body.geometry.thigh = v;
    EXPECT_FALSE(body.broken_rules().empty()) << "thigh " << v;
  }
  Body reversed;
  reversed.limits.knee = {0.0, -1.0};
  EXPECT_FALSE(reversed.broken_rules().empty());
}

// preferred_step_length (body.hpp): with no step length given (0, "auto", the default), the length follows the
// speed as people's does (between speed^0.4 and speed^0.6 over 0.8-1.8 m/s: Grieve 1968's square root, Kuo
// 2001's 0.42), 0.65 m at the default 1.25 m/s; the cadence grows with the speed too, within people's 85-95
// steps a minute at 0.8 m/s and 130-140 at 1.8 (DESIGN.md: 90-125 over ordinary speeds); a given length wins.
TEST(BodyStepLength, FollowsTheSpeedUnlessGiven) {
  Body body;
  EXPECT_EQ(body.gait.step_length, 0.0) << "auto is the default";
  EXPECT_DOUBLE_EQ(preferred_step_length(body), 0.65);
  double last = 0, last_cadence = 0;
  for (double speed = 0.8; speed <= 1.8001; speed += 0.1) {
    body.gait.speed = speed;
    const double length = preferred_step_length(body), cadence = 60 * speed / length;
    EXPECT_GT(length, last) << speed;
    EXPECT_GT(cadence, last_cadence) << speed;
    last = length;
    last_cadence = cadence;
  }
  body.gait.speed = 0.8;
  const double slow = preferred_step_length(body);
  EXPECT_NEAR(60 * 0.8 / slow, 90, 5);
  body.gait.speed = 1.8;
  const double fast = preferred_step_length(body);
  EXPECT_NEAR(60 * 1.8 / fast, 135, 5);
  EXPECT_GT(fast / slow, std::pow(1.8 / 0.8, 0.4));
  EXPECT_LT(fast / slow, std::pow(1.8 / 0.8, 0.6));
  // A longer leg takes a longer step at the same speed.
  Body tall = body;
  tall.geometry.thigh *= 1.2;
  tall.geometry.shank *= 1.2;
  EXPECT_GT(preferred_step_length(tall), fast);
  body.gait.step_length = 0.5;
  EXPECT_EQ(preferred_step_length(body), 0.5) << "a given length wins";
  EXPECT_TRUE(body.broken_rules().empty());
  // Bad speeds give the length at the default speed, never NaN.
  for (double bad : {0.0, -1.0, nan_value, inf_value})
    EXPECT_DOUBLE_EQ(step_length_for_speed(Body{}, bad), 0.65);
}

// The human gait's level steps may be as short as people's at the speed (human_least_level_step_time): 0.5 s
// (120 a minute) up to where the auto step takes 0.5 s, then the auto step's time; 0.5 s with a given length.
TEST(BodyStepLength, TheHumanCadenceCeilingIsPeoplesAtTheSpeedAsked) {
  Body body;
  for (double speed : {0.8, 1.0, 1.25, 1.3}) {
    body.gait.speed = speed;
    EXPECT_EQ(human_least_level_step_time(body), 0.5) << speed;
  }
  for (double speed : {1.6, 1.8}) {
    body.gait.speed = speed;
    EXPECT_DOUBLE_EQ(human_least_level_step_time(body), preferred_step_length(body) / speed) << speed;
    EXPECT_LT(human_least_level_step_time(body), 0.5) << speed;
    body.gait.step_length = 0.65;
    EXPECT_EQ(human_least_level_step_time(body), 0.5) << "a given length keeps 120 a minute";
    body.gait.step_length = 0;
  }
}

// The paper gait keeps the paper's fixed step at every speed where the length is left to the gait
// (body_for_gait, motion.hpp); the human gait's auto follows the speed; a given length is kept in both.
TEST(BodyStepLength, ThePaperGaitKeepsItsFixedStep) {
  Body body;
  for (double speed : {0.8, 1.25, 1.8}) {
    body.gait.speed = speed;
    EXPECT_EQ(preferred_step_length(body_for_gait(body, Gait::paper)), paper_step_length) << speed;
    EXPECT_EQ(preferred_step_length(body_for_gait(body, Gait::human)), step_length_for_speed(body, speed));
  }
  body.gait.step_length = 0.55;
  EXPECT_EQ(body_for_gait(body, Gait::paper).gait.step_length, 0.55);
  EXPECT_EQ(body_for_gait(body, Gait::human).gait.step_length, 0.55);
}

}  // namespace
