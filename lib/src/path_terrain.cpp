#include "stride/path_terrain.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
#include <string>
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

}  // namespace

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
  const std::optional<PathProjection> placed = place(p);
  if (!placed) return std::nullopt;
  return profile_.height_at(placed->s);
}

}  // namespace stride
