// Scenes of walks along a path (build_scene of a PathTerrain): the terrain drawn on the strip at the laid
// terrain's heights, the landing covering the corner, the humanoid posed by pose_on_path, the following camera
// beside the walker on its right round the corner, turning smoothly; the shipped path worlds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "stride/plane_walk.hpp"
#include "stride/planner.hpp"
#include "stride/world/world.hpp"
#include "stride/x3d/export.hpp"
#include "world_walks.hpp"

namespace stride::x3d {
namespace {

using testing::walk_shipped_world;
using testing::WorldWalk;

glm::dvec2 plane_of(glm::dvec3 scene) { return {scene.z, scene.x}; }  // scene (x, y, z) -> ground (x, y)

class PathScene : public ::testing::TestWithParam<std::string> {};

// Every terrain prism's top, face by face: its middle lies on the strip and at the laid terrain's height there,
// so the boxes are turned with the path and the corner's landing is where the path turns.
TEST_P(PathScene, TheTerrainsTopsLieOnTheStripAtItsHeights) {
  const WorldWalk p = walk_shipped_world(GetParam());
  const PathTerrain& laid = *p.loaded.path_terrain();
  const auto scene = build_scene(laid, p.motion, SceneOptions{});
  ASSERT_TRUE(scene) << scene.error().message;
  int tops = 0;
  for (const Shape& shape : scene->terrain) {
    if (shape.kind != Shape::Kind::faces) continue;
    // strip_prism's first face of each station pair is the top: points 4i, 4i+1, 4i+5, 4i+4.
    for (std::size_t i = 0; i + 7 < shape.points.size(); i += 4) {
      const glm::dvec3 middle =
          0.25 * (shape.points[i] + shape.points[i + 1] + shape.points[i + 4] + shape.points[i + 5]);
      const std::optional<double> height = laid.height_at(plane_of(middle));
      ASSERT_TRUE(height.has_value()) << "a top off the strip at " << middle.z << ", " << middle.x;
      EXPECT_NEAR(middle.y, *height, 1e-6) << "at " << middle.z << ", " << middle.x;
      ++tops;
    }
  }
  EXPECT_GT(tops, 10);
  // The strip is covered: points beside the path (within 90 % of its half width), every 10 cm along it, lie
  // under some prism top (the landing covers the corner, inside and outside).
  const GroundPath& path = laid.path();
  for (double s = 0; s <= path.length(); s += 0.1) {
    for (double side : {-0.9, 0.0, 0.9}) {
      const PathPoint at = path.at(s);
      const glm::dvec2 q =
          at.position + side * laid.half_width() * glm::dvec2{-std::sin(at.heading), std::cos(at.heading)};
      bool covered = false;
      for (const Shape& shape : scene->terrain) {
        if (shape.kind != Shape::Kind::faces) continue;
        for (std::size_t i = 0; i + 7 < shape.points.size() && !covered; i += 4) {
          // The top quad (convex): q inside when on the same side of all four edges.
          const glm::dvec2 c[4] = {plane_of(shape.points[i]), plane_of(shape.points[i + 1]),
                                   plane_of(shape.points[i + 5]), plane_of(shape.points[i + 4])};
          int sign = 0;
          bool inside = true;
          for (int e = 0; e < 4 && inside; ++e) {
            const glm::dvec2 a = c[e], b = c[(e + 1) % 4];
            const double cross = (b.x - a.x) * (q.y - a.y) - (b.y - a.y) * (q.x - a.x);
            const int now = cross > 1e-12 ? 1 : cross < -1e-12 ? -1 : 0;
            if (now != 0 && sign != 0 && now != sign) inside = false;
            if (now != 0) sign = now;
          }
          covered = inside;
        }
        if (covered) break;
      }
      EXPECT_TRUE(covered) << "nothing drawn at s " << s << ", " << side << " half widths";
    }
  }
}

// The root carries the pose_on_path pelvis and the sacroiliac its rotation (the path's heading in it).
TEST_P(PathScene, TheHumanoidCarriesThePoseOnThePath) {
  const WorldWalk p = walk_shipped_world(GetParam());
  const GroundPath& path = p.loaded.path_terrain()->path();
  SceneOptions options;
  options.reduce_keys = false;
  const auto scene = build_scene(*p.loaded.path_terrain(), p.motion, options);
  ASSERT_TRUE(scene) << scene.error().message;
  const Timelines& t = scene->timelines;
  for (std::size_t k = 0; k < p.motion.frames.size(); k += 7) {
    const SkeletonPose pose = pose_on_path(p.motion.body, p.motion, k, path);
    const double fraction = p.motion.frames[k].time / p.motion.duration;
    const glm::dvec3 root = evaluate(t.root, fraction);
    EXPECT_LT(glm::length(root + glm::dvec3{0, scene->humanoid.hip_height, 0} - to_scene(pose.pelvis)), 1e-6);
    const auto sacroiliac = std::find_if(t.rotations.begin(), t.rotations.end(), [](const RotationTrack& r) {
      return r.joint == JointId::sacroiliac;
    });
    ASSERT_NE(sacroiliac, t.rotations.end());
    EXPECT_LT(angle_between(evaluate(*sacroiliac, fraction), to_scene(pose.pelvis_rotation)), 1e-6);
  }
}

// The following camera: beside the walker on its right at the follow distance, level with the figure's
// middle, looking at it (its orientation's view direction points at the centre), and turning smoothly.
TEST_P(PathScene, TheFollowingCameraGoesRoundTheCornerBesideTheWalker) {
  const WorldWalk p = walk_shipped_world(GetParam());
  const GroundPath& path = p.loaded.path_terrain()->path();
  const auto scene = build_scene(*p.loaded.path_terrain(), p.motion, SceneOptions{});
  ASSERT_TRUE(scene) << scene.error().message;
  const PositionTrack& camera = scene->follow_position;
  const RotationTrack& turn = scene->follow_orientation;
  ASSERT_EQ(turn.key, camera.key);
  ASSERT_GE(camera.key.size(), 10u);
  const double stature = scene->humanoid.hip_height / 0.53;
  const double distance = stature / std::tan(scene->viewpoints[0].field_of_view / 2);
  double largest_turn_step = 0;
  for (std::size_t i = 0; i < camera.key.size(); ++i) {
    const glm::dvec3 centre = scene->follow_centre.value[i];
    EXPECT_NEAR(glm::length(camera.value[i] - centre), distance, 1e-9);
    // On the walker's right: the centre is on the path, the camera to the right of its heading there.
    const PathProjection on = path.project(plane_of(centre));
    EXPECT_LT(on.distance, 1e-6);
    const PathProjection camera_on = path.project(plane_of(camera.value[i]));
    EXPECT_LT(camera_on.offset, 0) << "the camera is not on the walker's right";
    // Looks at the centre: a viewpoint looks along its -Z turned by its orientation.
    const glm::dvec3 view = turn.value[i] * glm::dvec3{0, 0, -1};
    EXPECT_GT(glm::dot(view, glm::normalize(centre - camera.value[i])), 0.9999);
    if (i > 0)
      largest_turn_step = std::max(largest_turn_step, angle_between(turn.value[i - 1], turn.value[i]));
  }
  // Four keys a second: at most about a tenth of a right angle between keys (the path turns 90 degrees in 2.5 s
  // of walking at the fastest, about 9 degrees a key; low-passed, less).
  EXPECT_LT(largest_turn_step, 10 * std::numbers::pi / 180);
}

INSTANTIATE_TEST_SUITE_P(Worlds, PathScene, ::testing::Values("corner", "l-staircase", "u-staircase"),
                         [](const auto& param_info) {
                           std::string name = param_info.param;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

}  // namespace
}  // namespace stride::x3d
