#pragma once
// The H-Anim humanoid: a skeleton whose joint centres follow the Body's dimensions, its figure (a skin or
// shapes in the segments, figure.hpp) and feature-point sites on the soles. Plain data built once by build_humanoid(); foot_points() is
// forward kinematics over it (the key reducer and the tests use it).
//
// Scene frame (X3D, Y up, m): the humanoid faces +Z, its left side toward +X; it stands with its soles on y =
// 0 and its hip joint centres at z = 0. Engine x maps to scene z, engine y (the walker's left) to scene x,
// engine z to scene y. As H-Anim requires, every joint has translation 0 and its `center` in the humanoid's
// coordinates (the default pose is the standing pose: legs straight, feet flat, arms hanging); each
// segment's geometry sits in one Transform placed at its joint's centre (what the Web3D QA rules expect), the
// shapes inside it relative to that centre.
//
// Skeleton, X3D 3.3 (ISO/IEC 19774:2006 names, humanoid version 1.0; VRML97 uses the same with H-Anim 1.1):
//   humanoid_root
//     sacroiliac                      pelvis
//       l_hip                         l_thigh
//         l_knee                      l_calf
//           l_ankle                   l_hindfoot: heel to ball; site l_calcaneus_posterior_pt
//             l_metatarsal            l_forefoot: the toes (the ball joint); site l_forefoot_tip
//       r_... the same
//       vl5                           l5 (the trunk)
//         skullbase                   skull
//         l_shoulder > l_elbow > l_wrist   l_upperarm, l_forearm, l_hand; r_... the same
// X3D 4.0 (HAnim 2.0, ISO/IEC 19774-1:2019 names, version 2.0): the same moving joints (l_talocrural for the
// ankle, l_metatarsophalangeal_2 for the toes, l_radiocarpal for the wrist; segments l_talus,
// l_tarsal_proximal_phalanx_2, l_carpal), with HAnim 2.0's hierarchy filled in by joints that never turn, so
// that every joint has the parent the standard gives it: l_talocalcaneonavicular > l_cuneonavicular_2 >
// l_tarsometatarsal_2 between ankle and toe joint, l_tarsal_proximal_interphalangeal_2 >
// l_tarsal_distal_interphalangeal_2 (segment l_tarsal_distal_phalanx_2 with the toe-tip site
// l_tarsal_distal_phalanx_2_tip) after it, the vertebrae vl4 .. vl1, vt12 .. vt1, vc7 .. vc1 between vl5 and
// skullbase, and l_sternoclavicular > l_acromioclavicular (on vc7) before each shoulder.
//
// The toe joint's centre is the ball (skeleton.hpp: on the sole, ball_length ahead of the ankle), so the toe
// tip turns about it exactly as skeleton_points() has it. Trunk, head and arm dimensions are the H-Anim
// default joint centres scaled by the Body's hip height over the default's 0.912 m; hips at +-hip_width/2.

#include <array>
#include <cstddef>
#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <string>
#include <vector>

#include "stride/body.hpp"
#include "stride/x3d/figure.hpp"
#include "stride/x3d/shape.hpp"

namespace stride::x3d {

// The joints that move (the rest of a 4.0 skeleton never turns).
enum class JointId {
  humanoid_root,
  sacroiliac,
  l_hip,
  l_knee,
  l_ankle,
  l_toe,
  r_hip,
  r_knee,
  r_ankle,
  r_toe,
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
  iso19774_v1,  // X3D 3.3, VRML97 H-Anim 1.1: l_ankle, l_metatarsal, l_wrist; segments l_hindfoot ...
  hanim_v2,     // X3D 4.0, HAnim 2.0: l_talocrural, l_metatarsophalangeal_2, l_radiocarpal; l_talus ...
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
  std::optional<JointId> id;  // nothing: a joint that never turns (HAnim 2.0's hierarchy filled in)
  std::string name;
  int parent = -1;       // index into HumanoidModel::joints, -1 for the root
  glm::dvec3 center{0};  // humanoid coordinates, m
  Side side = Side::centre;
  SegmentModel segment;  // empty name: the joint has no segment
};

struct HumanoidModel {
  std::string name = "stride";
  NameSet names = NameSet::iso19774_v1;
  std::vector<JointModel> joints;               // parents before children (the order they are written in)
  std::array<std::size_t, joint_count> slot{};  // where each moving joint is in `joints`
  double hip_height = 0;                        // hip joint centres above the soles in the default pose, m
  std::array<glm::dvec3, 2> toe_tip{};          // the toe-tip sites (left, right), humanoid coordinates, m
  SkinMesh skin;  // the skin (figure skin), else empty and the segments carry the figure's shapes
  const JointModel& joint(JointId id) const { return joints[slot[index(id)]]; }
};

// The moving joint's name in a name set ("l_ankle" / "l_talocrural").
const char* joint_name(JointId id, NameSet names);
// The toe-tip site's name ("l_forefoot_tip" / "l_tarsal_distal_phalanx_2_tip"; "r_..." for the right).
std::string toe_tip_site(Side side, NameSet names);
// The heel site's name (both sets): "l_calcaneus_posterior_pt" / "r_...".
std::string heel_site(Side side);

// Builds the humanoid for a valid Body, with its figure (figure.hpp): a skin, or shapes in the segments
// (rounded segments or a skeleton; automatic is taken as segments, the figure every format shows).
HumanoidModel build_humanoid(const Body& body, NameSet names, Figure figure = Figure::segments);

// A pose of the humanoid: the root's translation and each moving joint's rotation relative to its parent
// (about its centre), scene frame. Joints that never turn keep the identity.
struct HumanoidPose {
  glm::dvec3 root_translation{0};  // humanoid_root.translation, scene frame, m
  std::array<glm::dquat, joint_count> rotation = identity_rotations();  // index by JointId
  static std::array<glm::dquat, joint_count> identity_rotations() {
    std::array<glm::dquat, joint_count> r;
    r.fill(glm::dquat{1, 0, 0, 0});
    return r;
  }
};

// Where one foot's ankle joint centre, its heel site, its ball (the toe joint's centre) and its toe-tip site
// are for a pose (forward kinematics through the joint centres), scene frame, m. `side` is left or right.
struct FootPoints {
  glm::dvec3 ankle{0}, heel{0}, ball{0}, toe{0};
};
FootPoints foot_points(const HumanoidModel& humanoid, const HumanoidPose& pose, Side side);

}  // namespace stride::x3d
