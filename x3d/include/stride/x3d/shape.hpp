#pragma once
// Shape: one piece of visible geometry inside its own Transform, scene frame (X3D, Y up, m). The humanoid's
// segments, the terrain, the ground, the footstep markers and the pelvis path are all made of these, and the
// scene tree (scene_tree.hpp) turns each into Transform > Shape > Appearance > Material + geometry.
//
//   box        `size` edge lengths, centred on `translation`
//   cylinder   `radius`, `height`, standing along y before `axis` / `angle` turn it
//   sphere     `radius`
//   faces      an IndexedFaceSet: `points` with `index` (counter-clockwise seen from outside, -1 ends a face),
//              two-sided unless `solid`; `normals` and `colours` one per point, or none (the browser makes
//              the normals; `colour` colours every face)
//   lines      polylines through `points`, unlit (its colour is emissive): `index` as for faces, or empty for
//              one polyline through every point
#include <glm/vec3.hpp>
#include <vector>

namespace stride::x3d {

struct Shape {
  enum class Kind { box, cylinder, sphere, faces, lines, elevation_grid };
  Kind kind = Kind::box;
  glm::dvec3 translation{0};  // m
  glm::dvec3 axis{1, 0, 0};
  double angle = 0;  // rad, about `axis`
  glm::dvec3 size{1};
  double radius = 0.5, height = 1;  // m
  std::vector<glm::dvec3> points;   // m
  std::vector<int> index;
  std::vector<glm::dvec3> normals;  // faces: one per point, or empty
  std::vector<glm::dvec3> colours;  // faces: one per point (then `colour` is not used), or empty
  bool solid = false;               // faces: drawn from outside only (closed surfaces)
  glm::dvec3 colour{0.8};           // diffuse (emissive for lines), 0..1
  double transparency = 0;
  // elevation_grid: an ElevationGrid in the scene frame at `translation`: grid.x_count points x_spacing
  // apart along scene X, grid.z_count z_spacing apart along scene Z, heights (scene Y) X fastest.
  struct Grid {
    std::size_t x_count = 0, z_count = 0;
    double x_spacing = 1, z_spacing = 1;  // m
    std::vector<double> heights;          // m
  } grid;
};

// An axis-aligned box from corner `low` to corner `high`.
Shape box_between(glm::dvec3 low, glm::dvec3 high, glm::dvec3 colour);
Shape sphere_at(glm::dvec3 centre, double radius, glm::dvec3 colour);
// A cylinder whose axis runs from `a` to `b` (a != b).
Shape cylinder_between(glm::dvec3 a, glm::dvec3 b, double radius, glm::dvec3 colour);

}  // namespace stride::x3d
