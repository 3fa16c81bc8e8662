#pragma once
// Terrain: the walk's height profile along x (engine frame: x forward, z up, metres).
//
// The profile is a chain of straight segments, ordered by x and touching end to start. A vertical jump (a
// riser, the side of a block) is two segments meeting at the same x with different heights. A gap is a
// segment that gives no support; it is modelled as a pit `gap_depth` below the ground before it, so a foot
// may swing over it but never stand in it. Outside [start_x(), end_x()] there is no support and the height is
// that of the nearest end.

#include <glm/vec2.hpp>
#include <optional>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "stride/result.hpp"

namespace stride {

// How far below the surrounding ground a gap's floor is, m. Deep enough that no swing curve touches it.
inline constexpr double gap_depth = 1.0;

// One piece of a terrain description, in order along the walk: one type per kind, each with only its own
// fields (m; heights and x relative to where the feature starts):
//   Flat     length L                         level ground
//   Step     rise R                           a vertical jump of R (negative: down), no length
//   Stairs   count N, rise R, tread T         N risers of R each followed by a tread of T (negative R: down)
//   Block    length L, height H               an obstacle L long and H high standing on the ground, then
//                                             ground again
//   Gap      length L                         L of no support at the current height
//   Profile  points (x h pairs)               explicit points relative to where the feature starts; x must
//                                             not decrease; two points at the same x make a vertical jump
//   Ramp     length L, rise R                 a straight slope L long rising R over it (negative: down), at
//                                             most max_ramp_slope steep
struct TerrainFeature {
  struct Flat {
    double length = 0;
    bool operator==(const Flat&) const = default;
  };
  struct Step {
    double rise = 0;
    bool operator==(const Step&) const = default;
  };
  struct Stairs {
    int count = 0;
    double rise = 0, tread = 0;
    bool operator==(const Stairs&) const = default;
  };
  struct Block {
    double length = 0, height = 0;
    bool operator==(const Block&) const = default;
  };
  struct Gap {
    double length = 0;
    bool operator==(const Gap&) const = default;
  };
  struct Profile {
    std::vector<glm::dvec2> points;  // x forward, z up, relative to the feature's start, m
    bool operator==(const Profile&) const = default;
  };
  struct Ramp {
    double length = 0, rise = 0;
    bool operator==(const Ramp&) const = default;
  };
  using Shape = std::variant<Flat, Step, Stairs, Block, Gap, Profile, Ramp>;
  enum class Kind { flat, step, stairs, block, gap, profile, ramp };  // Shape's alternatives, in order

  Shape shape;

  Kind kind() const { return static_cast<Kind>(shape.index()); }
  // The kind's fields, or null when the feature is of another kind: `if (auto* s = f.as<Stairs>())`.
  template <class K>
  const K* as() const {
    return std::get_if<K>(&shape);
  }

  // The one way features are made (tools, the world reader, tests). They check nothing:
  // Terrain::from_features does.
  static TerrainFeature flat(double length) { return {Flat{length}}; }
  static TerrainFeature step(double rise) { return {Step{rise}}; }
  static TerrainFeature stairs(int count, double rise, double tread) { return {Stairs{count, rise, tread}}; }
  static TerrainFeature block(double length, double height) { return {Block{length, height}}; }
  static TerrainFeature gap(double length) { return {Gap{length}}; }
  static TerrainFeature profile(std::vector<glm::dvec2> points) { return {Profile{std::move(points)}}; }
  static TerrainFeature ramp(double length, double rise) { return {Ramp{length, rise}}; }

  bool operator==(const TerrainFeature&) const = default;
};

// The kind's name ("flat", "stairs"); "?" for a value that is not one of the kinds.
const char* to_string(TerrainFeature::Kind kind);

// The steepest ramp a terrain feature makes: 45 degrees (rise = length). No foot stands on more (a human
// ankle's range, and the sole's grip); climbing steeper is for steps and stairs.
inline constexpr double max_ramp_slope = 1.0;  // rise per length

// One straight piece of the profile, engine frame, m.
struct TerrainSegment {
  double x0 = 0, x1 = 0;  // x0 <= x1
  double z0 = 0, z1 = 0;  // heights at x0 and x1
  bool solid = true;      // false for a gap: no support
  int feature = -1;       // index of the feature that made it (for messages), -1 if none
  bool level() const { return z0 == z1; }
};

// A straight solid run of the profile (one segment, or adjacent segments on one line), level or sloped: the
// line a sole lies on when it stands there. Engine frame, m.
struct SupportLine {
  double x0 = 0, x1 = 0;  // the run's ends, x0 < x1
  double z0 = 0, z1 = 0;  // its heights at x0 and x1
  bool level() const { return z0 == z1; }
  // The line's height at x (also beyond the run's ends: the line goes on), m.
  double height_at(double x) const { return level() ? z0 : z0 + (x - x0) / (x1 - x0) * (z1 - z0); }
  // The slope as an angle, rad: positive when the line rises along x (a foot on it is pitched toe up).
  double pitch() const;
};

// Limits that keep every query linear and every input bounded (a hostile file cannot make us allocate without
// end).
inline constexpr std::size_t max_terrain_features = 100000;
inline constexpr std::size_t max_terrain_segments = 1000000;
inline constexpr double max_terrain_extent = 100000.0;  // m, in x and in |z|

class Terrain {
 public:
  // Builds the profile from features laid end to end from (start_x, start_height). Fails with
  // ErrorKind::invalid_argument, naming the feature (1-based) and field, on a value that is not finite ("not a finite number") or beyond max_terrain_extent ("out of
  // range"), a negative or zero length where one is needed, a stairs count below 1, a block height <= 0,
  // profile points whose x decreases, an empty list, or more than the limits above; a start_x or
  // start_height that is not finite or out of range is named as such.
  static Result<Terrain> from_features(std::span<const TerrainFeature> features, double start_x = 0.0,
                                       double start_height = 0.0);
  // Builds the profile from explicit absolute points (x must not decrease; equal x makes a vertical jump).
  // Fails with ErrorKind::invalid_argument on fewer than two points, more than max_terrain_segments, a
  // coordinate not finite or beyond max_terrain_extent (naming the point, 1-based), x decreasing, or no span.
  static Result<Terrain> from_points(std::span<const glm::dvec2> points);

  // The ends of the profile and its segments (a Terrain always has at least one segment).
  double start_x() const { return segments_.front().x0; }
  double end_x() const { return segments_.back().x1; }
  std::span<const TerrainSegment> segments() const { return segments_; }

  // Height of the terrain surface at x, m. At a vertical jump the higher side counts (what a foot would hit).
  // In a gap this is the gap's floor. Beyond either end (also +-infinity): that end's height; NaN x: NaN.
  double height_at(double x) const;

  // If the sole from heel_x to toe_x (heel_x <= toe_x), widened by edge_margin on each side, rests wholly on
  // one level, solid surface, returns that surface's height; otherwise nothing (also when an argument is not
  // finite, toe_x < heel_x, or the sole reaches beyond the terrain's ends).
  std::optional<double> support_height(double heel_x, double toe_x, double edge_margin) const;

  // If the sole from heel_x to toe_x (heel_x <= toe_x, the x range the sole covers), widened by edge_margin on
  // each side, rests wholly on one straight solid run (support_surfaces), level or sloped, returns that run;
  // otherwise nothing (also when an argument is not finite, toe_x < heel_x, or the sole reaches beyond the
  // terrain's ends). A level run is the same surface support_height gives.
  std::optional<SupportLine> support_line(double heel_x, double toe_x, double edge_margin) const;

  // The straight solid run that holds x (x0 <= x <= x1; at a shared end the one starting there), or nothing
  // where x is over a gap, at a vertical jump's foot or beyond the terrain.
  std::optional<SupportLine> support_surface_at(double x) const;

  // Vertical distance from point p (x, z) down to the terrain, m: negative when p is below the surface. NaN
  // when a coordinate of p is not finite.
  double clearance(glm::dvec2 p) const;

  // The least vertical distance between the straight segment a-b and the terrain below it, m (negative when
  // the segment dips into the terrain). Exact for the piecewise linear profile: it checks every vertex in
  // between. NaN when a coordinate is not finite.
  double lowest_clearance(glm::dvec2 a, glm::dvec2 b) const;

  // The level solid surfaces in order along x, adjacent level segments of the same height merged into one:
  // the places a foot can stand. For planners and tools.
  std::vector<TerrainSegment> level_surfaces() const;

  // The straight solid runs in order along x, level and sloped: adjacent solid segments merged into one where
  // they continue one line (level ones at exactly the same height, as level_surfaces; sloped ones within
  // 1e-9 in slope and height, so a height field's section cut by its grid lines is one run per plane). The
  // places a foot can stand on a slope too.
  std::vector<SupportLine> support_surfaces() const;

 private:
  explicit Terrain(std::vector<TerrainSegment> segments);
  std::size_t segment_index(double x) const;  // first segment whose x1 >= x (clamped)
  std::vector<TerrainSegment> segments_;
  std::vector<SupportLine> runs_;  // support_surfaces(), made once
};

}  // namespace stride
