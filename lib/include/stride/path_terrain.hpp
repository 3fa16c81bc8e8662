#pragma once
// Terrain features laid end to end along a path (groundwork for walking in the plane, issue 14): the height
// profile's x is the path's arc length, so the height at a point of the ground plane is the profile's at the
// arc length of the path's nearest point, within half the path's width of it. Beyond the path's ends the
// strip goes on straight, as far as the profile reaches.
//
// Where the path turns the terrain must be level: a riser or slope on a corner would turn with it (a winder
// stair), which nobody asked for, and inside a corner two arc lengths are equally near. So the profile must
// be level and solid along every corner's arc and half the path's width before and after it: an L-shaped
// staircase is two flights with a landing at the corner.

#include <glm/vec2.hpp>
#include <optional>

#include "stride/path.hpp"
#include "stride/result.hpp"
#include "stride/terrain.hpp"

namespace stride {

inline constexpr double max_path_half_width = 10.0;  // m

class PathTerrain {
 public:
  // Lays `profile` along `path`. Fails with ErrorKind::invalid_argument on a half width that is not finite or
  // outside (0, max_path_half_width] (field "path: halfWidth"); a profile that does not reach from arc length
  // 0 to the path's length (field "path": the path leaves its terrain); or a profile that is not level and
  // solid from half the width before a corner to half the width after it (field "terrain feature N (kind)",
  // naming the corner's path point).
  static Result<PathTerrain> lay(GroundPath path, Terrain profile, double half_width);

  const GroundPath& path() const { return path_; }
  const Terrain& profile() const { return profile_; }
  double half_width() const { return half_width_; }

  // The arc length and lateral offset (m, positive left) of p on the path's strip, the strip going on
  // straight beyond the path's ends; nothing when p is more than half the width from the path, beyond the
  // profile's ends, or not finite.
  std::optional<PathProjection> place(glm::dvec2 p) const;
  // The terrain's height at p (the profile's at place(p)->s, m); nothing where place(p) is nothing.
  std::optional<double> height_at(glm::dvec2 p) const;

 private:
  PathTerrain(GroundPath path, Terrain profile, double half_width)
      : path_(std::move(path)), profile_(std::move(profile)), half_width_(half_width) {}
  GroundPath path_;
  Terrain profile_;
  double half_width_ = 0;
};

}  // namespace stride
