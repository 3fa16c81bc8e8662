#include "stride/path.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
#include <numbers>
#include <optional>
#include <string>

#include "message_number.hpp"
#include "stride/terrain.hpp"

namespace stride {

namespace {

glm::dvec2 direction(double heading) { return {std::cos(heading), std::sin(heading)}; }
double cross(glm::dvec2 a, glm::dvec2 b) { return a.x * b.y - a.y * b.x; }

std::string number(double v) { return message_number(v); }

std::string point_field(std::size_t index) { return "path point " + std::to_string(index + 1); }

// The signed turn at inner waypoint i, rad: positive turning left.
double corner_turn(std::span<const glm::dvec2> w, std::size_t i) {
  const glm::dvec2 in = w[i] - w[i - 1], out = w[i + 1] - w[i];
  return std::atan2(cross(in, out), glm::dot(in, out));
}

// How far before and after a waypoint its rounding arc starts and ends, m.
double tangent_length(double turn, double radius) { return radius * std::tan(std::abs(turn) / 2); }

std::optional<Error> point_problem(std::span<const glm::dvec2> w, std::size_t i) {
  for (double v : {w[i].x, w[i].y}) {
    if (!std::isfinite(v))
      return Error::invalid_argument(point_field(i), "is not a finite number (" + number(v) + ")");
    if (std::abs(v) > max_terrain_extent)
      return Error::invalid_argument(point_field(i), "is out of range (" + number(v) + "; at most " +
                                                         number(max_terrain_extent) + " m either way)");
  }
  if (i > 0 && glm::distance(w[i], w[i - 1]) < min_path_leg)
    return Error::invalid_argument(point_field(i), "is within " + number(min_path_leg) + " m of path point " +
                                                       std::to_string(i) + ": a path's points must differ");
  if (i >= 2 && std::abs(corner_turn(w, i - 1)) > max_corner_turn)
    return Error::invalid_argument(point_field(i - 1),
                                   "turns the path back the way it came (" +
                                       number(std::abs(corner_turn(w, i - 1)) * 180 / std::numbers::pi) +
                                       " degrees)");
  return std::nullopt;
}

std::optional<Error> shape_problem(std::span<const glm::dvec2> w, double radius) {
  if (w.size() < 2)
    return Error::invalid_argument("path",
                                   "a path needs at least two points (got " + std::to_string(w.size()) + ")");
  if (w.size() > max_path_points)
    return Error::invalid_argument("path", "a path has at most " + std::to_string(max_path_points) +
                                               " points (got " + std::to_string(w.size()) + ")");
  if (!std::isfinite(radius) || radius < 0 || radius > max_corner_radius)
    return Error::invalid_argument("path: cornerRadius", "must be from 0 to " + number(max_corner_radius) +
                                                             " m (got " + number(radius) + ")");
  for (std::size_t i = 0; i < w.size(); ++i)
    if (auto problem = point_problem(w, i)) return problem;
  return std::nullopt;
}

// Arc lengths the rounding of corner i takes from the legs on either side (0 at the ends).
double corner_cut(std::span<const glm::dvec2> w, std::size_t i, double radius) {
  if (i == 0 || i + 1 == w.size()) return 0;
  return tangent_length(corner_turn(w, i), radius);
}

std::optional<Error> fit_problem(std::span<const glm::dvec2> w, double radius) {
  for (std::size_t i = 0; i + 1 < w.size(); ++i) {
    const double leg = glm::distance(w[i], w[i + 1]);
    const double cut = corner_cut(w, i, radius) + corner_cut(w, i + 1, radius);
    if (cut > leg + 1e-9)
      return Error::invalid_argument(point_field(i + 1), "the corner radius " + number(radius) +
                                                             " m does not fit: the rounded corners "
                                                             "need " +
                                                             number(cut) + " m of the " + number(leg) +
                                                             " m from path point " + std::to_string(i + 1) +
                                                             " to " + std::to_string(i + 2));
  }
  return std::nullopt;
}

void add_piece(std::vector<PathPiece>& pieces, double& s, glm::dvec2 start, double heading, double curvature,
               double length) {
  if (length <= 1e-12) return;
  pieces.push_back({s, length, start, heading, curvature});
  s += length;
}

}  // namespace

PathPoint PathPiece::at(double u) const {
  if (curvature == 0) return {start + u * direction(start_heading), start_heading, 0};
  const double heading = start_heading + curvature * u;
  // The arc turns about its centre, 1/curvature to the left of the start (to the right for a right turn).
  const glm::dvec2 offset{std::sin(heading) - std::sin(start_heading),
                          std::cos(start_heading) - std::cos(heading)};
  return {start + offset / curvature, heading, curvature};
}

Result<GroundPath> GroundPath::from_waypoints(std::span<const glm::dvec2> waypoints, double corner_radius) {
  if (auto problem = shape_problem(waypoints, corner_radius)) return *problem;
  if (auto problem = fit_problem(waypoints, corner_radius)) return *problem;
  GroundPath path;
  path.waypoints_.assign(waypoints.begin(), waypoints.end());
  path.corner_radius_ = corner_radius;
  double s = 0;
  for (std::size_t i = 0; i + 1 < waypoints.size(); ++i) {
    const glm::dvec2 leg = waypoints[i + 1] - waypoints[i];
    const double leg_length = glm::length(leg), heading = std::atan2(leg.y, leg.x);
    const double cut_in = corner_cut(waypoints, i, corner_radius),
                 cut_out = corner_cut(waypoints, i + 1, corner_radius);
    add_piece(path.pieces_, s, waypoints[i] + leg * (cut_in / leg_length), heading, 0,
              leg_length - cut_in - cut_out);
    if (cut_out > 0) {
      const double turn = corner_turn(waypoints, i + 1);
      add_piece(path.pieces_, s, waypoints[i + 1] - leg * (cut_out / leg_length), heading,
                std::copysign(1 / corner_radius, turn), corner_radius * std::abs(turn));
    }
  }
  path.length_ = s;
  return path;
}

PathPoint GroundPath::at(double s) const {
  if (std::isnan(s)) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {{nan, nan}, nan, nan};
  }
  s = std::clamp(s, 0.0, length_);
  // The last piece that starts at or before s.
  auto after = std::upper_bound(pieces_.begin(), pieces_.end(), s,
                                [](double v, const PathPiece& p) { return v < p.s0; });
  const PathPiece& piece = *std::prev(after);
  return piece.at(std::min(s - piece.s0, piece.length));
}

namespace {

// Arc length along a piece of the point of it nearest to p.
double nearest_on_piece(const PathPiece& piece, glm::dvec2 p) {
  if (piece.curvature == 0)
    return std::clamp(glm::dot(p - piece.start, direction(piece.start_heading)), 0.0, piece.length);
  const double r = 1 / piece.curvature;  // signed: negative for a right turn
  const glm::dvec2 centre =
      piece.start + r * glm::dvec2{-std::sin(piece.start_heading), std::cos(piece.start_heading)};
  const glm::dvec2 from_centre = p - centre;
  if (glm::length(from_centre) < 1e-12) return 0;  // every point of the arc is as near: take its start
  // The heading of the arc where it passes closest to p, relative to the start heading; arcs of rounded corners
  // turn by less than pi, so the wrap to (-pi, pi] keeps the arc's own side.
  const double radial = std::atan2(from_centre.y, from_centre.x);
  const double heading = radial + (piece.curvature > 0 ? 1 : -1) * std::numbers::pi / 2;
  const double turned = std::remainder(heading - piece.start_heading, 2 * std::numbers::pi);
  const double u = turned / piece.curvature;
  if (u >= 0 && u <= piece.length) return u;
  // Beyond the arc: whichever end is nearer.
  return glm::distance(piece.at(0).position, p) <= glm::distance(piece.at(piece.length).position, p)
             ? 0
             : piece.length;
}

}  // namespace

PathProjection GroundPath::project(glm::dvec2 p) const {
  PathProjection best{0, 0, std::numeric_limits<double>::infinity()};
  for (const PathPiece& piece : pieces_) {
    const double u = nearest_on_piece(piece, p);
    const PathPoint q = piece.at(u);
    const double distance = glm::distance(q.position, p);
    if (distance < best.distance)
      best = {piece.s0 + u, cross(direction(q.heading), p - q.position), distance};
  }
  return best;
}

}  // namespace stride
