#pragma once
// The walker's 3D pose: what the scene puts on the humanoid, and forward kinematics to every point of the legs.
//
// Frame: the engine frame made 3D, x forward along the walk, y to the walker's left, z up; metres, radians.
// Rest pose: standing straight, feet flat, hip joint centres at (0, +-hip_width / 2, hip height), every rotation
// the identity.
//
// Rotations are glm::dquat, each relative to its parent in the rest pose: the pelvis relative to the world
// (about z: rotation, about x: list), the trunk (vl5) relative to the pelvis, each hip relative to the pelvis,
// knee relative to the thigh, ankle relative to the shank, toe (metatarsophalangeal) relative to the foot.
// Sagittal angles map to rotations about the lateral axis: hip flexion h is a turn of -h about +y (the knee
// comes forward), knee flexion k a turn of +k (the shank folds back), ankle dorsiflexion a a turn of -a (toe
// up), toe dorsiflexion t a turn of -t.
//
// The paper gait's frames have no out-of-plane values (Frame's 3D fields are all 0): every rotation is then
// about y, taken straight from the frame's sagittal angles, and skeleton_points equals frame_leg on x and z.
// A frame with out-of-plane values (the human gait) is posed in 3D: the pelvis turned, listed and shifted, the
// feet placed ankle_inset inside the hips' lines at the sagittal ankle positions with the sagittal foot pitch,
// and each leg solved by a 3D two-link IK (knee bending forward, in the plane of the hip-ankle line and the
// walk direction; the hip takes flexion, abduction and rotation). Where the turned or shifted pelvis would put
// a hip beyond its straight leg's reach, the whole pelvis is lowered just enough (pelvis_drop below), so the
// feet stay exactly where the sagittal engine put them and no standing foot moves.

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "stride/body.hpp"
#include "stride/motion.hpp"

namespace stride {

struct LegRotations {
  glm::dquat hip{1, 0, 0, 0}, knee{1, 0, 0, 0}, ankle{1, 0, 0, 0}, toe{1, 0, 0, 0};
};

struct SkeletonPose {
  glm::dvec3 pelvis{0};                    // midpoint of the hip joint centres, engine frame 3D, m
  glm::dquat pelvis_rotation{1, 0, 0, 0};  // sacroiliac: the pelvis relative to the world
  glm::dquat trunk{1, 0, 0, 0};            // vl5: the trunk relative to the pelvis
  LegRotations left, right;
  const LegRotations& leg(Foot f) const { return f == Foot::left ? left : right; }
};

// Points of one leg, engine frame 3D, m. heel: back of the heel on the sole; ball: the toe joint, on the sole,
// ball_length ahead of the ankle; toe: the toe tip on the sole.
struct LegPoints3 {
  glm::dvec3 hip{0}, knee{0}, ankle{0}, heel{0}, ball{0}, toe{0};
};
struct SkeletonPoints {
  LegPoints3 left, right;
  const LegPoints3& leg(Foot f) const { return f == Foot::left ? left : right; }
};

// How far the toe joint is ahead of the ankle along the sole, m: the body's ball_length when it has one
// (0.14 m of the 0.19 m toe_length by default), clamped into [0, toe_length].
double ball_length(const Body& body);

// True when the frame has out-of-plane values (any of Frame's 3D fields not 0).
bool has_3d_values(const Frame& frame);

// How far the pelvis is lowered below the frame's pelvis height so both hips reach their feet, m (0 for a
// frame without 3D values).
double pelvis_drop(const Body& body, const Frame& frame);

// The frame's pose (see above). Pure; checks nothing: non-finite frame values give non-finite rotations.
SkeletonPose skeleton_pose(const Body& body, const Frame& frame);

// Forward kinematics of a pose: hips from the pelvis, then down each leg.
SkeletonPoints skeleton_points(const Body& body, const SkeletonPose& pose);

// The rotation of `angle` about +y (the walker's left): the sagittal angles' axis.
glm::dquat about_lateral(double angle);

}  // namespace stride
