// Walks laid onto a path across a height field (plane_walk.hpp, the PathTerrain overloads): each foot stands on
// the field at its own position, beside the path's centre line. Judged through forward kinematics of the laid
// poses on fields that are level along the path but tilted across it (by 5 to 15 degrees either way, and one
// whose tilt twists along the path), in both gaits: no sole point 1 mm into the field, a foot standing flat
// touching the field (its lowest sole point within 0.5 mm of it; on a plane the whole sole, its up axis along
// the field's normal), held sole points not sliding (0.5 mm), bones of the body's lengths, the pelvis near the
// path, the goal reached.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "stride/plane_walk.hpp"
#include "stride/stride.hpp"

namespace stride {
namespace {

using glm::dvec2;
using glm::dvec3;

// A field from (-2, -3), 24 m by 6 m, 0.5 m spacing, height(x, y) at each grid point.
HeightField field_of(const std::function<double(double, double)>& height) {
  HeightGrid grid;
  grid.origin = {-2, -3};
  grid.x_spacing = grid.y_spacing = 0.5;
  grid.x_count = 49;
  grid.y_count = 13;
  for (std::size_t j = 0; j < grid.y_count; ++j)
    for (std::size_t i = 0; i < grid.x_count; ++i)
      grid.heights.push_back(height(grid.origin.x + 0.5 * double(i), grid.origin.y + 0.5 * double(j)));
  return HeightField::from_grid(std::move(grid)).value();
}

struct FieldWalk {
  PathTerrain ground;
  Motion motion;
};

FieldWalk walk_across(const HeightField& field, Gait gait, double y = 0.2) {
  const GroundPath path = GroundPath::from_waypoints(std::vector<dvec2>{{0, y}, {18, y}}, 0).value();
  PathTerrain ground = PathTerrain::over_field(path, field, 0.6).value();
  WalkOptions options;
  options.gait = gait;
  auto motion = walk_route(ground.profile(), Body{}, PlannerSettings{}, Route{0.3, 17.5}, {}, options);
  EXPECT_TRUE(motion.ok()) << (motion.ok() ? "" : motion.error().message);
  return {std::move(ground), std::move(motion).value()};
}

struct FieldMeasures {
  double sink = 0;         // m, a sole point below the field
  double flat_off = 0;     // m, a sole point of a foot standing flat off the field (either way)
  double flat_tilt = 0;    // rad, a flat-standing foot's up axis from the field's normal
  double flat_lowest = 0;  // m, the most a flat-standing foot's lowest sole point (of 25) is above the field
  double slide = 0;        // m, a held sole point moving between two frames
  double bone_error = 0;   // m
  double pelvis_off = 0;   // m, from the path
  double uncorrected = 0;  // m, the most a sole point sinks laid without the field (GroundPath overload)
};

// The sole's up axis (the foot's +z), plane frame.
dvec3 sole_up(const SkeletonPose& pose, Foot foot) {
  const LegRotations& r = pose.leg(foot);
  return pose.pelvis_rotation * r.hip * r.knee * r.ankle * dvec3{0, 0, 1};
}

FieldMeasures measure(const FieldWalk& w) {
  const HeightField& field = *w.ground.field();
  const Body& body = w.motion.body;
  FieldMeasures m;
  SkeletonPoints before{};
  for (std::size_t k = 0; k < w.motion.frames.size(); ++k) {
    const Frame& f = w.motion.frames[k];
    const SkeletonPose pose = pose_on_path(body, w.motion, k, w.ground);
    const SkeletonPoints p = skeleton_points(body, pose);
    const SkeletonPoints bare = skeleton_points(body, pose_on_path(body, w.motion, k, w.ground.path()));
    for (Foot foot : {Foot::left, Foot::right}) {
      const LegPoints3& l = p.leg(foot);
      for (dvec3 q : {l.heel, l.ball, l.toe}) m.sink = std::max(m.sink, field.height_at({q.x, q.y}) - q.z);
      for (dvec3 q : {bare.leg(foot).heel, bare.leg(foot).ball, bare.leg(foot).toe})
        m.uncorrected = std::max(m.uncorrected, field.height_at({q.x, q.y}) - q.z);
      m.bone_error = std::max({m.bone_error, std::abs(glm::distance(l.hip, l.knee) - body.geometry.thigh),
                               std::abs(glm::distance(l.knee, l.ankle) - body.geometry.shank)});
      const Contact c = f.contact(foot);
      if (c == Contact::flat) {
        for (dvec3 q : {l.heel, l.ball, l.toe})
          m.flat_off = std::max(m.flat_off, std::abs(field.height_at({q.x, q.y}) - q.z));
        const dvec3 n = field.normal_at({l.ankle.x, l.ankle.y});
        m.flat_tilt = std::max(m.flat_tilt, std::acos(std::min(1.0, glm::dot(sole_up(pose, foot), n))));
        double lowest = 1e9;
        for (int i = 0; i <= 24; ++i) {
          const dvec3 q = l.heel + (i / 24.0) * (l.toe - l.heel);
          lowest = std::min(lowest, q.z - field.height_at({q.x, q.y}));
        }
        m.flat_lowest = std::max(m.flat_lowest, lowest);
      }
      if (k > 0 && c != Contact::none && w.motion.frames[k - 1].contact(foot) == c) {
        const LegPoints3& b = before.leg(foot);
        std::vector<std::pair<dvec3, dvec3>> held;
        if (c == Contact::flat) held = {{l.heel, b.heel}, {l.ball, b.ball}, {l.toe, b.toe}};
        if (c == Contact::heel) held = {{l.heel, b.heel}};
        if (c == Contact::ball) held = {{l.ball, b.ball}, {l.toe, b.toe}};
        if (c == Contact::toe) held = {{l.toe, b.toe}};
        for (const auto& [now, then] : held) m.slide = std::max(m.slide, glm::distance(now, then));
      }
    }
    m.pelvis_off = std::max(m.pelvis_off, w.ground.path().project({pose.pelvis.x, pose.pelvis.y}).distance);
    before = p;
  }
  return m;
}

// `planar`: the field is one plane under every foot, so a flat foot lies on it. Otherwise a rigid foot across a
// crease (the kink between two triangles) touches the field and bridges the crease: up to `bridged` off it.
void expect_walks_on_the_field(const FieldWalk& w, const char* what, bool planar = true, double bridged = 0) {
  const FieldMeasures m = measure(w);
  EXPECT_LT(m.sink, 0.001) << what;
  EXPECT_LT(m.flat_lowest, 0.0005) << what;
  EXPECT_LT(m.flat_off, planar ? 0.0005 : bridged) << what;
  if (planar) {
    EXPECT_LT(m.flat_tilt, 0.1 * degrees) << what;
  }
  EXPECT_LT(m.slide, 0.0005) << what;
  EXPECT_LT(m.bone_error, 1e-9) << what;
  EXPECT_LT(m.pelvis_off, 0.1) << what;
  ASSERT_FALSE(w.motion.footsteps.empty());
  EXPECT_NEAR(w.motion.footsteps.back().hold.x, 17.5, 0.05) << what;
  std::printf(
      "[ field ] %s: sink %.2f mm (without the field %.1f mm), flat off %.3f mm, tilt %.4f deg, "
      "slide %.3f mm, pelvis off the path %.1f mm\n",
      what, m.sink * 1e3, m.uncorrected * 1e3, m.flat_off * 1e3, m.flat_tilt / degrees, m.slide * 1e3,
      m.pelvis_off * 1e3);
}

TEST(FieldWalk, FeetStandOnAFieldTiltedAcrossThePath) {
  for (double tilt_degrees : {-15.0, -10.0, -5.0, 5.0, 10.0, 15.0}) {
    const double tilt = std::tan(tilt_degrees * degrees);
    const HeightField field = field_of([&](double, double y) { return 0.4 + tilt * y; });
    for (Gait gait : {Gait::human, Gait::paper}) {
      const FieldWalk w = walk_across(field, gait);
      const std::string what = std::to_string(int(tilt_degrees)) + " degrees, " +
                               (gait == Gait::human ? "human" : "paper") + " gait";
      expect_walks_on_the_field(w, what.c_str());
      // Laid without the field, the uphill foot's sole sinks into it (its ankle is 8 cm or more off the
      // path): the check above can fail.
      EXPECT_GT(measure(w).uncorrected, 0.5 * 0.08 * std::abs(tilt)) << what;
    }
  }
}

TEST(FieldWalk, FeetStandOnAFieldWhoseTiltTwistsAlongThePath) {
  // Level along y = 0 (the path, on a grid line), tilted across it by up to 12 degrees, one way and then the
  // other. Its triangles' pitch differs by up to 2.4 degrees across a diagonal (0.5 m cells), which a 24 cm
  // foot bridges by under a centimetre.
  const HeightField field =
      field_of([](double x, double y) { return 0.1 + y * std::tan(12 * degrees) * std::sin(0.4 * x); });
  for (Gait gait : {Gait::human, Gait::paper}) {
    const FieldWalk w = walk_across(field, gait, 0.0);
    expect_walks_on_the_field(w, gait == Gait::human ? "twisting, human" : "twisting, paper", false, 0.01);
  }
}

}  // namespace
}  // namespace stride
