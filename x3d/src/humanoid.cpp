#include "stride/x3d/humanoid.hpp"

#include <cmath>
#include <glm/geometric.hpp>

#include "stride/skeleton.hpp"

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
    {"l_metatarsal", "l_metatarsophalangeal_2"},
    {"r_hip", "r_hip"},
    {"r_knee", "r_knee"},
    {"r_ankle", "r_talocrural"},
    {"r_metatarsal", "r_metatarsophalangeal_2"},
    {"vl5", "vl5"},
    {"skullbase", "skullbase"},
    {"l_shoulder", "l_shoulder"},
    {"l_elbow", "l_elbow"},
    {"l_wrist", "l_radiocarpal"},
    {"r_shoulder", "r_shoulder"},
    {"r_elbow", "r_elbow"},
    {"r_wrist", "r_radiocarpal"},
}};

// HAnim 2.0's vertebrae between vl5 and skullbase, from the bottom up.
constexpr std::array<const char*, 23> vertebrae = {"vl4", "vl3", "vl2", "vl1", "vt12", "vt11", "vt10", "vt9",
                                                   "vt8", "vt7", "vt6", "vt5", "vt4",  "vt3",  "vt2",  "vt1",
                                                   "vc7", "vc6", "vc5", "vc4", "vc3",  "vc2",  "vc1"};

// Builds the joint list: parents are always added before their children.
struct Builder {
  HumanoidModel& h;

  std::size_t add(std::optional<JointId> id, std::string name, std::optional<std::size_t> parent,
                  glm::dvec3 centre, Side side, std::string segment = {}) {
    JointModel j;
    j.id = id;
    j.name = std::move(name);
    j.parent = parent ? static_cast<int>(*parent) : -1;
    j.center = centre;
    j.side = side;
    j.segment.name = std::move(segment);
    h.joints.push_back(std::move(j));
    const std::size_t at = h.joints.size() - 1;
    if (id) h.slot[index(*id)] = at;
    return at;
  }
  std::size_t moving(JointId id, std::size_t parent, glm::dvec3 centre, Side side, std::string segment) {
    return add(id, joint_name(id, h.names), parent, centre, side, std::move(segment));
  }
  // Joints that never turn, evenly spaced between `from` and `to` (neither included), each the parent of
  // the next; returns the last.
  std::size_t chain(std::size_t parent, const std::vector<std::string>& names, glm::dvec3 from, glm::dvec3 to,
                    Side side) {
    for (std::size_t i = 0; i < names.size(); ++i) {
      const double u = static_cast<double>(i + 1) / static_cast<double>(names.size() + 1);
      parent = add(std::nullopt, names[i], parent, from + (to - from) * u, side);
    }
    return parent;
  }
  SegmentModel& segment(std::size_t joint) { return h.joints[joint].segment; }
};

const char* prefix(Side side) { return side == Side::left ? "l_" : "r_"; }

// One leg: hip, knee, ankle and toe joints with their segments and the foot's sites.
void add_leg(Builder& b, const Body& body, std::size_t pelvis, Side side) {
  const bool left = side == Side::left, v1 = b.h.names == NameSet::iso19774_v1;
  const double hip_y = b.h.hip_height;
  const double x = (left ? 0.5 : -0.5) * body.geometry.hip_width;
  const std::string p = prefix(side);
  auto id = [&](JointId l, JointId r) { return left ? l : r; };
  const double ball = ball_length(body), toe = body.geometry.toe_length, ah = body.geometry.ankle_height;
  const glm::dvec3 hip{x, hip_y, 0}, knee{x, hip_y - body.geometry.thigh, 0}, ankle{x, ah, 0},
      ball_point{x, 0, ball}, tip{x, 0, toe};

  const std::size_t hj = b.moving(id(JointId::l_hip, JointId::r_hip), pelvis, hip, side, p + "thigh");
  const std::size_t kj = b.moving(id(JointId::l_knee, JointId::r_knee), hj, knee, side, p + "calf");
  const std::size_t aj =
      b.moving(id(JointId::l_ankle, JointId::r_ankle), kj, ankle, side, p + (v1 ? "hindfoot" : "talus"));
  b.segment(aj).sites.push_back({heel_site(side), {x, 0, -body.geometry.heel_length}});

  const std::size_t before_toe =
      v1 ? aj
         : b.chain(aj, {p + "talocalcaneonavicular", p + "cuneonavicular_2", p + "tarsometatarsal_2"}, ankle,
                   ball_point, side);
  const std::size_t tj = b.moving(id(JointId::l_toe, JointId::r_toe), before_toe, ball_point, side,
                                  p + (v1 ? "forefoot" : "tarsal_proximal_phalanx_2"));
  std::size_t tip_joint = tj;
  if (!v1) {
    tip_joint = b.chain(tj, {p + "tarsal_proximal_interphalangeal_2"}, ball_point, tip, side);
    tip_joint =
        b.chain(tip_joint, {p + "tarsal_distal_interphalangeal_2"}, b.h.joints[tip_joint].center, tip, side);
    b.segment(tip_joint).name = p + "tarsal_distal_phalanx_2";
  }
  b.segment(tip_joint).sites.push_back({toe_tip_site(side, b.h.names), tip});
  b.h.toe_tip[left ? 0 : 1] = tip;
}

// One arm hanging from `parent` (vl5, or vc7 through the clavicle joints in HAnim 2.0).
void add_arm(Builder& b, std::size_t parent, Side side) {
  const bool left = side == Side::left, v1 = b.h.names == NameSet::iso19774_v1;
  const double s = b.h.hip_height / 0.912, m = left ? 1.0 : -1.0;
  const std::string p = prefix(side);
  auto id = [&](JointId l, JointId r) { return left ? l : r; };
  const glm::dvec3 shoulder{m * 0.20 * s, 1.38 * s, 0}, elbow{m * 0.22 * s, 1.08 * s, 0},
      wrist{m * 0.23 * s, 0.83 * s, 0};
  if (!v1) {
    parent = b.add(std::nullopt, p + "sternoclavicular", parent, {m * 0.04 * s, 1.40 * s, 0}, side);
    parent = b.add(std::nullopt, p + "acromioclavicular", parent, {m * 0.16 * s, 1.40 * s, 0}, side);
  }
  const std::size_t sj =
      b.moving(id(JointId::l_shoulder, JointId::r_shoulder), parent, shoulder, side, p + "upperarm");
  const std::size_t ej = b.moving(id(JointId::l_elbow, JointId::r_elbow), sj, elbow, side, p + "forearm");
  b.moving(id(JointId::l_wrist, JointId::r_wrist), ej, wrist, side, p + (v1 ? "hand" : "carpal"));
}

// World placement of a joint: p -> t + r p.
struct Placement {
  glm::dquat r{1, 0, 0, 0};
  glm::dvec3 t{0};
  glm::dvec3 operator()(glm::dvec3 p) const { return t + r * p; }
};
// The parent's placement followed by a turn of `rotation` about `centre`.
Placement turned(const Placement& parent, const glm::dquat& rotation, glm::dvec3 centre) {
  return {parent.r * rotation, parent(centre - rotation * centre)};
}

}  // namespace

const char* joint_name(JointId id, NameSet names) {
  const Names& n = joint_names[index(id)];
  return names == NameSet::iso19774_v1 ? n.v1 : n.v2;
}

std::string toe_tip_site(Side side, NameSet names) {
  return std::string(prefix(side)) +
         (names == NameSet::iso19774_v1 ? "forefoot_tip" : "tarsal_distal_phalanx_2_tip");
}

std::string heel_site(Side side) { return std::string(prefix(side)) + "calcaneus_posterior_pt"; }

HumanoidModel build_humanoid(const Body& body, NameSet names, Figure figure) {
  HumanoidModel h;
  h.names = names;
  const bool v1 = names == NameSet::iso19774_v1;
  const double hip_y = body.geometry.ankle_height + body.geometry.shank + body.geometry.thigh;
  h.hip_height = hip_y;
  const double s = hip_y / 0.912;  // scale of the H-Anim default figure
  Builder b{h};

  const std::size_t root = b.moving(JointId::humanoid_root, 0, {0, hip_y, 0}, Side::centre, {});
  h.joints[root].parent = -1;
  const std::size_t pelvis = b.moving(JointId::sacroiliac, root, {0, hip_y, 0}, Side::centre, "pelvis");
  add_leg(b, body, pelvis, Side::left);
  add_leg(b, body, pelvis, Side::right);

  // The trunk hangs from the sacroiliac joint, as H-Anim's hierarchy has it.
  const glm::dvec3 vl5{0, hip_y + 0.13 * s, 0}, skullbase{0, 1.58 * s, 0};
  const std::size_t spine = b.moving(JointId::vl5, pelvis, vl5, Side::centre, "l5");
  std::size_t neck = spine, shoulders = spine;
  if (!v1) {
    const std::vector<std::string> chain(vertebrae.begin(), vertebrae.end());
    neck = b.chain(spine, chain, vl5, skullbase, Side::centre);
    shoulders = neck - 6;  // vc7: the seventh from the top
  }
  b.moving(JointId::skullbase, neck, skullbase, Side::centre, "skull");
  add_arm(b, shoulders, Side::left);
  add_arm(b, shoulders, Side::right);
  if (figure == Figure::skin) {
    h.skin = skin_mesh(body, h);
  } else {
    for (SegmentShape& piece : figure == Figure::skeleton ? skeleton_shapes(h) : segment_shapes(body, h))
      h.joints[h.slot[index(piece.joint)]].segment.shapes.push_back(std::move(piece.shape));
  }
  return h;
}

FootPoints foot_points(const HumanoidModel& humanoid, const HumanoidPose& pose, Side side) {
  // Only the moving joints on the way to the foot: the others turn by the identity.
  const bool left = side != Side::right;
  const JointId chain[] = {JointId::humanoid_root,
                           JointId::sacroiliac,
                           left ? JointId::l_hip : JointId::r_hip,
                           left ? JointId::l_knee : JointId::r_knee,
                           left ? JointId::l_ankle : JointId::r_ankle,
                           left ? JointId::l_toe : JointId::r_toe};
  Placement at{{1, 0, 0, 0}, pose.root_translation};
  std::array<Placement, 6> placed;
  for (std::size_t i = 0; i < 6; ++i) {
    at = turned(at, pose.rotation[index(chain[i])], humanoid.joint(chain[i]).center);
    placed[i] = at;
  }
  const JointModel& ankle = humanoid.joint(chain[4]);
  const JointModel& toe = humanoid.joint(chain[5]);
  FootPoints f;
  f.ankle = placed[4](ankle.center);
  f.heel = placed[4](ankle.segment.sites.at(0).position);
  f.ball = placed[5](toe.center);
  f.toe = placed[5](humanoid.toe_tip[left ? 0 : 1]);
  return f;
}

}  // namespace stride::x3d
