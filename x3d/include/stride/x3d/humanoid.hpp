#pragma once
// The H-Anim humanoid: a level-of-articulation-1 skeleton whose joint centres follow the Body's dimensions,
// with segments of simple geometry and feature-point sites on the soles. Plain data built once by
// build_humanoid(); pose_points() is forward kinematics over it (the key reducer and the tests use it).
//
// Scene frame (X3D, Y up, m): the humanoid faces +Z, its left side toward +X; it stands with its soles on y =
// 0 and its hip joint centres at z = 0. Engine x maps to scene z, engine z to scene y. As H-Anim requires,
// every joint has translation 0 and its `center` in the humanoid's coordinates (the default pose is the
// standing pose: legs straight, feet flat, arms hanging), and segment geometry is placed in the same
// coordinates.
//
// Skeleton (parents before children; names for the ISO 19774:2006 / X3D 3.3 / H-Anim 1.1 set, then
// HAnim 2.0):
//   humanoid_root
//     sacroiliac                         segment pelvis
//       l_hip                            l_thigh
//         l_knee                         l_calf
//           l_ankle | l_talocrural       l_hindfoot | l_talus: the foot from heel to the foot joint; heel
//           site
//             l_midtarsal | l_talocalcaneonavicular   l_middistal | l_navicular: the front of the foot; toe
//             site
//       r_... the same
//     vl5                                l5 (the trunk)
//       skullbase                        skull
//       l_shoulder                       l_upperarm
//         l_elbow                        l_forearm
//           l_wrist | l_radiocarpal      l_hand
//       r_... the same
// The foot joint stays at rest (the engine's foot is rigid). Sites (both name sets): l_calcaneus_posterior_pt
// (back of the heel, on the sole) and l_tarsal_distal_phalanx_2_tip (toe tip, on the sole), and r_.
//
// Trunk, head and arm dimensions are the H-Anim default joint centres scaled by the Body's hip height over
// the default's 0.912 m; hips at +-hip_width/2.

#include <array>
#include <cstddef>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

#include "stride/body.hpp"
#include "stride/x3d/shape.hpp"

namespace stride::x3d {

enum class JointId {
  humanoid_root,
  sacroiliac,
  l_hip,
  l_knee,
  l_ankle,
  l_foot,
  r_hip,
  r_knee,
  r_ankle,
  r_foot,
  vl5,
  skullbase,
  l_shoulder,
  l_elbow,
  l_wrist,
  r_shoulder,
  r_elbow,
  r_wrist,
};
inline constexpr std::size_t joint_count = 18;
inline constexpr std::size_t index(JointId id) { return static_cast<std::size_t>(id); }

enum class NameSet {
  iso19774_v1,  // X3D 3.3, VRML97 H-Anim 1.1: l_ankle, l_midtarsal, l_wrist; segments l_hindfoot ...
  hanim_v2,     // X3D 4.0, HAnim 2.0: l_talocrural, l_talocalcaneonavicular, l_radiocarpal; l_talus ...
};

enum class Side { centre, left, right };

struct SiteModel {
  std::string name;
  glm::dvec3 position{0};  // humanoid coordinates, m
};

struct SegmentModel {
  std::string name;
  std::vector<Shape> shapes;  // humanoid coordinates
  std::vector<SiteModel> sites;
};

struct JointModel {
  JointId id = JointId::humanoid_root;
  std::string name;
  int parent = -1;       // index into HumanoidModel::joints, -1 for the root
  glm::dvec3 center{0};  // humanoid coordinates, m
  Side side = Side::centre;
  SegmentModel segment;  // empty name: the joint has no segment
};

struct HumanoidModel {
  std::string name = "stride";
  NameSet names = NameSet::iso19774_v1;
  std::vector<JointModel> joints;  // indexed by JointId; parents before children
  double hip_height = 0;           // hip joint centres above the soles in the default pose, m
  const JointModel& joint(JointId id) const { return joints[index(id)]; }
};

// The joint's name in a name set ("l_ankle" / "l_talocrural").
const char* joint_name(JointId id, NameSet names);

// Builds the humanoid for a valid Body.
HumanoidModel build_humanoid(const Body& body, NameSet names);

// A pose of the humanoid: the root's translation and, for each joint, its rotation about the scene's +X axis
// (right-handed, rad). In this humanoid every joint turns in the sagittal plane, so one angle per joint
// suffices.
struct HumanoidPose {
  glm::dvec3 root_translation{0};           // humanoid_root.translation, scene frame, m
  std::array<double, joint_count> angle{};  // rad about +X; index by JointId
};

// Where one foot's ankle joint centre and its heel and toe sites are for a pose (forward kinematics through
// the joint centres), scene frame, m. `side` is left or right.
struct FootPoints {
  glm::dvec3 ankle, heel, toe;
};
FootPoints foot_points(const HumanoidModel& humanoid, const HumanoidPose& pose, Side side);

}  // namespace stride::x3d
