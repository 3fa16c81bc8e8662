#pragma once
// Timelines: the walk as interpolator keys for the humanoid (humanoid.hpp), and key reduction.
//
// Engine to scene (all of the mapping lives here and in humanoid.hpp): each frame's 3D pose is
// stride::skeleton_pose (skeleton.hpp), taken over with the change of basis engine x -> scene z, engine y ->
// scene x, engine z -> scene y (a cyclic permutation, so rotations keep their angle and their axis is
// permuted the same way: a quaternion (w, x, y, z) becomes (w, y, z, x)):
//   humanoid_root.translation = pelvis (the hips' midpoint) in scene coordinates - (0, hip_height, 0)
//   sacroiliac = the pelvis's rotation (relative to the world), vl5 = the trunk's (relative to the pelvis),
//   hips, knees, ankles and toe joints = the legs' rotations, each relative to its parent as skeleton.hpp has
//   them.
// So whatever the gait puts into the skeleton pose shows in the scene, and forward kinematics over the joint
// centres gives skeleton_points(). Arms (the engine has none): each shoulder swings about the scene's +X
// opposite to its own leg, arm = 0.5 * (hip of the other leg - hip of this leg) (sagittal angles), scene
// angle -arm (forward when the other leg is forward), and the elbow bends 12 deg plus 0.4 of the forward
// swing, scene angle -elbow.
//
// Keys are frame times over the duration, ascending in [0, 1] (a frame at the same time as the previous one
// is skipped); the first key is 0 and the last 1: when the motion's first frame comes after 0 or its last
// before the duration, that frame's pose is held (an extra key). Consecutive key rotations of a joint are
// far less than pi apart (joint ranges), so the browser's shortest-arc slerp turns the way the joint does.

#include <array>
#include <cstddef>
#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <vector>

#include "stride/motion.hpp"
#include "stride/path_terrain.hpp"
#include "stride/skeleton.hpp"
#include "stride/x3d/humanoid.hpp"

namespace stride::x3d {

struct PositionTrack {
  std::vector<double> key;        // fraction of the cycle, ascending in [0, 1]
  std::vector<glm::dvec3> value;  // humanoid_root.translation, scene frame, m
};

struct RotationTrack {
  JointId joint = JointId::humanoid_root;
  std::vector<double> key;        // fraction of the cycle, ascending in [0, 1]
  std::vector<glm::dquat> value;  // the joint's rotation, scene frame, unit quaternions
};

struct Timelines {
  double duration = 0;     // s (the TimeSensor's cycleInterval)
  std::size_t frames = 0;  // frames of the motion sampled
  PositionTrack root;
  // One per moving joint: pelvis, trunk, hips, knees, ankles, toes, shoulders, elbows.
  std::vector<RotationTrack> rotations;
  // Per key of the full timelines: whether each foot (left, right) stands on the ground (the engine's contact
  // is not none). Key reduction holds standing feet tighter; reduce_keys leaves it empty.
  std::vector<std::array<bool, 2>> standing;
};

// The walk's 3D pose at frame k, the one source of every frame's pose in a scene: skeleton_pose for a straight
// walk (no path), pose_on_path (plane_walk.hpp) for a walk laid onto a path (the pelvis rotation then holds the
// path's heading, so it shows on sacroiliac and everything below turns with it; over a height field the feet
// stand on the field). `body` is the body the motion was made for; k indexes motion.frames.
SkeletonPose walk_pose(const Body& body, const Motion& motion, std::size_t k, const PathTerrain* laid);

// The humanoid's pose for one engine frame (mapping above). `body` is the body the motion was made for.
HumanoidPose scene_pose(const HumanoidModel& humanoid, const Body& body, const Frame& frame);
// The same from the frame's 3D pose (the arms still swing from the frame's hip angles).
HumanoidPose scene_pose(const HumanoidModel& humanoid, const SkeletonPose& skeleton, const Frame& frame);

// Engine frame (x forward, y left, z up) to scene frame, for points and for rotations.
glm::dvec3 to_scene(glm::dvec3 engine);
glm::dquat to_scene(const glm::dquat& engine);

// One key per frame, each frame posed by walk_pose (laid onto `laid`'s path when there is one). The motion must have
// at least one frame and a positive duration.
Timelines sample_timelines(const HumanoidModel& humanoid, const Body& body, const Motion& motion,
                           const PathTerrain* laid = nullptr);

// Evaluation with X3D's rules: linear between keys for positions, shortest-arc slerp for rotations; clamped
// outside the keys.
glm::dvec3 evaluate(const PositionTrack& track, double fraction);
glm::dquat evaluate(const RotationTrack& track, double fraction);
HumanoidPose evaluate_pose(const Timelines& timelines, double fraction);

// The angle between two rotations, rad.
double angle_between(const glm::dquat& a, const glm::dquat& b);

struct ReductionBounds {
  double joint_rad = 0.25 * degrees;  // per joint rotation, radians
  double foot_m = 0.002;              // ankle, heel, ball and toe positions, m
  // A standing foot, so it neither slides nor sinks in the file (the engine's own checks allow 0.5 mm of
  // sliding and 1 mm of sinking; a quarter millimetre each way keeps the file's foot within them), m.
  double standing_foot_m = 0.00025;
  double sink_m = 0.0005;  // no heel, ball or toe lower than the full timelines put it by more, m
};

// Drops keys the interpolation reproduces: at every key of `full`, each reduced joint rotation is within
// bounds.joint_rad of the full one, and each foot's ankle, heel, ball and toe (foot_points) within
// bounds.foot_m of where the full timelines put them (bounds.standing_foot_m where the foot stands), none of
// heel, ball and toe more than bounds.sink_m below it. First and last keys are always kept. Method: where a
// foot stands, every key of the root, the pelvis and that leg is kept (0.25 mm through five joints each
// interpolated on its own needs nearly all of them anyway); each track then keeps, greedily, the furthest key
// each stretch can reach within the track's own bound (the root with half the foot bound); then forward
// kinematics at every key where the foot is not exact, and wherever a foot is off by more than its bound, the
// key at the worst frame of that stretch is put back in the root, the pelvis and that leg's tracks, and only
// the stretches those keys changed are checked again, until no foot is off. The work is linear in the frames
// (times the log of a kept stretch's length), with no sine or cosine per sample where frames are evenly
// spaced. Bounds are met with a 5% margin for the text rounding of the writers.
Timelines reduce_keys(const Timelines& full, const HumanoidModel& humanoid, const ReductionBounds& bounds);
// The same, the kept keys moved to the front of full's own vectors (no second copy of the timelines).
Timelines reduce_keys(Timelines&& full, const HumanoidModel& humanoid, const ReductionBounds& bounds);

}  // namespace stride::x3d
