#pragma once
// Shared by the scene writers (writer_x3d.cpp, writer_vrml.cpp); not part of the public API. Both encodings
// write the same nodes in the same order with the same numbers; what is decided once lives here: number and
// list formatting, a segment primitive as a SceneShape, the scene's groups, its interpolators and its ROUTEs.

#include <glm/vec3.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "stride/result.hpp"
#include "stride/x3d/humanoid.hpp"
#include "stride/x3d/scene.hpp"

namespace stride::x3d::detail {

// "x y z", each with `decimals` (format_number).
std::string vec(glm::dvec3 v, int decimals = 5);
// An SFRotation: the axis (6 decimals) and the angle (6 decimals).
std::string rotation(glm::dvec3 axis, double angle);
// An RGB colour (3 decimals).
std::string colour(glm::dvec3 c);

// A segment primitive (humanoid.hpp) as the SceneShape the writers emit.
SceneShape shape_of(const Primitive& p);

// A shape's coordinate points "x y z, x y z, ...".
std::string point_list(const SceneShape& s);
// An IndexedFaceSet's coordIndex "0 3 2 1 -1 ...".
std::string face_index(const SceneShape& s);
// An IndexedLineSet's coordIndex: one polyline through every point, "0 1 ... n-1 -1".
std::string polyline_index(const SceneShape& s);

// A group of shapes under a DEF name: the terrain (always), the footstep markers (when there are any), the
// pelvis path (when there is one), in that order.
struct ShapeGroup {
  const char* name;
  std::vector<const SceneShape*> shapes;
};
std::vector<ShapeGroup> shape_groups(const Scene& scene);

// An interpolator: PositionInterpolator "humanoid_root_translation", then one OrientationInterpolator
// "<joint>_rotation" per rotation track. `key` and `key_value` are the field values, without brackets.
struct InterpolatorText {
  bool position;  // PositionInterpolator, else OrientationInterpolator
  std::string name;
  std::string key, key_value;
};
std::vector<InterpolatorText> interpolators(const Scene& scene);

// A ROUTE. `to_field` is the X3D name (an exposed field's own name, e.g. "translation"); VRML97 writes
// set_<field> for those (vrml_to_field).
struct RouteText {
  std::string from_node;
  const char* from_field;
  std::string to_node;
  const char* to_field;
};
std::vector<RouteText> routes(const Scene& scene);
std::string vrml_to_field(const char* to_field);

// The DEF names the humanoid lists again by USE: every joint, every segment, every site (each in skeleton
// order).
struct HumanoidUses {
  std::vector<std::string> joints, segments, sites;
};
HumanoidUses humanoid_uses(const HumanoidModel& h);

Error write_error(std::string message);
// Writes `text` to `out`; an Error when the stream fails.
stride::Status put(std::ostream& out, const std::string& text);

}  // namespace stride::x3d::detail
