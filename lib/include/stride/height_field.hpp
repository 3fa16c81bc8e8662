#pragma once
// A terrain given as a grid of heights over the ground plane (the shape of X3D's ElevationGrid: a count and a
// spacing in each direction and one height a grid point), engine frame: x forward, y to the left, z up, metres.
//
// Between the grid points the surface is made of triangles: each cell is split along its diagonal from
// (i, j) to (i + 1, j + 1), so the height is exact and piecewise linear everywhere, and the height profile
// under any straight line is a chain of straight pieces. That profile is what a step, synthesised in the
// vertical plane of its own direction, walks on (`section`).

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <vector>

#include "stride/result.hpp"
#include "stride/terrain.hpp"

namespace stride {

// Limits that keep a hostile file bounded: the cell count is checked before anything is allocated.
inline constexpr std::size_t max_height_field_points = 4'000'000;
inline constexpr double max_grid_spacing = 100.0;  // m
// No shoe holds on ground steeper than this (a friction coefficient of about 0.7 on dry ground), whatever the
// body's ankles allow: a grid with a steeper triangle is refused.
inline constexpr double max_standing_slope = 0.6108652381980153;  // rad, 35 degrees

struct HeightGrid {
  glm::dvec2 origin{0.0};       // ground position of grid point (0, 0), m
  double x_spacing = 1.0;       // m between grid points along x, > 0
  double y_spacing = 1.0;       // m between grid points along y, > 0
  std::size_t x_count = 0;      // grid points along x, >= 2
  std::size_t y_count = 0;      // grid points along y, >= 2
  std::vector<double> heights;  // x_count * y_count heights, m; grid point (i, j) is heights[i + j * x_count]
};

class HeightField {
 public:
  // Checks and keeps the grid. Fails with ErrorKind::invalid_argument, naming the field, on a count below 2,
  // more than max_height_field_points points, a heights list whose length is not x_count * y_count, a spacing
  // that is not finite, not above 0 or over max_grid_spacing, an origin or height that is not finite or beyond
  // max_terrain_extent (naming the height, 1-based), a grid that reaches beyond max_terrain_extent, or a
  // triangle steeper than max_standing_slope.
  static Result<HeightField> from_grid(HeightGrid grid);

  const HeightGrid& grid() const { return grid_; }
  glm::dvec2 min_corner() const { return grid_.origin; }
  glm::dvec2 max_corner() const;
  bool contains(glm::dvec2 p) const;  // on the grid, edges included

  // The surface height at p, m; outside the grid that of the nearest edge point; NaN when p is not finite.
  double height_at(glm::dvec2 p) const;
  // The upward unit normal of the triangle under p (outside the grid: of the nearest edge point's triangle).
  glm::dvec3 normal_at(glm::dvec2 p) const;
  // The steepest triangle's slope, rad.
  double steepest_slope() const;

  // The height profile under the straight line from a to b as a Terrain whose x is the distance from a
  // (0 at a, |b - a| at b). Exact: it has a point wherever the line crosses a grid line or a diagonal. Fails
  // with ErrorKind::invalid_argument when a or b is not finite, they are the same point, or the line leaves
  // the grid.
  Result<Terrain> section(glm::dvec2 a, glm::dvec2 b) const;

 private:
  explicit HeightField(HeightGrid grid) : grid_(std::move(grid)) {}
  double at_point(std::size_t i, std::size_t j) const { return grid_.heights[i + j * grid_.x_count]; }
  HeightGrid grid_;
};

}  // namespace stride
