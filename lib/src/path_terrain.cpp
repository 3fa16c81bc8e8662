#include "stride/path_terrain.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "message_number.hpp"

namespace stride {

namespace {

std::string number(double v) { return message_number(v, 3); }  // lengths along the path, to the mm

// Where the path turns: an arc, or a sharp corner (from == to) where two straight pieces meet at an angle.
struct Turn {
  double from = 0, to = 0;  // arc length, m
};

std::vector<Turn> turns(const GroundPath& path) {
  std::vector<Turn> found;
  const auto pieces = path.pieces();
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    if (pieces[k].curvature != 0) {
      found.push_back({pieces[k].s0, pieces[k].s0 + pieces[k].length});
    } else if (k + 1 < pieces.size() && pieces[k + 1].curvature == 0 &&
               pieces[k + 1].start_heading != pieces[k].start_heading) {
      found.push_back({pieces[k + 1].s0, pieces[k + 1].s0});
    }
  }
  return found;
}

// The 1-based number of the waypoint nearest to where the path is at arc length s (a turn's middle is nearest
// to the waypoint whose corner it rounds).
std::size_t waypoint_near(const GroundPath& path, double s) {
  const glm::dvec2 at = path.at(s).position;
  const auto w = path.waypoints();
  std::size_t best = 0;
  for (std::size_t i = 1; i < w.size(); ++i)
    if (glm::distance(w[i], at) < glm::distance(w[best], at)) best = i;
  return best + 1;
}

// The first segment of the profile over the open interval (from, to) that is not level, not solid, or not at
// the height of the others; nothing when they all make one level floor.
const TerrainSegment* first_unlevel(const Terrain& profile, double from, double to) {
  const TerrainSegment* floor = nullptr;
  for (const TerrainSegment& segment : profile.segments()) {
    const bool overlaps = segment.x1 > from && segment.x0 < to;
    const bool at_sharp_corner = from == to && segment.x0 <= from && segment.x1 >= from;
    if (!overlaps && !at_sharp_corner) continue;
    if (!segment.solid || !segment.level() || (floor && segment.z0 != floor->z0)) return &segment;
    floor = &segment;
  }
  return nullptr;
}

std::string feature_name(const TerrainSegment& segment) {
  return segment.feature >= 0 ? "terrain feature " + std::to_string(segment.feature + 1)
                              : std::string("terrain");
}

// How far a ray from p (on the grid) along the unit vector d stays on the grid, m.
double room_along(const HeightField& field, glm::dvec2 p, glm::dvec2 d) {
  const glm::dvec2 lo = field.min_corner(), hi = field.max_corner();
  double room = std::numeric_limits<double>::infinity();
  for (int axis = 0; axis < 2; ++axis) {
    if (d[axis] > 0) room = std::min(room, (hi[axis] - p[axis]) / d[axis]);
    if (d[axis] < 0) room = std::min(room, (lo[axis] - p[axis]) / d[axis]);
  }
  return std::max(0.0, room);
}

glm::dvec2 direction(double heading) { return {std::cos(heading), std::sin(heading)}; }
glm::dvec2 left_of(double heading) { return {-std::sin(heading), std::cos(heading)}; }

// The arc lengths a piece is cut at: its ends on a straight piece; on an arc, chords of at most
// field_arc_sagitta (a chord turning theta has the sagitta r (1 - cos(theta / 2))).
std::vector<double> stations(const PathPiece& piece) {
  std::size_t chords = 1;
  if (piece.curvature != 0) {
    const double bulge = std::min(1.0, field_arc_sagitta * std::abs(piece.curvature));
    const double turn_per_chord = 2 * std::acos(1 - bulge);
    chords = static_cast<std::size_t>(std::ceil(std::abs(piece.curvature) * piece.length / turn_per_chord));
    chords = std::clamp<std::size_t>(chords, 1, 100000);
  }
  std::vector<double> s;
  for (std::size_t k = 0; k <= chords; ++k)
    s.push_back(piece.s0 + piece.length * static_cast<double>(k) / static_cast<double>(chords));
  return s;
}

// The path's pieces with the straight overruns before its start and after its end (as far as the grid goes).
std::vector<PathPiece> pieces_with_overruns(const GroundPath& path, const HeightField& field) {
  const PathPoint first = path.at(0), last = path.at(path.length());
  const double before =
      std::min(field_profile_overrun, room_along(field, first.position, -direction(first.heading)));
  const double after =
      std::min(field_profile_overrun, room_along(field, last.position, direction(last.heading)));
  std::vector<PathPiece> pieces;
  constexpr double shortest = 1e-6;  // m: a shorter overrun is left out
  if (before > shortest)
    pieces.push_back({-before, before, first.position - before * direction(first.heading), first.heading, 0});
  for (const PathPiece& piece : path.pieces()) pieces.push_back(piece);
  if (after > shortest) pieces.push_back({path.length(), after, last.position, last.heading, 0});
  return pieces;
}

// Equal heights for points within 1e-12 m of the one before, and the inner points of level runs left out.
std::vector<glm::dvec2> tidy_profile(std::vector<glm::dvec2> points) {
  constexpr double same_height = 1e-12;  // m
  for (std::size_t k = 1; k < points.size(); ++k)
    if (std::abs(points[k].y - points[k - 1].y) < same_height) points[k].y = points[k - 1].y;
  std::vector<glm::dvec2> kept;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const bool inner_of_level_run =
        k > 0 && k + 1 < points.size() && points[k - 1].y == points[k].y && points[k + 1].y == points[k].y;
    if (!inner_of_level_run) kept.push_back(points[k]);
  }
  return kept;
}

// The first point of the strip (half_width either side of the path's centre line) off the grid: its arc
// length and position; nothing when the whole strip is on it. The grid is convex, so the ends of each chord
// (stations) either side are enough (an arc bulges past its chords by at most field_arc_sagitta).
std::optional<std::pair<double, glm::dvec2>> strip_leaves(const GroundPath& path, const HeightField& field,
                                                          double half_width) {
  for (const PathPiece& piece : path.pieces()) {
    for (double s : stations(piece)) {
      const PathPoint q = piece.at(s - piece.s0);
      for (double side : {0.0, 1.0, -1.0}) {
        const glm::dvec2 p = q.position + side * half_width * left_of(q.heading);
        if (!field.contains(p)) return std::pair{s, p};
      }
    }
  }
  return std::nullopt;
}

}  // namespace

Result<Terrain> field_profile(const GroundPath& path, const HeightField& field) {
  std::vector<glm::dvec2> points;
  for (const PathPiece& piece : pieces_with_overruns(path, field)) {
    const std::vector<double> s = stations(piece);
    for (std::size_t k = 0; k + 1 < s.size(); ++k) {
      const glm::dvec2 a = piece.at(s[k] - piece.s0).position, b = piece.at(s[k + 1] - piece.s0).position;
      auto section = field.section(a, b);
      if (!section) return section.error();
      // The chord's distances from a, placed at arc lengths in proportion (the same on a straight piece).
      const double to_arc = (s[k + 1] - s[k]) / glm::distance(a, b);
      for (const TerrainSegment& segment : section->segments()) {
        if (points.empty()) points.push_back({s[k] + segment.x0 * to_arc, segment.z0});
        points.push_back({s[k] + segment.x1 * to_arc, segment.z1});
      }
    }
  }
  return Terrain::from_points(tidy_profile(std::move(points)));
}

Result<PathTerrain> PathTerrain::over_field(GroundPath path, HeightField field, double half_width) {
  if (!std::isfinite(half_width) || half_width <= 0 || half_width > max_path_half_width)
    return Error::invalid_argument(
        "path: halfWidth",
        "must be above 0 and at most " + number(max_path_half_width) + " m (got " + number(half_width) + ")");
  if (const auto off = strip_leaves(path, field, half_width)) {
    const glm::dvec2 lo = field.min_corner(), hi = field.max_corner();
    return Error::invalid_argument(
        "path", "the path leaves its height field " + number(off->first) + " m along it: its strip (" +
                    number(half_width) + " m either side) reaches (" + number(off->second.x) + ", " +
                    number(off->second.y) + "), and the grid covers x " + number(lo.x) + " to " +
                    number(hi.x) + ", y " + number(lo.y) + " to " + number(hi.y));
  }
  auto profile = field_profile(path, field);
  if (!profile) return Error::invalid_argument("path", profile.error().message);
  return PathTerrain(std::move(path), std::move(profile).value(), half_width,
                     std::make_shared<const HeightField>(std::move(field)));
}

Result<PathTerrain> PathTerrain::lay(GroundPath path, Terrain profile, double half_width) {
  if (!std::isfinite(half_width) || half_width <= 0 || half_width > max_path_half_width)
    return Error::invalid_argument(
        "path: halfWidth",
        "must be above 0 and at most " + number(max_path_half_width) + " m (got " + number(half_width) + ")");
  constexpr double tolerance = 1e-9;  // m
  if (profile.start_x() > tolerance || profile.end_x() < path.length() - tolerance)
    return Error::invalid_argument("path", "the path leaves its terrain: it is " + number(path.length()) +
                                               " m long and its terrain runs from " +
                                               number(profile.start_x()) + " to " + number(profile.end_x()) +
                                               " m along it");
  for (const Turn& turn : turns(path)) {
    if (const TerrainSegment* bad = first_unlevel(profile, turn.from - half_width, turn.to + half_width))
      return Error::invalid_argument(feature_name(*bad),
                                     "is not level where the path turns at path point " +
                                         std::to_string(waypoint_near(path, 0.5 * (turn.from + turn.to))) +
                                         " (from " + number(turn.from - half_width) + " to " +
                                         number(turn.to + half_width) +
                                         " m along the path): put a level landing there")
          .at_x(std::max(bad->x0, turn.from - half_width));
  }
  return PathTerrain(std::move(path), std::move(profile), half_width);
}

std::optional<PathProjection> PathTerrain::place(glm::dvec2 p) const {
  if (!std::isfinite(p.x) || !std::isfinite(p.y)) return std::nullopt;
  PathProjection nearest = path_.project(p);
  // Beyond an end the strip goes on straight: s runs on along the end's heading.
  for (const double end : {0.0, path_.length()}) {
    if (nearest.s != end) continue;
    const PathPoint q = path_.at(end);
    const glm::dvec2 forward{std::cos(q.heading), std::sin(q.heading)};
    const double along = glm::dot(forward, p - q.position);
    if ((end == 0 && along < 0) || (end > 0 && along > 0))
      nearest = {end + along, nearest.offset, std::abs(nearest.offset)};
  }
  if (nearest.distance > half_width_ || nearest.s < profile_.start_x() || nearest.s > profile_.end_x())
    return std::nullopt;
  return nearest;
}

std::optional<double> PathTerrain::height_at(glm::dvec2 p) const {
  if (field_) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !field_->contains(p)) return std::nullopt;
    return field_->height_at(p);
  }
  const std::optional<PathProjection> placed = place(p);
  if (!placed) return std::nullopt;
  return profile_.height_at(placed->s);
}

}  // namespace stride
