#include "stride/x3d/humanoid.hpp"

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat4x4.hpp>

namespace stride::x3d {

namespace {

struct Names {
  const char* v1;
  const char* v2;
};

constexpr std::array<Names, joint_count> joint_names = {{
    {"humanoid_root", "humanoid_root"},
    {"sacroiliac", "sacroiliac"},
    {"l_hip", "l_hip"},
    {"l_knee", "l_knee"},
    {"l_ankle", "l_talocrural"},
    {"l_midtarsal", "l_talocalcaneonavicular"},
    {"r_hip", "r_hip"},
    {"r_knee", "r_knee"},
    {"r_ankle", "r_talocrural"},
    {"r_midtarsal", "r_talocalcaneonavicular"},
    {"vl5", "vl5"},
    {"skullbase", "skullbase"},
    {"l_shoulder", "l_shoulder"},
    {"l_elbow", "l_elbow"},
    {"l_wrist", "l_radiocarpal"},
    {"r_shoulder", "r_shoulder"},
    {"r_elbow", "r_elbow"},
    {"r_wrist", "r_radiocarpal"},
}};

const glm::dvec3 left_colour{0.20, 0.45, 0.85};   // blue
const glm::dvec3 right_colour{0.85, 0.33, 0.18};  // orange-red
const glm::dvec3 centre_colour{0.72, 0.72, 0.70};
const glm::dvec3 skin_colour{0.93, 0.78, 0.64};

}  // namespace

const char* joint_name(JointId id, NameSet names) {
  const Names& n = joint_names[index(id)];
  return names == NameSet::iso19774_v1 ? n.v1 : n.v2;
}

HumanoidModel build_humanoid(const Body& body, NameSet names) {
  HumanoidModel h;
  h.names = names;
  const bool v1 = names == NameSet::iso19774_v1;
  const double hip_y = body.geometry.ankle_height + body.geometry.shank + body.geometry.thigh;
  h.hip_height = hip_y;
  const double s = hip_y / 0.912;  // scale of the H-Anim default figure
  const double hw = body.geometry.hip_width / 2;
  const double foot_joint_z = 0.45 * body.geometry.toe_length;
  const double foot_width = 0.09 * s;

  h.joints.resize(joint_count);
  auto set = [&](JointId id, JointId parent, glm::dvec3 centre, Side side) -> JointModel& {
    JointModel& j = h.joints[index(id)];
    j.id = id;
    j.name = joint_name(id, names);
    j.parent = id == JointId::humanoid_root ? -1 : static_cast<int>(index(parent));
    j.center = centre;
    j.side = side;
    return j;
  };

  set(JointId::humanoid_root, JointId::humanoid_root, {0, hip_y, 0}, Side::centre);
  JointModel& sacroiliac = set(JointId::sacroiliac, JointId::humanoid_root, {0, hip_y, 0}, Side::centre);
  sacroiliac.segment.name = "pelvis";
  sacroiliac.segment.shapes.push_back(box_between({-hw - 0.06 * s, hip_y - 0.05 * s, -0.10 * s},
                                                  {hw + 0.06 * s, hip_y + 0.11 * s, 0.10 * s},
                                                  centre_colour));

  for (const Side side : {Side::left, Side::right}) {
    const bool left = side == Side::left;
    const double x = left ? hw : -hw;
    const glm::dvec3 colour = left ? left_colour : right_colour;
    const char* p = left ? "l_" : "r_";
    auto id = [&](JointId l, JointId r) { return left ? l : r; };
    const glm::dvec3 hip{x, hip_y, 0}, knee{x, hip_y - body.geometry.thigh, 0},
        ankle{x, body.geometry.ankle_height, 0};
    const glm::dvec3 foot_joint{x, 0.5 * body.geometry.ankle_height, foot_joint_z};

    JointModel& hip_joint = set(id(JointId::l_hip, JointId::r_hip), JointId::sacroiliac, hip, side);
    hip_joint.segment.name = std::string(p) + "thigh";
    hip_joint.segment.shapes.push_back(cylinder_between(hip, knee, 0.065 * s, colour));

    JointModel& knee_joint = set(id(JointId::l_knee, JointId::r_knee), hip_joint.id, knee, side);
    knee_joint.segment.name = std::string(p) + "calf";
    knee_joint.segment.shapes.push_back(sphere_at(knee, 0.055 * s, colour));
    knee_joint.segment.shapes.push_back(cylinder_between(knee, ankle, 0.048 * s, colour));

    JointModel& ankle_joint = set(id(JointId::l_ankle, JointId::r_ankle), knee_joint.id, ankle, side);
    ankle_joint.segment.name = std::string(p) + (v1 ? "hindfoot" : "talus");
    ankle_joint.segment.shapes.push_back(sphere_at(ankle, 0.04 * s, colour));
    ankle_joint.segment.shapes.push_back(
        box_between({x - foot_width / 2, 0, -body.geometry.heel_length},
                    {x + foot_width / 2, body.geometry.ankle_height, foot_joint_z}, colour));
    ankle_joint.segment.sites.push_back(
        {std::string(p) + "calcaneus_posterior_pt", {x, 0, -body.geometry.heel_length}});

    JointModel& foot = set(id(JointId::l_foot, JointId::r_foot), ankle_joint.id, foot_joint, side);
    foot.segment.name = std::string(p) + (v1 ? "middistal" : "navicular");
    foot.segment.shapes.push_back(box_between(
        {x - foot_width / 2, 0, foot_joint_z},
        {x + foot_width / 2, 0.6 * body.geometry.ankle_height, body.geometry.toe_length}, colour));
    foot.segment.sites.push_back(
        {std::string(p) + "tarsal_distal_phalanx_2_tip", {x, 0, body.geometry.toe_length}});
  }

  const glm::dvec3 vl5{0, hip_y + 0.13 * s, 0}, skullbase{0, 1.58 * s, 0};
  JointModel& spine = set(JointId::vl5, JointId::humanoid_root, vl5, Side::centre);
  spine.segment.name = "l5";
  spine.segment.shapes.push_back(
      box_between({-0.16 * s, hip_y + 0.10 * s, -0.09 * s}, {0.16 * s, 1.43 * s, 0.09 * s}, centre_colour));
  JointModel& head = set(JointId::skullbase, JointId::vl5, skullbase, Side::centre);
  head.segment.name = "skull";
  head.segment.shapes.push_back(cylinder_between({0, 1.42 * s, 0}, skullbase, 0.045 * s, skin_colour));
  head.segment.shapes.push_back(sphere_at({0, 1.58 * s + 0.09 * s, 0.01 * s}, 0.11 * s, skin_colour));

  for (const Side side : {Side::left, Side::right}) {
    const bool left = side == Side::left;
    const double m = left ? 1.0 : -1.0;
    const glm::dvec3 colour = left ? left_colour : right_colour;
    const char* p = left ? "l_" : "r_";
    auto id = [&](JointId l, JointId r) { return left ? l : r; };
    const glm::dvec3 shoulder{m * 0.20 * s, 1.38 * s, 0}, elbow{m * 0.22 * s, 1.08 * s, 0},
        wrist{m * 0.23 * s, 0.83 * s, 0};
    JointModel& sj = set(id(JointId::l_shoulder, JointId::r_shoulder), JointId::vl5, shoulder, side);
    sj.segment.name = std::string(p) + "upperarm";
    sj.segment.shapes.push_back(sphere_at(shoulder, 0.05 * s, colour));
    sj.segment.shapes.push_back(cylinder_between(shoulder, elbow, 0.04 * s, colour));
    JointModel& ej = set(id(JointId::l_elbow, JointId::r_elbow), sj.id, elbow, side);
    ej.segment.name = std::string(p) + "forearm";
    ej.segment.shapes.push_back(cylinder_between(elbow, wrist, 0.033 * s, colour));
    JointModel& wj = set(id(JointId::l_wrist, JointId::r_wrist), ej.id, wrist, side);
    wj.segment.name = std::string(p) + "hand";
    wj.segment.shapes.push_back(box_between({wrist.x - 0.015 * s, wrist.y - 0.16 * s, -0.04 * s},
                                            {wrist.x + 0.015 * s, wrist.y, 0.04 * s}, skin_colour));
  }
  return h;
}

FootPoints foot_points(const HumanoidModel& humanoid, const HumanoidPose& pose, Side side) {
  // World matrix of each joint: parent * T(center) * R_x(angle) * T(-center); the root adds its translation.
  std::array<glm::dmat4, joint_count> world{};
  for (std::size_t i = 0; i < humanoid.joints.size(); ++i) {
    const JointModel& j = humanoid.joints[i];
    glm::dmat4 local = glm::translate(glm::dmat4(1.0), j.center);
    local = glm::rotate(local, pose.angle[i], glm::dvec3{1, 0, 0});
    local = glm::translate(local, -j.center);
    if (j.parent < 0) {
      world[i] = glm::translate(glm::dmat4(1.0), pose.root_translation) * local;
    } else {
      world[i] = world[static_cast<std::size_t>(j.parent)] * local;
    }
  }
  const bool left = side != Side::right;
  const JointModel& ankle = humanoid.joint(left ? JointId::l_ankle : JointId::r_ankle);
  const JointModel& foot = humanoid.joint(left ? JointId::l_foot : JointId::r_foot);
  auto at = [&](const JointModel& j, glm::dvec3 p) {
    return glm::dvec3(world[index(j.id)] * glm::dvec4(p, 1.0));
  };
  FootPoints f;
  f.ankle = at(ankle, ankle.center);
  f.heel = at(ankle, ankle.segment.sites.at(0).position);
  f.toe = at(foot, foot.segment.sites.at(0).position);
  return f;
}

}  // namespace stride::x3d
