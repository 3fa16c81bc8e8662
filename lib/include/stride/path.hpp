#pragma once
// A walk's path in the ground plane, seen from above: x forward and y to the left (the engine frame's x and y;
// z is up), metres; headings in radians from +x toward +y; curvature in 1/m, positive turning left.
//
// A path is given as waypoints. Each inner waypoint's corner is rounded by a circular arc of the path's corner
// radius, tangent to the legs before and after it, so the path is a chain of straight pieces and arcs whose
// heading never jumps (with a corner radius of 0 the corners stay sharp and the heading jumps there). A walk
// follows it by arc length s, from 0 at the first waypoint to length() at the last. Two waypoints make a
// straight route.

#include <glm/vec2.hpp>
#include <span>
#include <vector>

#include "stride/result.hpp"

namespace stride {

// Limits that keep a hostile file from making a path without end, and the nearest two waypoints may be.
inline constexpr std::size_t max_path_points = 10000;
inline constexpr double max_corner_radius = 1000.0;  // m
inline constexpr double min_path_leg = 0.01;         // m between successive waypoints
// A corner that turns by more than this goes back the way it came: no walk can follow it.
inline constexpr double max_corner_turn = 3.1241393610698499;  // rad, 179 degrees

// Where a path is at one arc length.
struct PathPoint {
  glm::dvec2 position{0.0};  // ground plane, m
  double heading = 0;        // rad, direction of travel
  double curvature = 0;      // 1/m, positive turning left, 0 on a straight piece
};

// One piece of constant curvature: a straight piece (curvature 0) or an arc of radius 1/|curvature|.
struct PathPiece {
  double s0 = 0;                 // arc length at the piece's start, m
  double length = 0;             // m, > 0
  glm::dvec2 start{0.0};         // ground plane, m
  double start_heading = 0;      // rad
  double curvature = 0;          // 1/m, positive turning left
  PathPoint at(double u) const;  // u m along the piece, 0 <= u <= length
};

// The point of a path nearest to a point of the plane.
struct PathProjection {
  double s = 0;         // arc length of the nearest path point, m
  double offset = 0;    // signed distance from it, m, positive to the left of the direction of travel
  double distance = 0;  // |offset|, or the distance to an end when the point lies beyond it, m
};

class GroundPath {
 public:
  // Builds the path. Fails with ErrorKind::invalid_argument, naming the waypoint (1-based) in the field, on
  // fewer than two points or more than max_path_points; a coordinate that is not finite or beyond
  // max_terrain_extent; a point within min_path_leg of the one before; a corner that turns back (more than
  // max_corner_turn); a corner radius that is negative, not finite or over max_corner_radius; or a radius
  // whose two rounded corners do not fit in the leg between them.
  static Result<GroundPath> from_waypoints(std::span<const glm::dvec2> waypoints, double corner_radius);

  double length() const { return length_; }
  std::span<const glm::dvec2> waypoints() const { return waypoints_; }
  double corner_radius() const { return corner_radius_; }
  std::span<const PathPiece> pieces() const { return pieces_; }

  // The path at arc length s, clamped to [0, length()]; at a sharp corner the piece after it. NaN s: NaN.
  PathPoint at(double s) const;
  // The nearest point of the path to p (the first one along the path when two are equally near).
  PathProjection project(glm::dvec2 p) const;

 private:
  GroundPath() = default;
  std::vector<glm::dvec2> waypoints_;
  double corner_radius_ = 0;
  std::vector<PathPiece> pieces_;
  double length_ = 0;
};

}  // namespace stride
