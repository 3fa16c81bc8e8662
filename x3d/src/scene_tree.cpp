// The scene as X3D nodes (scene_tree.hpp).
#include "stride/x3d/scene_tree.hpp"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace stride::x3d::tree {

Node Node::reference(std::string type_name, std::string def_name) {
  Node node(std::move(type_name));
  node.use = std::move(def_name);
  return node;
}

Node& Node::set(std::string name, Value value) {
  fields.push_back({std::move(name), std::move(value)});
  return *this;
}

Node& Node::add(const std::string& field, Node child) {
  auto it =
      std::find_if(children.begin(), children.end(), [&](const NodeField& f) { return f.name == field; });
  if (it == children.end()) {
    children.push_back({field, {}});
    it = children.end() - 1;
  }
  it->nodes.push_back(std::move(child));
  return *this;
}

const Field* Node::field(const std::string& name) const {
  auto it = std::find_if(fields.begin(), fields.end(), [&](const Field& f) { return f.name == name; });
  return it == fields.end() ? nullptr : &*it;
}

Field* Node::field(const std::string& name) {
  return const_cast<Field*>(static_cast<const Node&>(*this).field(name));
}

const NodeField* Node::child_field(const std::string& name) const {
  auto it =
      std::find_if(children.begin(), children.end(), [&](const NodeField& f) { return f.name == name; });
  return it == children.end() ? nullptr : &*it;
}

namespace {

Node material(const Shape& s) {
  Node m("Material");
  if (s.kind == Shape::Kind::lines) {
    m.set("diffuseColor", Colour{{0, 0, 0}}).set("emissiveColor", Colour{s.colour});
  } else {
    m.set("diffuseColor", Colour{s.colour});
  }
  if (s.transparency > 0) m.set("transparency", Number{s.transparency, 3});
  return m;
}

Node coordinate(const Shape& s) { return std::move(Node("Coordinate").set("point", Vec3s{s.points, 5})); }

Node geometry(const Shape& s) {
  switch (s.kind) {
    case Shape::Kind::box:
      return std::move(Node("Box").set("size", Vec3{s.size, 5}));
    case Shape::Kind::cylinder:
      return std::move(
          Node("Cylinder").set("radius", Number{s.radius, 5}).set("height", Number{s.height, 5}));
    case Shape::Kind::sphere:
      return std::move(Node("Sphere").set("radius", Number{s.radius, 5}));
    case Shape::Kind::faces: {
      Node faces("IndexedFaceSet");
      faces.set("coordIndex", Int32s{{s.index.begin(), s.index.end()}});
      if (!s.solid) faces.set("solid", false);
      faces.add("coord", coordinate(s));
      if (!s.colours.empty()) faces.add("color", std::move(Node("Color").set("color", Colours{s.colours})));
      if (!s.normals.empty())
        faces.add("normal", std::move(Node("Normal").set("vector", Vec3s{s.normals, 3})));
      return faces;
    }
    case Shape::Kind::elevation_grid:
      return std::move(Node("ElevationGrid")
                           .set("xDimension", Number{static_cast<double>(s.grid.x_count), 0})
                           .set("zDimension", Number{static_cast<double>(s.grid.z_count), 0})
                           .set("xSpacing", Number{s.grid.x_spacing, 5})
                           .set("zSpacing", Number{s.grid.z_spacing, 5})
                           .set("height", Numbers{s.grid.heights, 4})
                           .set("solid", false));
    case Shape::Kind::lines: {
      Int32s index{{s.index.begin(), s.index.end()}};
      if (index.values.empty()) {  // one polyline through every point
        for (std::size_t i = 0; i < s.points.size(); ++i)
          index.values.push_back(static_cast<std::int32_t>(i));
        index.values.push_back(-1);
      }
      return std::move(
          Node("IndexedLineSet").set("coordIndex", std::move(index)).add("coord", coordinate(s)));
    }
  }
  return Node("Box");
}

// Transform > Shape > Appearance > Material, and the geometry.
Node shape_node(const Shape& s) {
  Node transform("Transform");
  if (s.translation != glm::dvec3{0}) transform.set("translation", Vec3{s.translation, 5});
  if (s.angle != 0) transform.set("rotation", Rotation{s.axis, s.angle});
  Node shape("Shape");
  shape.add("appearance", std::move(Node("Appearance").add("material", material(s))));
  shape.add("geometry", geometry(s));
  return std::move(transform.add("children", std::move(shape)));
}

std::string hanim_def(const std::string& name) { return "hanim_" + name; }

// Unit quaternions as SFRotations (axis, angle in [0, pi]); the identity as a turn of 0 about +X. Each is
// written in its place in the list, and a quaternion with w < 0 is multiplied by -1 (exactly its negation)
// rather than negated in a copy: returning a Rotation and copying it into the list, or negating a copy in
// place, read back through memory what had just been stored in halves, a stall (no store forwarding) a key.
Rotations axis_angles(const std::vector<glm::dquat>& quaternions) {
  Rotations out;
  out.values.resize(quaternions.size());
  for (std::size_t i = 0; i < quaternions.size(); ++i) {
    const glm::dquat& q = quaternions[i];
    const double sign = q.w < 0 ? -1.0 : 1.0;
    const glm::dvec3 v = glm::dvec3{q.x, q.y, q.z} * sign;
    const double s = glm::length(v);
    Rotation& r = out.values[i];
    if (s < 1e-12) {
      r.axis = {1, 0, 0};
      r.angle = 0;
    } else {
      r.axis = v / s;
      r.angle = 2 * std::atan2(s, q.w * sign);
    }
  }
  return out;
}

// The segment's shapes in one Transform at its joint's centre (each shape placed relative to it), then its
// sites (humanoid coordinates).
Node segment_node(const SegmentModel& segment, glm::dvec3 centre) {
  Node node("HAnimSegment", hanim_def(segment.name));
  node.set("name", segment.name);
  if (!segment.shapes.empty()) {
    Node at_joint("Transform");
    at_joint.set("translation", Vec3{centre, 5});
    for (Shape s : segment.shapes) {
      s.translation -= centre;
      at_joint.add("children", shape_node(s));
    }
    node.add("children", std::move(at_joint));
  }
  for (const SiteModel& site : segment.sites) {
    node.add("children", std::move(Node("HAnimSite", hanim_def(site.name))
                                       .set("name", site.name)
                                       .set("translation", Vec3{site.position, 5})));
  }
  return node;
}

// Each joint's skin points and weights (skinCoordIndex, skinCoordWeight), from the skin's per-point lists.
struct JointSkin {
  std::vector<std::int32_t> index;
  std::vector<double> weight;
};
std::vector<JointSkin> joint_skins(const HumanoidModel& h) {
  std::vector<JointSkin> skins(h.joints.size());
  for (std::size_t p = 0; p < h.skin.influences.size(); ++p) {
    for (const SkinInfluence& in : h.skin.influences[p]) {
      skins[in.joint].index.push_back(static_cast<std::int32_t>(p));
      skins[in.joint].weight.push_back(in.weight);
    }
  }
  return skins;
}

Node joint_node(const HumanoidModel& h, const std::vector<JointSkin>& skins, std::size_t i) {
  const JointModel& j = h.joints[i];
  Node node("HAnimJoint", hanim_def(j.name));
  node.set("name", j.name).set("center", Vec3{j.center, 5});
  if (!skins.empty() && !skins[i].index.empty()) {
    node.set("skinCoordIndex", Int32s{skins[i].index}).set("skinCoordWeight", Numbers{skins[i].weight, 4});
  }
  if (!j.segment.name.empty()) node.add("children", segment_node(j.segment, j.center));
  for (std::size_t c = 0; c < h.joints.size(); ++c) {
    if (h.joints[c].parent == static_cast<int>(i)) node.add("children", joint_node(h, skins, c));
  }
  return node;
}

// The box the skin stays in over the walk: its bind pose's, moved by every root translation, with half a
// metre to spare for the limbs' turns. X_ITE moves the skin on the GPU and culls a shape by its bounding
// box, which without this stays where the bind pose is (the figure vanished once the walker left it).
std::pair<glm::dvec3, glm::dvec3> skin_bounds(const SkinMesh& skin, const PositionTrack& root) {
  glm::dvec3 low{1e300}, high{-1e300}, move_low{0}, move_high{0};
  for (const glm::dvec3& p : skin.points) {
    low = glm::min(low, p);
    high = glm::max(high, p);
  }
  for (const glm::dvec3& t : root.value) {
    move_low = glm::min(move_low, t);
    move_high = glm::max(move_high, t);
  }
  return {low + move_low - glm::dvec3{0.5}, high + move_high + glm::dvec3{0.5}};
}

// The skin's coordinates and normals (DEF'd here, used by the mesh) and the mesh: one IndexedTriangleSet
// with a colour per point.
void add_skin(const SkinMesh& skin, const PositionTrack& root, Node& humanoid) {
  humanoid.add("skinCoord",
               std::move(Node("Coordinate", "hanim_skin_coord").set("point", Vec3s{skin.points, 4})));
  humanoid.add("skinNormal",
               std::move(Node("Normal", "hanim_skin_normal").set("vector", Vec3s{skin.normals, 3})));
  Node mesh("IndexedTriangleSet");
  mesh.set("index", Int32s{skin.triangles});
  mesh.add("color", std::move(Node("Color").set("color", Colours{skin.colours})));
  mesh.add("coord", Node::reference("Coordinate", "hanim_skin_coord"));
  mesh.add("normal", Node::reference("Normal", "hanim_skin_normal"));
  // A little shine so the body's curves read under the key light; the colours come from the points.
  Node material("Material");
  material.set("diffuseColor", Colour{glm::dvec3{0.8}})
      .set("specularColor", Colour{glm::dvec3{0.12}})
      .set("shininess", Number{0.12, 3});
  const auto [low, high] = skin_bounds(skin, root);
  Node shape("Shape");
  shape.set("bboxCenter", Vec3{(low + high) / 2.0, 3}).set("bboxSize", Vec3{high - low, 3});
  shape.add("appearance", std::move(Node("Appearance").add("material", std::move(material))));
  shape.add("geometry", std::move(mesh));
  humanoid.add("skin", std::move(shape));
}

// The skeleton, its skin (when it has one; `root` is the walk's root translation), then every joint,
// segment and site again by USE (in skeleton order).
Node humanoid_node(const HumanoidModel& h, const PositionTrack& root) {
  Node node("HAnimHumanoid", hanim_def(h.name));
  // HAnim 2.0 in X3D 4.0; X3D 3.3 carries ISO/IEC 19774:2006, humanoid version 1.0.
  node.set("name", h.name).set("version", std::string(h.names == NameSet::hanim_v2 ? "2.0" : "1.0"));
  node.set("info", Strings{{"authorName=stride", "humanoidVersion=1"}});
  node.add("skeleton", joint_node(h, joint_skins(h), 0));
  if (!h.skin.empty()) add_skin(h.skin, root, node);
  std::vector<Node> segments, sites;
  for (const JointModel& j : h.joints) {
    node.add("joints", Node::reference("HAnimJoint", hanim_def(j.name)));
    if (!j.segment.name.empty())
      segments.push_back(Node::reference("HAnimSegment", hanim_def(j.segment.name)));
    for (const SiteModel& site : j.segment.sites)
      sites.push_back(Node::reference("HAnimSite", hanim_def(site.name)));
  }
  for (Node& n : segments) node.add("segments", std::move(n));
  for (Node& n : sites) node.add("sites", std::move(n));
  return node;
}

Node group_node(const char* name, const std::vector<const Shape*>& shapes) {
  Node group("Group", name);
  for (const Shape* s : shapes) group.add("children", shape_node(*s));
  return group;
}

// WorldInfo, NavigationInfo, Background, the viewpoints and the light.
void environment(const Scene& scene, std::vector<Node>& nodes) {
  nodes.push_back(std::move(Node("WorldInfo")
                                .set("title", scene.title)
                                .set("info", Strings{{"Walk synthesised by stride; H-Anim humanoid driven by "
                                                      "interpolators."}})));
  nodes.push_back(
      std::move(Node("NavigationInfo").set("type", Strings{{"EXAMINE", "ANY"}}).set("headlight", false)));
  // Sky above, the ground's colour below the horizon: the ground plane fades into it with no edge.
  nodes.push_back(std::move(Node("Background")
                                .set("skyColor", Colours{{scene.sky_colour, scene.horizon_colour}})
                                .set("skyAngle", Numbers{{1.5708}, 4})
                                .set("groundColor", Colours{{scene.ground_colour, scene.ground_colour}})
                                .set("groundAngle", Numbers{{1.5708}, 4})));
  for (const ViewpointModel& v : scene.viewpoints) {
    nodes.push_back(std::move(Node("Viewpoint", v.name)
                                  .set("description", v.description)
                                  .set("position", Vec3{v.position, 4})
                                  .set("orientation", Rotation{v.axis, v.angle})
                                  .set("fieldOfView", Number{v.field_of_view, 6})
                                  .set("centerOfRotation", Vec3{v.center_of_rotation, 4})));
  }
  for (const Scene::Light& light : scene.lights) {
    nodes.push_back(std::move(Node("DirectionalLight")
                                  .set("direction", Vec3{glm::normalize(light.direction), 4})
                                  .set("intensity", Number{light.intensity, 3})
                                  .set("ambientIntensity", Number{light.ambient, 3})));
  }
}

// The terrain (always), the footstep markers (when there are any), the pelvis path (when there is one).
void shape_groups(const Scene& scene, std::vector<Node>& nodes) {
  std::vector<const Shape*> terrain, markers;
  for (const Shape& s : scene.terrain) terrain.push_back(&s);
  for (const Shape& s : scene.markers) markers.push_back(&s);
  nodes.push_back(group_node("terrain", terrain));
  if (!markers.empty()) nodes.push_back(group_node("footstep_markers", markers));
  if (scene.pelvis_path) nodes.push_back(group_node("pelvis_path", {&*scene.pelvis_path}));
}

// The clock, the start sensor when it does not loop, the interpolators and their routes.
void animation(const Scene& scene, Document& doc) {
  const Timelines& t = scene.timelines;
  doc.nodes.push_back(std::move(
      Node("TimeSensor", "walk_clock").set("cycleInterval", Number{t.duration, 6}).set("loop", scene.loop)));
  if (!scene.loop) {
    doc.nodes.push_back(
        std::move(Node("ProximitySensor", "walk_start").set("size", Vec3{glm::dvec3{100000}, 5})));
    doc.routes.push_back({"walk_start", "enterTime", "walk_clock", "startTime"});
  }
  // The following viewpoint's position and centre of rotation.
  const std::pair<const PositionTrack*, const char*> follow[] = {{&scene.follow_position, "position"},
                                                                 {&scene.follow_centre, "centerOfRotation"}};
  for (const auto& [track, field] : follow) {
    if (track->key.empty()) continue;
    const std::string def = std::string("follow_") + field;
    doc.nodes.push_back(std::move(Node("PositionInterpolator", def)
                                      .set("key", Numbers{track->key, 8})
                                      .set("keyValue", Vec3s{track->value, 4})));
    doc.routes.push_back({"walk_clock", "fraction_changed", def, "set_fraction"});
    doc.routes.push_back({def, "value_changed", "follow", field});
  }
  // Round a path's corners it also turns to look at the walker.
  if (!scene.follow_orientation.key.empty()) {
    Rotations values = axis_angles(scene.follow_orientation.value);
    doc.nodes.push_back(std::move(Node("OrientationInterpolator", "follow_orientation")
                                      .set("key", Numbers{scene.follow_orientation.key, 8})
                                      .set("keyValue", std::move(values))));
    doc.routes.push_back({"walk_clock", "fraction_changed", "follow_orientation", "set_fraction"});
    doc.routes.push_back({"follow_orientation", "value_changed", "follow", "orientation"});
  }
  doc.nodes.push_back(std::move(Node("PositionInterpolator", "humanoid_root_translation")
                                    .set("key", Numbers{t.root.key, 8})
                                    .set("keyValue", Vec3s{t.root.value, 5})));
  doc.routes.push_back({"walk_clock", "fraction_changed", "humanoid_root_translation", "set_fraction"});
  doc.routes.push_back({"humanoid_root_translation", "value_changed", "hanim_humanoid_root", "translation"});
  for (const RotationTrack& track : t.rotations) {
    const std::string& joint = scene.humanoid.joint(track.joint).name;
    Rotations values = axis_angles(track.value);
    doc.nodes.push_back(std::move(Node("OrientationInterpolator", joint + "_rotation")
                                      .set("key", Numbers{track.key, 8})
                                      .set("keyValue", std::move(values))));
    doc.routes.push_back({"walk_clock", "fraction_changed", joint + "_rotation", "set_fraction"});
    doc.routes.push_back({joint + "_rotation", "value_changed", hanim_def(joint), "rotation"});
  }
}

// Renames node types through the tree; `rename` returns the new type or the old one.
template <class Rename>
void retype(Node& node, Rename&& rename) {
  node.type = rename(node);
  for (NodeField& field : node.children) {
    for (Node& child : field.nodes) retype(child, rename);
  }
}

void drop_field(Node& node, const std::string& name) {
  std::erase_if(node.fields, [&](const Field& f) { return f.name == name; });
}

template <class Change>
void visit_mutable(Node& node, Change&& change) {
  change(node);
  for (NodeField& field : node.children) {
    for (Node& child : field.nodes) visit_mutable(child, change);
  }
}

// The skin out of a humanoid: its three fields and the joints' weights (for the formats that draw no skin;
// write_scene gives them the rigid segments instead).
void drop_skin(Node& humanoid) {
  std::erase_if(humanoid.children, [](const NodeField& f) {
    return f.name == "skin" || f.name == "skinCoord" || f.name == "skinNormal";
  });
  visit_mutable(humanoid, [](Node& n) {
    drop_field(n, "skinCoordIndex");
    drop_field(n, "skinCoordWeight");
  });
}

}  // namespace

Document build_document(const Scene& scene) {
  Document doc;
  doc.version = scene.x3d_version;
  doc.component = scene.x3d_version == X3dVersion::v4_0 ? "HAnim" : "H-Anim";
  // The Web3D QA rules: the title meta names the file, the identifier is its address and ends with it.
  if (scene.file_name.empty()) {
    doc.meta = {{"title", scene.title}};
  } else {
    doc.meta = {{"title", scene.file_name}, {"description", scene.title}};
  }
  if (!scene.identifier.empty()) doc.meta.emplace_back("identifier", scene.identifier);
  doc.meta.emplace_back("generator", "stride exporter");
  environment(scene, doc.nodes);
  shape_groups(scene, doc.nodes);
  doc.nodes.push_back(humanoid_node(scene.humanoid, scene.timelines.root));
  animation(scene, doc);
  return doc;
}

Document for_vrml97(Document doc) {
  doc.hanim_1_1_protos = true;
  // VRML97's Viewpoint has no centerOfRotation: its interpolator and routes go too.
  std::erase_if(doc.nodes, [](const Node& n) { return n.def == "follow_centerOfRotation"; });
  std::erase_if(doc.routes, [](const Route& r) {
    return r.to_field == "centerOfRotation" || r.to_node == "follow_centerOfRotation";
  });
  for (Node& node : doc.nodes) {
    if (node.type == "WorldInfo") node.field("info")->value = Strings{{"Walk synthesised by stride"}};
    if (node.type == "Viewpoint") drop_field(node, "centerOfRotation");  // an X3D field, not VRML97's
    if (node.type != "HAnimHumanoid") continue;
    drop_skin(node);
    node.field("version")->value = std::string("1.1");
    node.field("info")->value = Strings{{"authorName=stride"}};
    for (NodeField& field : node.children) {
      if (field.name == "skeleton") field.name = "humanoidBody";
    }
    retype(node, [](const Node& n) { return n.type.rfind("HAnim", 0) == 0 ? n.type.substr(5) : n.type; });
  }
  return doc;
}

// X3DOM's core build has no ElevationGrid (it draws nothing there): the same surface as an IndexedFaceSet, the
// grid's points with each cell split along the diagonal from its point (i, j) to (i + 1, j + 1), which is the
// field's own triangle split (scene.cpp, field_grid), wound counter-clockwise seen from above so that the
// normals point up as the ElevationGrid's do.
Node elevation_grid_as_faces(const Node& grid) {
  const auto number = [&](const char* name) { return std::get<Number>(grid.field(name)->value).value; };
  const auto x_count = static_cast<std::int32_t>(number("xDimension"));
  const auto z_count = static_cast<std::int32_t>(number("zDimension"));
  const std::vector<double>& heights = std::get<Numbers>(grid.field("height")->value).values;
  Vec3s points{{}, 5};
  for (std::int32_t j = 0; j < z_count; ++j)
    for (std::int32_t i = 0; i < x_count; ++i)
      points.values.push_back({i * number("xSpacing"), heights[i + j * x_count], j * number("zSpacing")});
  Int32s index;
  for (std::int32_t j = 0; j + 1 < z_count; ++j)
    for (std::int32_t i = 0; i + 1 < x_count; ++i) {
      const std::int32_t here = i + j * x_count, next_x = here + 1, next_z = here + x_count,
                         across = next_z + 1;
      index.values.insert(index.values.end(), {here, next_z, across, -1, here, across, next_x, -1});
    }
  Node faces("IndexedFaceSet", grid.def);
  faces.set("coordIndex", std::move(index)).set("solid", false);
  faces.add("coord", std::move(Node("Coordinate").set("point", std::move(points))));
  return faces;
}

Document for_x3dom(Document doc) {
  for (Node& node : doc.nodes) {
    visit_mutable(node, [](Node& n) {
      if (n.type == "ElevationGrid") n = elevation_grid_as_faces(n);
    });
  }
  for (Node& node : doc.nodes) {
    if (node.type != "HAnimHumanoid") continue;
    drop_skin(node);
    // The humanoid becomes a Group holding the skeleton; its name, version, info and USE lists go.
    Node group("Group", node.def);
    for (NodeField& field : node.children) {
      if (field.name == "skeleton") group.children.push_back({"children", std::move(field.nodes)});
    }
    retype(group, [](Node& n) {
      drop_field(n, "name");
      if (n.type == "HAnimJoint" || n.type == "HAnimSite") return std::string("Transform");
      if (n.type == "HAnimSegment") return std::string("Group");
      return n.type;
    });
    node = std::move(group);
  }
  // X3DOM decodes every colour as sRGB, lights in linear space and encodes the result again by default
  // (gammaCorrectionDefault "linear"), which washes the scene out next to view3dscene and X_ITE, which light
  // the encoded colours as X3D's Phong lighting model says. Its own Environment node turns that off.
  Node environment("Environment");
  environment.set("gammaCorrectionDefault", std::string("none"));
  doc.nodes.insert(doc.nodes.begin(), std::move(environment));
  return doc;
}

}  // namespace stride::x3d::tree
