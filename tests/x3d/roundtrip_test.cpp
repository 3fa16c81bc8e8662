// Round trip: the exported X3D, read back with libxml2 and nothing of the exporter, puts the feet where the
// engine put them. The test evaluates the file's interpolators at every frame time with X3D's rules (linear
// for PositionInterpolator, shortest-arc slerp for OrientationInterpolator), follows the ROUTEs to the
// joints, runs forward kinematics through the joints' centres (X3D Transform semantics: T * C * R * -C,
// nested) to the heel and toe sites and the ankle joint centre, and compares with the engine's frame_leg()
// mapped to the scene (engine x -> scene z, engine z -> scene y, left foot at +hip_width/2 on scene x). This
// is what proves the joint-angle signs, the root translation and the key reduction.
#include <gtest/gtest.h>
#include <libxml/parser.h>
#include <libxml/tree.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>

#include "stride/x3d/export.hpp"
#include "test_walks.hpp"
#include "xml_support.hpp"

namespace stride::x3d {
namespace {

constexpr double pi = 3.14159265358979323846;

struct Vec {
  double x = 0, y = 0, z = 0;
};
Vec operator+(Vec a, Vec b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec operator-(Vec a, Vec b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
double length(Vec a) { return std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z); }

struct Quat {
  double w = 1, x = 0, y = 0, z = 0;
};
Quat from_axis_angle(double ax, double ay, double az, double angle) {
  const double n = std::sqrt(ax * ax + ay * ay + az * az);
  const double s = std::sin(angle / 2) / n;
  return {std::cos(angle / 2), ax * s, ay * s, az * s};
}
Quat mul(Quat a, Quat b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}
Vec rotate(Quat q, Vec v) {
  const Quat p{0, v.x, v.y, v.z};
  const Quat c{q.w, -q.x, -q.y, -q.z};
  const Quat r = mul(mul(q, p), c);
  return {r.x, r.y, r.z};
}
double dot(Quat a, Quat b) { return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z; }
// Shortest-arc spherical linear interpolation (X3D OrientationInterpolator).
Quat slerp(Quat a, Quat b, double u) {
  double d = dot(a, b);
  if (d < 0) {
    b = {-b.w, -b.x, -b.y, -b.z};
    d = -d;
  }
  if (d > 0.9999999) {
    Quat r{a.w + (b.w - a.w) * u, a.x + (b.x - a.x) * u, a.y + (b.y - a.y) * u, a.z + (b.z - a.z) * u};
    const double n = std::sqrt(dot(r, r));
    return {r.w / n, r.x / n, r.y / n, r.z / n};
  }
  const double theta = std::acos(d);
  const double sa = std::sin((1 - u) * theta) / std::sin(theta), sb = std::sin(u * theta) / std::sin(theta);
  return {a.w * sa + b.w * sb, a.x * sa + b.x * sb, a.y * sa + b.y * sb, a.z * sa + b.z * sb};
}
// Angle between two rotations, rad.
double angle_between(Quat a, Quat b) { return 2 * std::acos(std::min(1.0, std::abs(dot(a, b)))); }

std::vector<double> numbers(const std::string& text) {
  std::string t = text;
  std::replace(t.begin(), t.end(), ',', ' ');
  std::istringstream in(t);
  std::vector<double> v;
  double d;
  while (in >> d) v.push_back(d);
  return v;
}

using testing::attribute;
bool is(xmlNodePtr n, const char* name) {
  return xmlStrEqual(n->name, reinterpret_cast<const xmlChar*>(name));
}
Vec vec3(const std::string& text, Vec fallback = {}) {
  const auto v = numbers(text);
  return v.size() == 3 ? Vec{v[0], v[1], v[2]} : fallback;
}

struct Interpolator {
  std::vector<double> key;
  std::vector<double> value;  // 3 or 4 numbers per key
  int width = 3;
};

// What the file says, read with nothing of the exporter.
struct ParsedScene {
  struct Joint {
    std::string name;
    int parent = -1;
    Vec center, translation;
    Quat rotation;
    const Interpolator* rotation_source = nullptr;
    const Interpolator* translation_source = nullptr;
  };
  struct Site {
    std::string name;
    int joint = -1;
    Vec translation;
  };
  double cycle = 0;
  std::vector<Joint> joints;
  std::vector<Site> sites;
  std::map<std::string, Interpolator> interpolators;  // by DEF

  int joint_index(const std::string& name) const {
    for (std::size_t i = 0; i < joints.size(); ++i) {
      if (joints[i].name == name) return static_cast<int>(i);
    }
    return -1;
  }
};

void read_skeleton(xmlNodePtr node, int parent_joint, ParsedScene& s,
                   std::map<std::string, int>& joint_by_def) {
  for (xmlNodePtr n = node; n; n = n->next) {
    if (n->type != XML_ELEMENT_NODE || !attribute(n, "USE").empty()) continue;
    int here = parent_joint;
    if (is(n, "HAnimJoint")) {
      ParsedScene::Joint j;
      j.name = attribute(n, "name");
      j.parent = parent_joint;
      j.center = vec3(attribute(n, "center"));
      j.translation = vec3(attribute(n, "translation"));
      const auto r = numbers(attribute(n, "rotation"));
      if (r.size() == 4) j.rotation = from_axis_angle(r[0], r[1], r[2], r[3]);
      s.joints.push_back(j);
      here = static_cast<int>(s.joints.size()) - 1;
      joint_by_def[attribute(n, "DEF")] = here;
    } else if (is(n, "HAnimSite")) {
      s.sites.push_back({attribute(n, "name"), parent_joint, vec3(attribute(n, "translation"))});
    }
    if (is(n, "HAnimJoint") || is(n, "HAnimSegment") || is(n, "HAnimHumanoid") || is(n, "Scene") ||
        is(n, "X3D")) {
      read_skeleton(n->children, here, s, joint_by_def);
    }
  }
}

ParsedScene parse_scene(const std::string& text) {
  ParsedScene s;
  xmlDocPtr doc =
      xmlReadMemory(text.data(), static_cast<int>(text.size()), "scene.x3d", nullptr, XML_PARSE_NONET);
  if (!doc) return s;
  std::map<std::string, int> joint_by_def;
  read_skeleton(xmlDocGetRootElement(doc), -1, s, joint_by_def);
  std::vector<std::array<std::string, 4>> routes;
  std::function<void(xmlNodePtr)> scan = [&](xmlNodePtr node) {
    for (xmlNodePtr n = node; n; n = n->next) {
      if (n->type != XML_ELEMENT_NODE) continue;
      if (is(n, "TimeSensor")) s.cycle = std::stod(attribute(n, "cycleInterval"));
      if (is(n, "PositionInterpolator") || is(n, "OrientationInterpolator")) {
        Interpolator in;
        in.key = numbers(attribute(n, "key"));
        in.value = numbers(attribute(n, "keyValue"));
        in.width = is(n, "PositionInterpolator") ? 3 : 4;
        s.interpolators[attribute(n, "DEF")] = in;
      }
      if (is(n, "ROUTE")) {
        routes.push_back({attribute(n, "fromNode"), attribute(n, "fromField"), attribute(n, "toNode"),
                          attribute(n, "toField")});
      }
      scan(n->children);
    }
  };
  scan(xmlDocGetRootElement(doc));
  for (const auto& [from, from_field, to, to_field] : routes) {
    if (from_field != "value_changed" || !s.interpolators.count(from) || !joint_by_def.count(to)) continue;
    ParsedScene::Joint& j = s.joints[static_cast<std::size_t>(joint_by_def[to])];
    if (to_field == "rotation" || to_field == "set_rotation") j.rotation_source = &s.interpolators[from];
    if (to_field == "translation" || to_field == "set_translation")
      j.translation_source = &s.interpolators[from];
  }
  xmlFreeDoc(doc);
  return s;
}

// Interpolator value at a fraction (X3D: clamp outside the keys; linear or shortest-arc slerp inside).
// Positions as x y z, rotations as a quaternion w x y z. Needs at least two keys.
std::vector<double> value_at(const Interpolator& in, double f) {
  const std::size_t n = in.key.size();
  auto at = [&](std::size_t i) {
    return std::vector<double>(in.value.begin() + static_cast<long>(i) * in.width,
                               in.value.begin() + static_cast<long>(i + 1) * in.width);
  };
  std::size_t i = 0;
  double u = 0;
  if (f >= in.key.back()) {
    i = n - 2;
    u = 1;
  } else if (f > in.key.front()) {
    i = static_cast<std::size_t>(std::upper_bound(in.key.begin(), in.key.end(), f) - in.key.begin()) - 1;
    u = (f - in.key[i]) / (in.key[i + 1] - in.key[i]);
  }
  const auto a = at(i), b = at(i + 1);
  if (in.width == 3) return {a[0] + (b[0] - a[0]) * u, a[1] + (b[1] - a[1]) * u, a[2] + (b[2] - a[2]) * u};
  const Quat q = slerp(from_axis_angle(a[0], a[1], a[2], a[3]), from_axis_angle(b[0], b[1], b[2], b[3]), u);
  return {q.w, q.x, q.y, q.z};  // as a quaternion
}

struct Pose3 {
  Quat r;
  Vec t;
};
// World position of every site at a fraction.
std::map<std::string, Vec> site_positions(const ParsedScene& s, double f,
                                          std::map<std::string, Vec>* joints_at) {
  std::vector<Pose3> world(s.joints.size());
  for (std::size_t i = 0; i < s.joints.size(); ++i) {
    const auto& j = s.joints[i];
    Quat r = j.rotation;
    Vec t = j.translation;
    if (j.rotation_source) {
      const auto q = value_at(*j.rotation_source, f);
      r = {q[0], q[1], q[2], q[3]};
    }
    if (j.translation_source) {
      const auto p = value_at(*j.translation_source, f);
      t = {p[0], p[1], p[2]};
    }
    // local(p) = t + c + R (p - c)
    Pose3 local{r, t + j.center - rotate(r, j.center)};
    if (j.parent < 0) {
      world[i] = local;
    } else {
      const Pose3& p = world[static_cast<std::size_t>(j.parent)];
      world[i] = {mul(p.r, local.r), p.t + rotate(p.r, local.t)};
    }
    if (joints_at) (*joints_at)[j.name] = world[i].t + rotate(world[i].r, j.center);
  }
  std::map<std::string, Vec> out;
  for (const auto& site : s.sites) {
    const Pose3& p = world[static_cast<std::size_t>(site.joint)];
    out[site.name] = p.t + rotate(p.r, site.translation);
  }
  return out;
}

std::string export_x3d(const testing::Walk& w, const ExportOptions& options) {
  std::ostringstream out;
  const auto status = write_scene(out, w.terrain, w.motion, Format::x3d, options);
  EXPECT_TRUE(status.ok()) << (status.ok() ? "" : status.error().message);
  return out.str();
}

// Largest distance between the file's feet and the engine's over every frame.
double worst_foot_error(const testing::Walk& w, const ParsedScene& s, const std::string& ankle_name) {
  double worst = 0;
  const Body& body = w.motion.body;
  for (const Frame& frame : w.motion.frames) {
    std::map<std::string, Vec> joints;
    const auto sites = site_positions(s, frame.time / s.cycle, &joints);
    for (const Foot foot : {Foot::left, Foot::right}) {
      const LegPoints p = frame_leg(body, frame, foot);
      const double x = (foot == Foot::left ? 1 : -1) * body.geometry.hip_width / 2;
      const std::string side = foot == Foot::left ? "l_" : "r_";
      auto scene = [&](glm::dvec2 e) { return Vec{x, e.y, e.x}; };
      const double heel = length(sites.at(side + "calcaneus_posterior_pt") - scene(p.heel));
      const double toe = length(sites.at(side + "tarsal_distal_phalanx_2_tip") - scene(p.toe));
      const double ankle = length(joints.at(side + ankle_name) - scene(p.ankle));
      worst = std::max({worst, heel, toe, ankle});
      if (std::getenv("STRIDE_DEBUG_ROUNDTRIP") && std::max({heel, toe, ankle}) > 0.002) {
        std::printf("t %.4f %s heel %.4f toe %.4f ankle %.4f\n", frame.time, side.c_str(), heel, toe, ankle);
      }
    }
  }
  return worst;
}

class RoundTrip : public ::testing::TestWithParam<std::string> {};

TEST_P(RoundTrip, FeetMatchTheEngineWithKeyReduction) {
  STRIDE_MAKE_WALK(w, GetParam());
  for (const std::string version : {"3.3", "4.0"}) {
    SCOPED_TRACE(version);
    ExportOptions options;
    options.x3d_version = *x3d_version_from_string(version);
    const ParsedScene s = parse_scene(export_x3d(w, options));
    ASSERT_EQ(s.joints.size(), 18u);
    ASSERT_EQ(s.sites.size(), 4u);
    EXPECT_NEAR(s.cycle, w.motion.duration, 1e-6);
    EXPECT_LE(worst_foot_error(w, s, version == "3.3" ? "ankle" : "talocrural"), 0.002);
  }
}

TEST_P(RoundTrip, FeetMatchTheEngineExactlyWithoutReduction) {
  STRIDE_MAKE_WALK(w, GetParam());
  ExportOptions options;
  options.reduce_keys = false;
  const ParsedScene s = parse_scene(export_x3d(w, options));
  // Only the text rounding of the numbers remains (1e-5 m, 1e-6 rad).
  EXPECT_LE(worst_foot_error(w, s, "ankle"), 5e-5);
}

TEST_P(RoundTrip, ReducedJointsStayWithinTheirBoundAndKeysAreSound) {
  STRIDE_MAKE_WALK(w, GetParam());
  ExportOptions full_options;
  full_options.reduce_keys = false;
  const ParsedScene full = parse_scene(export_x3d(w, full_options));
  const ParsedScene reduced = parse_scene(export_x3d(w, ExportOptions{}));
  std::size_t full_keys = 0, reduced_keys = 0;
  for (const auto& [name, in] : reduced.interpolators) {
    SCOPED_TRACE(name);
    ASSERT_TRUE(full.interpolators.count(name));
    const Interpolator& f = full.interpolators.at(name);
    full_keys += f.key.size();
    reduced_keys += in.key.size();
    // Keys ascending in [0, 1], first 0 and last 1; one value per key.
    ASSERT_GE(in.key.size(), 2u);
    EXPECT_EQ(in.key.front(), 0.0);
    EXPECT_EQ(in.key.back(), 1.0);  // the TimeSensor's cycle is the motion's duration
    EXPECT_TRUE(std::is_sorted(in.key.begin(), in.key.end()));
    EXPECT_TRUE(std::adjacent_find(in.key.begin(), in.key.end()) == in.key.end()) << "repeated key";
    ASSERT_EQ(in.value.size(), in.key.size() * static_cast<std::size_t>(in.width));
    if (in.width == 4) {
      // Consecutive rotations less than pi apart, so shortest-arc slerp turns the way the joint does.
      for (std::size_t i = 0; i + 1 < in.key.size(); ++i) {
        const Quat a =
            from_axis_angle(in.value[4 * i], in.value[4 * i + 1], in.value[4 * i + 2], in.value[4 * i + 3]);
        const Quat b = from_axis_angle(in.value[4 * i + 4], in.value[4 * i + 5], in.value[4 * i + 6],
                                       in.value[4 * i + 7]);
        EXPECT_LT(std::abs(in.value[4 * i + 7] - in.value[4 * i + 3]), pi);
        EXPECT_LT(angle_between(a, b), pi);
      }
      // Within 0.25 degrees of the full timeline at every frame.
      double worst = 0;
      for (double key : f.key) {
        const auto qa = value_at(in, key), qb = value_at(f, key);
        worst = std::max(worst, angle_between({qa[0], qa[1], qa[2], qa[3]}, {qb[0], qb[1], qb[2], qb[3]}));
      }
      EXPECT_LE(worst * 180 / pi, 0.25 + 1e-4);
    }
  }
  // 0.25 degrees is tight for joints sampled at 30 fps (a knee's linear-interpolation error reaches it in
  // about one frame at mid-swing), so only the slower stretches lose keys; the benchmark reports the figures.
  EXPECT_LT(reduced_keys * 10, full_keys * 9) << "key reduction should drop at least a tenth of the keys";
}

INSTANTIATE_TEST_SUITE_P(Walks, RoundTrip, ::testing::Values("flat", "stairs_up", "stairs_down"));

// The sign conventions, one joint at a time, on a hand-made frame: each engine angle alone moves the foot the
// way body.hpp says (hip flexion: the foot goes forward; knee flexion: the foot goes back and up;
// dorsiflexion: the toe goes up).
TEST(RoundTripSigns, EachJointTurnsTheWayTheEngineSays) {
  const Body body;
  const std::vector<TerrainFeature> features{TerrainFeature::flat(4)};
  const Terrain terrain = Terrain::from_features(features).value();
  Motion motion;
  motion.body = body;
  motion.duration = 3;
  auto frame = [&](double t, double hip, double knee, double ankle) {
    Frame f;
    f.time = t;
    f.pelvis = {1.0, body.leg_length() + body.geometry.ankle_height};
    f.left = {hip, knee, ankle};
    f.right = {0, 0, 0};
    return f;
  };
  motion.frames = {frame(0, 0, 0, 0), frame(1, 0.4, 0, 0), frame(2, 0, 0.6, 0), frame(3, 0, 0, 0.3)};
  ExportOptions options;
  options.reduce_keys = false;
  std::ostringstream out;
  ASSERT_TRUE(write_scene(out, terrain, motion, Format::x3d, options).ok());
  const ParsedScene s = parse_scene(out.str());
  testing::Walk w{"signs", terrain, motion};
  EXPECT_LE(worst_foot_error(w, s, "ankle"), 5e-5);
  const auto rest = site_positions(s, 0.0, nullptr), hip = site_positions(s, 1.0 / 3, nullptr),
             knee = site_positions(s, 2.0 / 3, nullptr), ankle = site_positions(s, 1.0, nullptr);
  const std::string toe = "l_tarsal_distal_phalanx_2_tip";
  EXPECT_GT(hip.at(toe).z, rest.at(toe).z + 0.1);  // hip flexion: forward (+Z)
  const std::string heel = "l_calcaneus_posterior_pt";
  EXPECT_LT(knee.at(heel).z, rest.at(heel).z - 0.1);   // knee flexion: the foot goes back
  EXPECT_GT(knee.at(heel).y, rest.at(heel).y + 0.05);  // and up
  EXPECT_GT(ankle.at(toe).y, rest.at(toe).y + 0.04);   // dorsiflexion: toe up
  EXPECT_LT(ankle.at(heel).y, rest.at(heel).y);        // and heel down
  EXPECT_GT(rest.at(toe).x, 0);                        // left foot on +X
}

}  // namespace
}  // namespace stride::x3d
