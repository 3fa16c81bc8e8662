// Scenes of walks across a height field (build_scene of a PathTerrain over a field): the field drawn as an
// ElevationGrid whose every grid point, taken back from the scene frame (X3D y up) to the engine's (z up), has
// the field's height there; the path's strip drawn on the field, above it; the written X3D and VRML carrying the
// ElevationGrid with the field's dimensions turned to the scene's axes. On the shipped field worlds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <sstream>

#include "stride/planner.hpp"
#include "stride/world/world.hpp"
#include "stride/x3d/export.hpp"
#include "stride/x3d/scene_tree.hpp"
#include "world_walks.hpp"

namespace stride::x3d {
namespace {

using testing::walk_shipped_world;
using testing::WorldWalk;

glm::dvec2 plane_of(glm::dvec3 scene) { return {scene.z, scene.x}; }  // scene (x, y, z) -> ground (x, y)

class FieldScene : public ::testing::TestWithParam<std::string> {};

bool on_border(glm::dvec2 p, const HeightField& field) {
  const glm::dvec2 low = field.min_corner(), high = field.max_corner();
  constexpr double e = 1e-9;
  return std::abs(p.x - low.x) < e || std::abs(p.x - high.x) < e || std::abs(p.y - low.y) < e ||
         std::abs(p.y - high.y) < e;
}

bool all_on_border(const Shape& s, const HeightField& field) {
  return std::all_of(s.points.begin(), s.points.end(),
                     [&](const glm::dvec3& q) { return on_border(plane_of(q), field); });
}

// The field's sides close it down to the ground: every border grid point stands on a wall that reaches from
// the field's height there down below the field's lowest point, so no side camera sees under the field.
TEST_P(FieldScene, TheFieldsSidesReachFromItsBorderDownBelowItsLowestPoint) {
  const WorldWalk p = walk_shipped_world(GetParam());
  const HeightField& field = *p.loaded.path_terrain()->field();
  const HeightGrid& g = field.grid();
  const auto scene = build_scene(*p.loaded.path_terrain(), p.motion, SceneOptions{});
  ASSERT_TRUE(scene) << scene.error().message;
  const auto sides = std::find_if(scene->terrain.begin(), scene->terrain.end(), [&](const Shape& s) {
    return s.kind == Shape::Kind::faces && all_on_border(s, field);
  });
  ASSERT_NE(sides, scene->terrain.end()) << "no wall round the field";
  const double lowest = *std::min_element(g.heights.begin(), g.heights.end());
  std::size_t border_points = 0;
  for (std::size_t i = 0; i < g.x_count; ++i)
    for (std::size_t j = 0; j < g.y_count; ++j) {
      if (i != 0 && j != 0 && i + 1 != g.x_count && j + 1 != g.y_count) continue;
      ++border_points;
      const glm::dvec2 at = g.origin + glm::dvec2{g.x_spacing * double(i), g.y_spacing * double(j)};
      bool top = false, bottom = false;
      for (const glm::dvec3& q : sides->points) {
        if (glm::length(plane_of(q) - at) > 1e-9) continue;
        top = top || std::abs(q.y - g.heights[i + j * g.x_count]) < 1e-9;
        bottom = bottom || q.y < lowest;
      }
      EXPECT_TRUE(top && bottom) << "border point " << i << ", " << j;
    }
  EXPECT_EQ(sides->points.size(), 2 * border_points);
  // Every wall face joins two neighbouring border points, top and bottom.
  EXPECT_EQ(sides->index.size(), 5 * border_points);
}

TEST_P(FieldScene, TheElevationGridIsTheFieldInTheSceneFrame) {
  const WorldWalk p = walk_shipped_world(GetParam());
  const PathTerrain& laid = *p.loaded.path_terrain();
  ASSERT_NE(laid.field(), nullptr);
  const HeightField& field = *laid.field();
  const auto scene = build_scene(laid, p.motion, SceneOptions{});
  ASSERT_TRUE(scene) << scene.error().message;
  const auto grid = std::find_if(scene->terrain.begin(), scene->terrain.end(),
                                 [](const Shape& s) { return s.kind == Shape::Kind::elevation_grid; });
  ASSERT_NE(grid, scene->terrain.end());
  const Shape::Grid& g = grid->grid;
  ASSERT_EQ(g.x_count * g.z_count, g.heights.size());
  EXPECT_EQ(g.x_count, field.grid().y_count);  // scene X is the engine's y
  EXPECT_EQ(g.z_count, field.grid().x_count);
  for (std::size_t j = 0; j < g.z_count; ++j)
    for (std::size_t i = 0; i < g.x_count; ++i) {
      // ElevationGrid point (i, j) is at (i xSpacing, height, j zSpacing) from the Transform's translation.
      const glm::dvec3 at =
          grid->translation + glm::dvec3{double(i) * g.x_spacing, 0, double(j) * g.z_spacing};
      ASSERT_NEAR(g.heights[i + j * g.x_count], field.height_at(plane_of(at)), 1e-9) << i << ", " << j;
    }
  // The strip lies above the field, by 1 cm at its stations, and on the path's strip.
  int trail_points = 0;
  for (const Shape& s : scene->terrain) {
    if (s.kind != Shape::Kind::faces || all_on_border(s, field)) continue;
    for (const glm::dvec3& q : s.points) {
      const glm::dvec2 ground = plane_of(q);
      EXPECT_NEAR(q.y - field.height_at(ground), 0.01, 1e-9);
      EXPECT_LE(laid.path().project(ground).distance, laid.half_width() + 1e-9);
      ++trail_points;
    }
  }
  EXPECT_GT(trail_points, 100);
}

TEST_P(FieldScene, TheFilesCarryTheElevationGrid) {
  const WorldWalk p = walk_shipped_world(GetParam());
  const PathTerrain& laid = *p.loaded.path_terrain();
  const HeightGrid& g = laid.field()->grid();
  for (Format format : {Format::x3d, Format::vrml}) {
    std::ostringstream out;
    ASSERT_TRUE(write_scene(out, laid, p.motion, format, ExportOptions{}));
    const std::string text = out.str();
    const std::string x = std::to_string(g.y_count), z = std::to_string(g.x_count);
    const std::string dims = format == Format::x3d ? "xDimension=\"" + x + "\" zDimension=\"" + z + "\""
                                                   : "xDimension " + x + " zDimension " + z;
    EXPECT_NE(text.find("ElevationGrid"), std::string::npos);
    EXPECT_NE(text.find(dims), std::string::npos) << dims;
  }
}

// X3DOM's core build has no ElevationGrid (it draws nothing where one stands), so its page carries the field
// as an IndexedFaceSet: the grid's points, and each cell as two triangles split along the field's own
// diagonal, wound counter-clockwise seen from above (normals up, the side the key light falls on).
TEST_P(FieldScene, TheX3domPageDrawsTheFieldAsTheFieldsOwnTriangles) {
  const WorldWalk p = walk_shipped_world(GetParam());
  const PathTerrain& laid = *p.loaded.path_terrain();
  const HeightField& field = *laid.field();
  const auto scene = build_scene(laid, p.motion, SceneOptions{});
  ASSERT_TRUE(scene) << scene.error().message;
  const tree::Document page = tree::for_x3dom(tree::build_document(*scene));
  const tree::Node* faces = nullptr;
  glm::dvec3 origin{0};
  for (const tree::Node& top : page.nodes) {
    tree::visit(top, [&](const tree::Node& n) {
      EXPECT_NE(n.type, "ElevationGrid") << "X3DOM's core draws no ElevationGrid";
      if (n.type != "Transform" || n.field("translation") == nullptr) return;
      const tree::NodeField* children = n.child_field("children");
      if (children == nullptr || children->nodes.size() != 1) return;
      const tree::NodeField* geometry = children->nodes[0].child_field("geometry");
      if (geometry == nullptr || geometry->nodes[0].type != "IndexedFaceSet") return;
      const tree::NodeField* coord = geometry->nodes[0].child_field("coord");
      if (coord == nullptr) return;
      const auto& points = std::get<tree::Vec3s>(coord->nodes[0].field("point")->value).values;
      if (points.size() != field.grid().heights.size()) return;
      faces = &geometry->nodes[0];
      origin = std::get<tree::Vec3>(n.field("translation")->value).value;
    });
  }
  ASSERT_NE(faces, nullptr) << "no face set with a point for every grid point";
  const auto& points =
      std::get<tree::Vec3s>(faces->child_field("coord")->nodes[0].field("point")->value).values;
  for (const glm::dvec3& q : points) ASSERT_NEAR(q.y, field.height_at(plane_of(origin + q)), 1e-9);
  const auto& index = std::get<tree::Int32s>(faces->field("coordIndex")->value).values;
  const HeightGrid& g = field.grid();
  ASSERT_EQ(index.size(), 8 * (g.x_count - 1) * (g.y_count - 1));  // two triangles a cell, each ended by -1
  for (std::size_t k = 0; k < index.size(); k += 4) {
    ASSERT_EQ(index[k + 3], -1);
    const glm::dvec3 a = points.at(index[k]), b = points.at(index[k + 1]), c = points.at(index[k + 2]);
    EXPECT_GT(glm::cross(b - a, c - a).y, 0) << "triangle " << k / 4 << " faces down";
    // A plane through three points of one field triangle has the field's height everywhere inside it.
    const glm::dvec3 centre = (a + b + c) / 3.0;
    EXPECT_NEAR(centre.y, field.height_at(plane_of(origin + centre)), 1e-9) << "triangle " << k / 4;
  }
}

// The footstep markers (--markers) lie on the field, as footprints would: each slab's bottom face (1 mm above
// the sole it marks, reaching 1 cm beyond heel and toe and 6 cm to either side), pitched up the ramps and
// rolled across the slopes with the feet, has its middle 0-4 mm above the field; on hillside, planar under
// each foot, its four corners too. Before, a marker was level at the field's height under its middle, its
// ends about 28 mm above and below hillside's 12 degree ramps (0.13 m times tan 12 degrees). cross-slope's
// tilt twists under the feet (a foot bridges a crease by up to 7.7 mm, FieldWalk.*), where a flat slab cannot lie on the field at
// every corner: measured -1.2 to 10 mm, printed.
TEST_P(FieldScene, EachFootstepMarkerLiesOnTheField) {
  const WorldWalk p = walk_shipped_world(GetParam());
  const PathTerrain& laid = *p.loaded.path_terrain();
  SceneOptions options;
  options.markers = true;
  const auto scene = build_scene(laid, p.motion, options);
  ASSERT_TRUE(scene) << scene.error().message;
  ASSERT_EQ(scene->markers.size(), p.motion.footsteps.size());
  const auto above_field = [&](glm::dvec3 q) { return q.y - laid.field()->height_at(plane_of(q)); };
  double lowest = 1e9, highest = -1e9;
  for (const Shape& m : scene->markers) {
    const glm::dquat turn = glm::angleAxis(m.angle, glm::normalize(m.axis));
    const double middle = above_field(m.translation + turn * glm::dvec3{0, -0.5 * m.size.y, 0});
    EXPECT_GE(middle, 0.0);
    EXPECT_LE(middle, 0.004);
    for (double across : {-0.5, 0.5})
      for (double along : {-0.5, 0.5}) {
        const double corner = above_field(m.translation + turn * (glm::dvec3{across, -0.5, along} * m.size));
        lowest = std::min(lowest, corner);
        highest = std::max(highest, corner);
      }
  }
  std::printf("%s: marker corners %.2f to %.2f mm above the field\n", GetParam().c_str(), lowest * 1000,
              highest * 1000);
  if (GetParam() == "hillside") {
    EXPECT_GE(lowest, 0.0);
    EXPECT_LE(highest, 0.004);
  }
}

INSTANTIATE_TEST_SUITE_P(Worlds, FieldScene, ::testing::Values("cross-slope", "hillside"),
                         [](const auto& param_info) {
                           std::string name = param_info.param;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

}  // namespace
}  // namespace stride::x3d
