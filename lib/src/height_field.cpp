#include "stride/height_field.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>
#include <optional>
#include <string>

#include "message_number.hpp"

namespace stride {

namespace {

std::string number(double v) { return message_number(v); }

Error grid_error(const std::string& field, std::string message) {
  return Error::invalid_argument("height field: " + field, std::move(message));
}

bool finite_in_range(double v) { return std::isfinite(v) && std::abs(v) <= max_terrain_extent; }

std::optional<Error> size_problem(const HeightGrid& g) {
  if (g.x_count < 2)
    return grid_error("xCount", "must be at least 2 (got " + std::to_string(g.x_count) + ")");
  if (g.y_count < 2)
    return grid_error("yCount", "must be at least 2 (got " + std::to_string(g.y_count) + ")");
  // Checked by division, so a hostile count cannot overflow the product.
  if (g.x_count > max_height_field_points / g.y_count)
    return grid_error("xCount", std::to_string(g.x_count) + " by " + std::to_string(g.y_count) +
                                    " points is more than the " + std::to_string(max_height_field_points) +
                                    " allowed");
  if (g.heights.size() != g.x_count * g.y_count)
    return grid_error("heights", "has " + std::to_string(g.heights.size()) + " heights where " +
                                     std::to_string(g.x_count) + " by " + std::to_string(g.y_count) +
                                     " points need " + std::to_string(g.x_count * g.y_count));
  return std::nullopt;
}

std::optional<Error> placement_problem(const HeightGrid& g) {
  for (auto [name, spacing] : {std::pair{"xSpacing", g.x_spacing}, std::pair{"ySpacing", g.y_spacing}})
    if (!std::isfinite(spacing) || spacing <= 0 || spacing > max_grid_spacing)
      return grid_error(name, "must be above 0 and at most " + number(max_grid_spacing) + " m (got " +
                                  number(spacing) + ")");
  if (!finite_in_range(g.origin.x) || !finite_in_range(g.origin.y))
    return grid_error("origin", "must be finite and within " + number(max_terrain_extent) + " m");
  const double far_x = g.origin.x + g.x_spacing * double(g.x_count - 1);
  const double far_y = g.origin.y + g.y_spacing * double(g.y_count - 1);
  if (!finite_in_range(far_x) || !finite_in_range(far_y))
    return grid_error("origin", "the grid reaches beyond " + number(max_terrain_extent) + " m");
  for (std::size_t k = 0; k < g.heights.size(); ++k)
    if (!finite_in_range(g.heights[k]))
      return grid_error("heights", "height " + std::to_string(k + 1) + " (" + number(g.heights[k]) +
                                       ") is not a finite number within " + number(max_terrain_extent) +
                                       " m");
  return std::nullopt;
}

// Where p falls on the grid: the cell (i, j) and the fractions (fu, fv) across it, p clamped to the grid.
struct CellPoint {
  std::size_t i = 0, j = 0;
  double fu = 0, fv = 0;
  bool upper() const { return fv > fu; }  // in the triangle (0,0) (0,1) (1,1) rather than (0,0) (1,0) (1,1)
};

CellPoint cell_point(const HeightGrid& g, glm::dvec2 p) {
  const double u = std::clamp((p.x - g.origin.x) / g.x_spacing, 0.0, double(g.x_count - 1));
  const double v = std::clamp((p.y - g.origin.y) / g.y_spacing, 0.0, double(g.y_count - 1));
  const auto i = std::min(std::size_t(u), g.x_count - 2), j = std::min(std::size_t(v), g.y_count - 2);
  return {i, j, u - double(i), v - double(j)};
}

// The height slope (dz/dx, dz/dy) of one triangle of cell (i, j).
glm::dvec2 triangle_gradient(const HeightGrid& g, std::size_t i, std::size_t j, bool upper) {
  auto h = [&](std::size_t di, std::size_t dj) { return g.heights[(i + di) + (j + dj) * g.x_count]; };
  if (upper) return {(h(1, 1) - h(0, 1)) / g.x_spacing, (h(0, 1) - h(0, 0)) / g.y_spacing};
  return {(h(1, 0) - h(0, 0)) / g.x_spacing, (h(1, 1) - h(1, 0)) / g.y_spacing};
}

double steepest(const HeightGrid& g) {
  double steepest_gradient = 0;
  for (std::size_t j = 0; j + 1 < g.y_count; ++j)
    for (std::size_t i = 0; i + 1 < g.x_count; ++i)
      for (bool upper : {false, true})
        steepest_gradient = std::max(steepest_gradient, glm::length(triangle_gradient(g, i, j, upper)));
  return std::atan(steepest_gradient);
}

// The parameters t in (0, 1) where a + t (b - a) crosses the integer lines of one cell coordinate that goes
// from c0 to c1, added to ts.
void add_crossings(double c0, double c1, std::vector<double>& ts) {
  if (c0 == c1) return;
  const double lo = std::min(c0, c1), hi = std::max(c0, c1);
  for (double k = std::floor(lo) + 1; k < hi; ++k) ts.push_back((k - c0) / (c1 - c0));
}

}  // namespace

Result<HeightField> HeightField::from_grid(HeightGrid grid) {
  if (auto problem = size_problem(grid)) return *problem;
  if (auto problem = placement_problem(grid)) return *problem;
  if (const double slope = steepest(grid); slope > max_standing_slope)
    return grid_error("heights", "has a slope of " + number(slope * 180 / std::numbers::pi) +
                                     " degrees; no foot stands on more than " +
                                     number(max_standing_slope * 180 / std::numbers::pi));
  return HeightField(std::move(grid));
}

glm::dvec2 HeightField::max_corner() const {
  return grid_.origin +
         glm::dvec2{grid_.x_spacing * double(grid_.x_count - 1), grid_.y_spacing * double(grid_.y_count - 1)};
}

bool HeightField::contains(glm::dvec2 p) const {
  const glm::dvec2 lo = min_corner(), hi = max_corner();
  return p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y;
}

double HeightField::height_at(glm::dvec2 p) const {
  if (!std::isfinite(p.x) || !std::isfinite(p.y)) return std::nan("");
  const CellPoint c = cell_point(grid_, p);
  const glm::dvec2 slope = triangle_gradient(grid_, c.i, c.j, c.upper());
  return at_point(c.i, c.j) + slope.x * c.fu * grid_.x_spacing + slope.y * c.fv * grid_.y_spacing;
}

glm::dvec3 HeightField::normal_at(glm::dvec2 p) const {
  const CellPoint c = cell_point(grid_, p);
  const glm::dvec2 slope = triangle_gradient(grid_, c.i, c.j, c.upper());
  return glm::normalize(glm::dvec3{-slope.x, -slope.y, 1.0});
}

double HeightField::steepest_slope() const { return steepest(grid_); }

Result<Terrain> HeightField::section(glm::dvec2 a, glm::dvec2 b) const {
  if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(b.x) || !std::isfinite(b.y))
    return Error::invalid_argument("height field section", "an end is not a finite point");
  if (a == b) return Error::invalid_argument("height field section", "the ends are the same point");
  if (!contains(a) || !contains(b))
    return Error::invalid_argument("height field section", "the line leaves the height field");
  // Cell coordinates of the ends; the diagonals are the lines where u - v is a whole number.
  const double ua = (a.x - grid_.origin.x) / grid_.x_spacing, va = (a.y - grid_.origin.y) / grid_.y_spacing;
  const double ub = (b.x - grid_.origin.x) / grid_.x_spacing, vb = (b.y - grid_.origin.y) / grid_.y_spacing;
  std::vector<double> ts{0.0, 1.0};
  add_crossings(ua, ub, ts);
  add_crossings(va, vb, ts);
  add_crossings(ua - va, ub - vb, ts);
  std::sort(ts.begin(), ts.end());
  ts.erase(std::unique(ts.begin(), ts.end()), ts.end());
  const double length = glm::distance(a, b);
  std::vector<glm::dvec2> points;
  points.reserve(ts.size());
  for (double t : ts) points.push_back({t * length, height_at(a + t * (b - a))});
  return Terrain::from_points(points);
}

}  // namespace stride
