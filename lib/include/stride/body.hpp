#pragma once
// Body: the walker's dimensions, joint limits and gait preferences. Immutable model data; validate() once.
//
// Default dimensions are an average adult taken from the H-Anim default joint centres (ISO/IEC 19774, metres,
// Y up): hip 0.912, knee 0.487, ankle 0.066 above the ground, so thigh 0.425, shank 0.421 and ankle height
// 0.066. Foot length 0.24 m (a smaller adult foot: Winter's anthropometric tables give about 0.15 of stature)
// split 0.05 behind the ankle and 0.19 ahead of it, so a standard 0.26 m stair tread holds it with a 5 mm
// edge margin. Hip joint centres 0.18 m apart. Gait defaults from DESIGN.md's reference numbers: 1.25 m/s
// preferred speed, a step length that follows the speed (0.65 m at 1.25 m/s), 3 cm lift of the swing sole at
// mid-swing, 2 cm toe clearance.
//
// Joint angle conventions (radians, sagittal plane, all zero when standing straight with the foot flat):
//   hip    thigh angle from the downward vertical, positive when the knee is ahead of the hip (flexion);
//          the pelvis stays upright, so this is also the hip joint angle.
//   knee   flexion, positive when the shank folds back behind the thigh line; never negative (no
//          hyperextension).
//   ankle  dorsiflexion, positive when the toe comes up toward the shank; negative is plantarflexion.
// So the absolute angles are: thigh = hip, shank = hip - knee, foot pitch = hip - knee + ankle.
//
// The fields come in three groups, so code that depends on one group can compare it with ==: the planner's
// step cache keeps its steps while only the gait's speed or step length (or the joint speed limit) changes.
// A new field is a member in its group plus a row in body_fields (stride/fields.hpp): its world-file
// attribute, unit, range and doc; the world files, the schema, the checks and the messages follow from it.

#include <string>
#include <vector>

#include "stride/result.hpp"

namespace stride {

inline constexpr double degrees = 3.14159265358979323846 / 180.0;  // multiply degrees by this to get radians

struct JointRange {
  double min = 0, max = 0;  // radians
  bool contains(double angle, double tolerance = 1e-9) const {
    return angle >= min - tolerance && angle <= max + tolerance;
  }
  bool operator==(const JointRange&) const = default;
};

// Segment lengths, m.
struct BodyGeometry {
  double thigh = 0.425;         // hip joint centre to knee joint centre
  double shank = 0.421;         // knee to ankle
  double ankle_height = 0.066;  // ankle above the sole with the foot flat
  double heel_length = 0.05;    // back of the heel behind the ankle, along the sole
  double toe_length = 0.19;     // toe tip ahead of the ankle, along the sole
  double hip_width = 0.18;      // between the hip joint centres (used by the scene, not the sagittal engine)
  bool operator==(const BodyGeometry&) const = default;
};

// Joint ranges of motion, radians (healthy adult ranges, trimmed toward what walking uses; the knee's is the
// AAOS normal flexion range, 0-135 deg, which a high step over a block just ahead of the feet uses).
struct JointLimits {
  JointRange hip{-30 * degrees, 100 * degrees};
  JointRange knee{0.0, 135 * degrees};
  JointRange ankle{-40 * degrees, 30 * degrees};
  // How far the heel may rise about the toe before the toe leaves the ground.
  double max_heel_rise = 50 * degrees;
  // The fastest any joint turns, rad/s: what people reach. The swinging knee is the fastest joint of a walk;
  // its extension before landing and its flexion after toe-off peak near 350 deg/s at natural cadence and
  // 400-450 deg/s at fast cadence (Winter 1991; DESIGN.md: 350-450 deg/s at brisk speeds). We take the top of
  // that range, 450 deg/s: the limit is a ceiling for every joint at every speed up to 1.8 m/s, and the human
  // gait's knee, ankle and toe need 400-430 deg/s at 1.3 m/s, so a level walk keeps its preferred timing and
  // only a stair swing folding the knee far takes longer where it must (step.hpp, PhaseClock).
  double max_joint_speed = 450 * degrees;
  bool operator==(const JointLimits&) const = default;
};

// The paper gait's fixed step length, m: what it takes where the body leaves the step length to the gait
// (auto), at every speed, as it always has.
inline constexpr double paper_step_length = 0.65;

// Gait preferences.
struct GaitPreferences {
  // Preferred distance between successive footholds on level ground, m; 0 (`auto` in files and on the command
  // line, the default): the gait's own rule, which in the human gait follows the speed as people's step does
  // (preferred_step_length below) and in the paper gait is the paper's fixed paper_step_length
  // (body_for_gait, motion.hpp). A length given here wins in both gaits.
  double step_length = 0;
  double lift_height = 0.03;  // swing sole above the ground as it passes the stance foot (keyframe 1), m
  double speed = 1.25;        // preferred walking speed on level ground, m/s
  // Least gap between the swing sole and the terrain away from take-off and landing, m.
  double clearance = 0.02;
  double edge_margin = 0.005;  // a foot keeps this far from the edge of the surface it stands on, m
  // Preferred time of a short step up (down) one 0.17 m stair riser, s: step_timing (step.hpp) scales the
  // time of every step up (down) by this over its own rule's 0.6275 s, fully from a 0.17 m rise on and in
  // proportion below it. The defaults are that rule's time; with the joint speed limit's clocks the human
  // gait takes 0.73 s a step up and 0.71 s down on 17/29 stairs (people: 0.6-0.75 s, DESIGN.md).
  double stair_step_time_up = 0.6275;
  double stair_step_time_down = 0.6275;
  bool operator==(const GaitPreferences&) const = default;
};

struct Body {
  BodyGeometry geometry;
  JointLimits limits;
  GaitPreferences gait;

  double leg_length() const { return geometry.thigh + geometry.shank; }  // hip to ankle, leg straight
  double foot_length() const { return geometry.heel_length + geometry.toe_length; }

  // Rules: the ranges of body_fields (stride/fields.hpp), one row per field with its unit, range (some
  // depending on other fields: step_length <= 1.6 leg length) and doc. Each broken rule is one Error,
  // naming the field as "body.<name>" ("body.thigh", "body.knee_max"), in the table's order.
  std::vector<Error> broken_rules() const;
  // Ok, or one invalid_argument Error: its message has one line per broken rule (the messages of
  // broken_rules(), in that order), its field is the first broken rule's.
  Status validate() const;

  bool operator==(const Body&) const = default;
};

// The step length the walk prefers on level ground, m: the one source the planner (candidate order, costs,
// look-ahead window, step range) and the gait's timing take it from. The body's gait.step_length when it is
// given (> 0); otherwise (auto) step_length_for_speed(body, gait.speed). A walk in the paper gait gets a body
// whose auto is already the paper's fixed length (body_for_gait, motion.hpp).
double preferred_step_length(const Body& body);
// The step length people take at `speed` (m/s) on level ground, m (the rule, body.cpp): growing with the
// square root of the speed, scaled to the body's leg length, 0.65 m at 1.25 m/s for the default body (0.52 m
// at 0.8, 0.66 at 1.3, 0.78 at 1.8 m/s), within the step_length field's range. A non-finite or non-positive
// speed gives the length at the default speed.
double step_length_for_speed(const Body& body, double speed);
// The shortest a level step of the human gait may take at the body's speed, s: the paper rule's 0.5 s (120
// steps a minute, step.hpp), or less where people's step at that speed takes less (step_length_for_speed
// over the speed: 0.46 s at 1.6 m/s, 0.43 s at 1.8) when the step length follows the speed (auto), so a fast
// walk keeps people's cadence; 0.5 s with a given step length, and at the default speed and below.
double human_least_level_step_time(const Body& body);

}  // namespace stride
