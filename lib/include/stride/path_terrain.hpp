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
//
// Or a path across a height field (over_field): the terrain is the field's surface everywhere on the grid, and
// the profile the walk is planned on is the field's height under the path's centre line (field_profile). The
// level-corner rule does not apply there: the ground does not turn with the path.

#include <glm/vec2.hpp>
#include <memory>
#include <optional>

#include "stride/height_field.hpp"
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
  // The path across a height field, its profile field_profile(path, field). Fails with
  // ErrorKind::invalid_argument on the half width as lay() does, or a strip (half_width either side of the
  // path) that leaves the grid (field "path", naming the arc length and the point where it leaves).
  static Result<PathTerrain> over_field(GroundPath path, HeightField field, double half_width);

  const GroundPath& path() const { return path_; }
  const Terrain& profile() const { return profile_; }
  double half_width() const { return half_width_; }

  // The arc length and lateral offset (m, positive left) of p on the path's strip, the strip going on
  // straight beyond the path's ends; nothing when p is more than half the width from the path, beyond the
  // profile's ends, or not finite.
  std::optional<PathProjection> place(glm::dvec2 p) const;
  // The terrain's height at p, m: over a height field the field's wherever the grid holds p; otherwise the
  // profile's at place(p)->s. Nothing where there is no terrain (off the grid, or place(p) is nothing).
  std::optional<double> height_at(glm::dvec2 p) const;
  // The height field under the path; null for features laid along it.
  const HeightField* field() const { return field_.get(); }

 private:
  PathTerrain(GroundPath path, Terrain profile, double half_width,
              std::shared_ptr<const HeightField> field = nullptr)
      : path_(std::move(path)),
        profile_(std::move(profile)),
        half_width_(half_width),
        field_(std::move(field)) {}
  GroundPath path_;
  Terrain profile_;
  double half_width_ = 0;
  // Shared: a grid may hold millions of heights, and worlds, scenes and walks copy their terrain.
  std::shared_ptr<const HeightField> field_;
};

// How far the profile of a path across a height field goes on straight beyond each end of the path (where the
// grid reaches that far), m: the walk's first heel stands behind the path's first point.
inline constexpr double field_profile_overrun = 1.0;

// On an arc the profile is the field's section under chords whose sagitta is at most this, m.
inline constexpr double field_arc_sagitta = 0.0005;

// The height profile under the path's centre line: x the arc length, from up to field_profile_overrun before
// the path's start to as far after its end (the strip going on straight, as far as the grid reaches). On a
// straight piece exact: a point wherever the line crosses a grid line or a cell's diagonal
// (HeightField::section). On an arc, the section under chords whose sagitta is at most field_arc_sagitta, the
// chord's points placed at arc lengths in proportion: a point of the arc is within the sagitta of its chord
// point, and the field is no steeper than tan(max_standing_slope) = 0.70, so the profile is within 0.35 mm of
// the field under the arc. Heights within 1e-12 m of the point before are made equal to it, so a level line
// stays exactly level (HeightField::height_at rounds differently in the two triangles of a cell). Fails as
// HeightField::section does when the centre line leaves the grid.
Result<Terrain> field_profile(const GroundPath& path, const HeightField& field);

}  // namespace stride
