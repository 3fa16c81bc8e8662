// What the X3D and VRML97 writers share (writer_common.hpp).
#include "writer_common.hpp"

#include <cmath>

#include "stride/x3d/writers.hpp"

namespace stride::x3d::detail {

namespace {

// `count` items, each written by `item(i)`, joined by `separator`.
template <typename Item>
std::string joined(std::size_t count, const char* separator, Item item) {
  std::string s;
  for (std::size_t i = 0; i < count; ++i) s += (i ? separator : "") + item(i);
  return s;
}

}  // namespace

std::string vec(glm::dvec3 v, int decimals) {
  return format_number(v.x, decimals) + " " + format_number(v.y, decimals) + " " +
         format_number(v.z, decimals);
}

std::string rotation(glm::dvec3 axis, double angle) { return vec(axis, 6) + " " + format_number(angle, 6); }

std::string colour(glm::dvec3 c) { return vec(c, 3); }

SceneShape shape_of(const Primitive& p) {
  SceneShape s;
  s.kind = p.kind == Primitive::Kind::box        ? SceneShape::Kind::box
           : p.kind == Primitive::Kind::cylinder ? SceneShape::Kind::cylinder
                                                 : SceneShape::Kind::sphere;
  s.translation = p.translation;
  s.axis = p.axis;
  s.angle = p.angle;
  s.size = p.size;
  s.radius = p.radius;
  s.height = p.height;
  s.colour = p.colour;
  return s;
}

std::string point_list(const SceneShape& s) {
  return joined(s.points.size(), ", ", [&](std::size_t i) { return vec(s.points[i]); });
}

std::string face_index(const SceneShape& s) {
  return joined(s.index.size(), " ", [&](std::size_t i) { return std::to_string(s.index[i]); });
}

std::string polyline_index(const SceneShape& s) {
  std::string index;
  for (std::size_t i = 0; i < s.points.size(); ++i) index += std::to_string(i) + " ";
  return index + "-1";
}

std::vector<ShapeGroup> shape_groups(const Scene& scene) {
  std::vector<ShapeGroup> groups;
  ShapeGroup terrain{"terrain", {}};
  for (const SceneShape& s : scene.terrain) terrain.shapes.push_back(&s);
  groups.push_back(std::move(terrain));
  if (!scene.markers.empty()) {
    ShapeGroup markers{"footstep_markers", {}};
    for (const SceneShape& s : scene.markers) markers.shapes.push_back(&s);
    groups.push_back(std::move(markers));
  }
  if (scene.pelvis_path) groups.push_back({"pelvis_path", {&*scene.pelvis_path}});
  return groups;
}

std::vector<InterpolatorText> interpolators(const Scene& scene) {
  const Timelines& t = scene.timelines;
  auto keys = [](const std::vector<double>& key) {
    return joined(key.size(), " ", [&](std::size_t i) { return format_number(key[i], 8); });
  };
  std::vector<InterpolatorText> list;
  list.push_back({true, "humanoid_root_translation", keys(t.root.key),
                  joined(t.root.value.size(), ", ", [&](std::size_t i) { return vec(t.root.value[i]); })});
  for (const AngleTrack& track : t.rotations) {
    list.push_back({false, scene.humanoid.joint(track.joint).name + "_rotation", keys(track.key),
                    joined(track.angle.size(), ", ",
                           [&](std::size_t i) { return "1 0 0 " + format_number(track.angle[i], 6); })});
  }
  return list;
}

std::vector<RouteText> routes(const Scene& scene) {
  std::vector<RouteText> list;
  if (!scene.loop) list.push_back({"walk_start", "enterTime", "walk_clock", "startTime"});
  list.push_back({"walk_clock", "fraction_changed", "humanoid_root_translation", "set_fraction"});
  list.push_back({"humanoid_root_translation", "value_changed", "hanim_humanoid_root", "translation"});
  for (const AngleTrack& track : scene.timelines.rotations) {
    const std::string& name = scene.humanoid.joint(track.joint).name;
    list.push_back({"walk_clock", "fraction_changed", name + "_rotation", "set_fraction"});
    list.push_back({name + "_rotation", "value_changed", "hanim_" + name, "rotation"});
  }
  return list;
}

std::string vrml_to_field(const char* to_field) {
  const std::string field = to_field;
  return field.rfind("set_", 0) == 0 ? field : "set_" + field;
}

HumanoidUses humanoid_uses(const HumanoidModel& h) {
  HumanoidUses uses;
  for (const JointModel& j : h.joints) {
    uses.joints.push_back("hanim_" + j.name);
    if (!j.segment.name.empty()) uses.segments.push_back("hanim_" + j.segment.name);
    for (const SiteModel& site : j.segment.sites) uses.sites.push_back("hanim_" + site.name);
  }
  return uses;
}

Error write_error(std::string message) { return Error::invalid_argument("", std::move(message)); }

stride::Status put(std::ostream& out, const std::string& text) {
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  if (!out) return Error::io("", "the output stream failed");
  return Ok{};
}

}  // namespace stride::x3d::detail
