#pragma once
// Timelines: the walk as interpolator keys for the humanoid (humanoid.hpp), and key reduction.
//
// Engine to scene (all of the mapping lives here and in humanoid.hpp):
//   root translation = (0, pelvis.z - hip_height, pelvis.x)   (engine pelvis is the hip joint centre; the
//                      humanoid's default pose has its hips hip_height above y = 0 at z = 0)
//   joint rotations, all about the scene's +X axis (right-handed: +Y turns toward +Z):
//     hip   -hip     a thigh swinging forward (engine: toward +x = scene +Z) turns its lower end from -Y
//     toward
//                    +Z, which is a negative turn about +X
//     knee  +knee    flexion folds the shank back (toward -Z)
//     ankle -ankle   dorsiflexion lifts the toe (scene +Z end of the foot) toward +Y
//   The chain composes the engine's absolute angles: thigh = hip, shank = hip - knee, foot = hip - knee +
//   ankle. Arms (the engine has none): each shoulder swings opposite to its own leg,
//     arm = 0.5 * (hip of the other leg - hip of this leg), scene angle -arm (forward when the other leg is
//     forward), and the elbow bends 12 deg plus 0.4 of the forward swing, scene angle -elbow.
//
// Keys are frame times over the duration, ascending in [0, 1] (a frame at the same time as the previous one
// is skipped); the first key is 0 and the last 1: when the motion's first frame comes after 0 or its last
// before the duration, that frame's pose is held (an extra key). Every joint angle stays inside the body's
// ranges, so consecutive key values of a joint differ by less than 130 deg < pi and the browser's
// shortest-arc slerp turns the same way as the angle.

#include <cstddef>
#include <glm/vec3.hpp>
#include <optional>
#include <vector>

#include "stride/motion.hpp"
#include "stride/x3d/humanoid.hpp"

namespace stride::x3d {

struct PositionTrack {
  std::vector<double> key;        // fraction of the cycle, ascending in [0, 1]
  std::vector<glm::dvec3> value;  // humanoid_root.translation, scene frame, m
};

struct AngleTrack {
  JointId joint = JointId::humanoid_root;
  std::vector<double> key;    // fraction of the cycle, ascending in [0, 1]
  std::vector<double> angle;  // rad about the scene's +X axis
};

struct Timelines {
  double duration = 0;     // s (the TimeSensor's cycleInterval)
  std::size_t frames = 0;  // frames of the motion sampled
  PositionTrack root;
  std::vector<AngleTrack> rotations;  // one per moving joint: hips, knees, ankles, shoulders, elbows
};

// The humanoid's pose for one engine frame (mapping above). `body` is the body the motion was made for.
HumanoidPose scene_pose(const HumanoidModel& humanoid, const Body& body, const Frame& frame);

// One key per frame. The motion must have at least one frame and a positive duration.
Timelines sample_timelines(const HumanoidModel& humanoid, const Body& body, const Motion& motion);

// Evaluation with X3D's rules: linear between keys for positions, shortest-arc slerp for rotations (for
// rotations about one axis less than pi apart, linear in the angle); clamped outside the keys.
glm::dvec3 evaluate(const PositionTrack& track, double fraction);
double evaluate(const AngleTrack& track, double fraction);
HumanoidPose evaluate_pose(const Timelines& timelines, double fraction);

struct ReductionBounds {
  double joint_rad = 0.25 * degrees;  // per joint angle, radians
  double foot_m = 0.002;              // ankle, heel and toe positions, m
};

// Drops keys the interpolation reproduces: at every key of `full`, each reduced joint angle is within
// bounds.joint_rad of the full one, and each foot's ankle, heel and toe (foot_points) within bounds.foot_m of where
// the full timelines put them. First and last keys are always kept. Method: per track, Douglas-Peucker on the
// interpolation error (the root with half the foot bound); then forward kinematics at every key, and wherever
// a foot is off by more than its bound, the key at the worst frame of that stretch is put back in the root
// and that leg's tracks, until no foot is off. Bounds are met with a 5% margin for the text rounding of the
// writers.
Timelines reduce_keys(const Timelines& full, const HumanoidModel& humanoid, const ReductionBounds& bounds);

}  // namespace stride::x3d
