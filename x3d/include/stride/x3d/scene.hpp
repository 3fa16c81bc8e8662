#pragma once
// Scene: everything a writer puts in a file, as plain data — the humanoid, its timelines, the terrain
// geometry, ground, light, viewpoints, and the optional footstep markers and pelvis path. build_scene() makes
// it from a walk; the writers (writers.hpp) only format it.
//
// Scene frame (X3D, Y up, m): engine x -> scene z, engine z -> scene y, same origin; the walk runs along +Z
// at x = 0, the humanoid's left toward +X.
//
// Terrain geometry: each solid level segment of the profile is a box ExportOptions::terrain_width across
// (default 1.2 m: x from -0.6 to 0.6), from the scene's base up to its height, so risers and block sides are
// vertical faces where two boxes meet; each solid sloped segment is the same prism with a sloped top (an
// IndexedFaceSet); gaps get nothing (left open) and vertical jumps need nothing. The base is 0.1 m below the
// lowest point of the profile (gap floors included), and the ground is a wide thin slab just under the base,
// reaching at least 4 m past the terrain's sides. Neighbouring segments alternate two stone greys so treads
// read apart. Viewpoints: "side" looks from the walker's right (-X) toward +X, so the walk runs left to right
// across the picture as in the paper's figures, far enough back to hold the whole walk; "three_quarter" looks
// from ahead-left and above at the middle of the walk.

#include <glm/vec3.hpp>
#include <optional>
#include <string>
#include <vector>

#include "stride/motion.hpp"
#include "stride/result.hpp"
#include "stride/terrain.hpp"
#include "stride/x3d/export.hpp"
#include "stride/x3d/humanoid.hpp"
#include "stride/x3d/timeline.hpp"

namespace stride::x3d {

// One Shape inside a Transform, scene frame (m). box/cylinder/sphere as in Primitive; faces: `points` with
// `index` (counter-clockwise seen from outside, -1 ends a face); lines: one polyline through `points`, unlit.
struct SceneShape {
  enum class Kind { box, cylinder, sphere, faces, lines };
  Kind kind = Kind::box;
  glm::dvec3 translation{0};
  glm::dvec3 axis{1, 0, 0};
  double angle = 0;  // rad
  glm::dvec3 size{1};
  double radius = 0.5, height = 1;
  std::vector<glm::dvec3> points;
  std::vector<int> index;
  glm::dvec3 colour{0.8};
  double transparency = 0;
};

struct ViewpointModel {
  std::string name;         // DEF
  std::string description;  // shown by browsers
  glm::dvec3 position{0};
  glm::dvec3 axis{0, 1, 0};
  double angle = 0;                 // orientation, rad about axis
  double field_of_view = 0.785398;  // rad
};

struct Scene {
  std::string title;
  HumanoidModel humanoid;
  Timelines timelines;  // reduced or not, as the options said
  bool loop = true;
  std::vector<SceneShape> terrain;  // terrain pieces, then the ground
  std::vector<SceneShape> markers;  // footstep markers (empty unless asked for)
  std::optional<SceneShape> pelvis_path;
  std::vector<ViewpointModel> viewpoints;      // the first is bound first
  glm::dvec3 light_direction{0.5, -1.0, 0.6};  // lights the tops, the risers (facing -Z) and the -X sides
  glm::dvec3 sky_colour{0.78, 0.86, 0.95};
};

// Builds the scene. Fails (invalid_argument) on invalid options, an invalid body, or a motion without frames
// or with a non-positive duration.
Result<Scene> build_scene(const Terrain& terrain, const Motion& motion, const ExportOptions& options);

// The axis-angle orientation of a camera at `position` looking at `target` with +Y up.
ViewpointModel look_at(std::string name, std::string description, glm::dvec3 position, glm::dvec3 target);

}  // namespace stride::x3d
