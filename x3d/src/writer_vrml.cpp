// VRML97 writer with the H-Anim 1.1 PROTOs declared in the file.
#include <sstream>

#include "stride/x3d/writers.hpp"
#include "writer_common.hpp"

namespace stride::x3d {

namespace {

using detail::colour;
using detail::rotation;
using detail::vec;

// VRML string literal: quotes and backslashes escaped, control characters dropped.
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) >= 0x20) out += c;
  }
  return out + "\"";
}

// The H-Anim 1.1 node PROTOs (field lists of the H-Anim 1.1 specification's Humanoid, Joint, Segment, Site).
constexpr const char* hanim_protos = R"(PROTO Joint [
  exposedField SFVec3f center 0 0 0
  exposedField MFNode children []
  exposedField MFFloat llimit []
  exposedField SFRotation limitOrientation 0 0 1 0
  exposedField SFString name ""
  exposedField SFRotation rotation 0 0 1 0
  exposedField SFVec3f scale 1 1 1
  exposedField SFRotation scaleOrientation 0 0 1 0
  exposedField MFInt32 skinCoordIndex []
  exposedField MFFloat skinCoordWeight []
  exposedField MFFloat stiffness [0 0 0]
  exposedField SFVec3f translation 0 0 0
  exposedField MFFloat ulimit []
  eventIn MFNode addChildren
  eventIn MFNode removeChildren
] {
  Transform {
    center IS center
    children IS children
    rotation IS rotation
    scale IS scale
    scaleOrientation IS scaleOrientation
    translation IS translation
    addChildren IS addChildren
    removeChildren IS removeChildren
  }
}
PROTO Segment [
  field SFVec3f bboxCenter 0 0 0
  field SFVec3f bboxSize -1 -1 -1
  exposedField SFVec3f centerOfMass 0 0 0
  exposedField MFNode children []
  exposedField SFNode coord NULL
  exposedField MFNode displacers []
  exposedField SFFloat mass 0
  exposedField MFFloat momentsOfInertia [0 0 0 0 0 0 0 0 0]
  exposedField SFString name ""
  eventIn MFNode addChildren
  eventIn MFNode removeChildren
] {
  Group {
    addChildren IS addChildren
    bboxCenter IS bboxCenter
    bboxSize IS bboxSize
    children IS children
    removeChildren IS removeChildren
  }
}
PROTO Site [
  exposedField SFVec3f center 0 0 0
  exposedField MFNode children []
  exposedField SFString name ""
  exposedField SFRotation rotation 0 0 1 0
  exposedField SFVec3f scale 1 1 1
  exposedField SFRotation scaleOrientation 0 0 1 0
  exposedField SFVec3f translation 0 0 0
  eventIn MFNode addChildren
  eventIn MFNode removeChildren
] {
  Transform {
    addChildren IS addChildren
    center IS center
    children IS children
    removeChildren IS removeChildren
    rotation IS rotation
    scale IS scale
    scaleOrientation IS scaleOrientation
    translation IS translation
  }
}
PROTO Humanoid [
  field SFVec3f bboxCenter 0 0 0
  field SFVec3f bboxSize -1 -1 -1
  exposedField SFVec3f center 0 0 0
  exposedField MFNode humanoidBody []
  exposedField MFString info []
  exposedField MFNode joints []
  exposedField SFString name ""
  exposedField SFRotation rotation 0 0 1 0
  exposedField SFVec3f scale 1 1 1
  exposedField SFRotation scaleOrientation 0 0 1 0
  exposedField MFNode segments []
  exposedField MFNode sites []
  exposedField SFVec3f translation 0 0 0
  exposedField SFString version "1.1"
  exposedField MFNode viewpoints []
] {
  Transform {
    bboxCenter IS bboxCenter
    bboxSize IS bboxSize
    center IS center
    rotation IS rotation
    scale IS scale
    scaleOrientation IS scaleOrientation
    translation IS translation
    children [
      Group { children IS viewpoints }
      Group { children IS humanoidBody }
    ]
  }
}
)";

class Vrml {
 public:
  explicit Vrml(std::ostream& out) : out_(out) {}

  void line(const std::string& text) {
    out_ << std::string(static_cast<std::size_t>(2 * depth_), ' ') << text << '\n';
  }
  void open(const std::string& text) {
    line(text);
    ++depth_;
  }
  void close(const std::string& text = "}") {
    --depth_;
    line(text);
  }

  void shape(const SceneShape& s) {
    open("Transform {");
    if (s.translation != glm::dvec3{0}) line("translation " + vec(s.translation));
    if (s.angle != 0) line("rotation " + rotation(s.axis, s.angle));
    open("children Shape {");
    open("appearance Appearance {");
    std::string material = "material Material { ";
    if (s.kind == SceneShape::Kind::lines) {
      material += "diffuseColor 0 0 0 emissiveColor " + colour(s.colour);
    } else {
      material += "diffuseColor " + colour(s.colour);
    }
    if (s.transparency > 0) material += " transparency " + format_number(s.transparency, 3);
    line(material + " }");
    close();
    switch (s.kind) {
      case SceneShape::Kind::box:
        line("geometry Box { size " + vec(s.size) + " }");
        break;
      case SceneShape::Kind::cylinder:
        line("geometry Cylinder { radius " + format_number(s.radius, 5) + " height " +
             format_number(s.height, 5) + " }");
        break;
      case SceneShape::Kind::sphere:
        line("geometry Sphere { radius " + format_number(s.radius, 5) + " }");
        break;
      case SceneShape::Kind::faces: {
        open("geometry IndexedFaceSet {");
        line("solid FALSE");
        points(s);
        line("coordIndex [ " + detail::face_index(s) + " ]");
        close();
        break;
      }
      case SceneShape::Kind::lines: {
        open("geometry IndexedLineSet {");
        points(s);
        line("coordIndex [ " + detail::polyline_index(s) + " ]");
        close();
        break;
      }
    }
    close();
    close();
  }
  void points(const SceneShape& s) { line("coord Coordinate { point [ " + detail::point_list(s) + " ] }"); }

  void joint(const HumanoidModel& h, std::size_t i) {
    const JointModel& j = h.joints[i];
    open("DEF hanim_" + j.name + " Joint {");
    line("name " + quoted(j.name));
    line("center " + vec(j.center));
    open("children [");
    if (!j.segment.name.empty()) {
      open("DEF hanim_" + j.segment.name + " Segment {");
      line("name " + quoted(j.segment.name));
      open("children [");
      for (const Primitive& p : j.segment.shapes) shape(detail::shape_of(p));
      for (const SiteModel& site : j.segment.sites) {
        line("DEF hanim_" + site.name + " Site { name " + quoted(site.name) + " translation " +
             vec(site.position) + " }");
      }
      close("]");
      close();
    }
    for (std::size_t c = 0; c < h.joints.size(); ++c) {
      if (h.joints[c].parent == static_cast<int>(i)) joint(h, c);
    }
    close("]");
    close();
  }

  void humanoid(const HumanoidModel& h) {
    open("DEF hanim_" + h.name + " Humanoid {");
    line("name " + quoted(h.name));
    line("version \"1.1\"");
    line("info [ \"authorName=stride\" ]");
    open("humanoidBody [");
    joint(h, 0);
    close("]");
    const detail::HumanoidUses uses = detail::humanoid_uses(h);
    auto use_list = [](const std::vector<std::string>& names) {
      std::string text;
      for (const std::string& name : names) text += " USE " + name;
      return text + " ]";
    };
    line("joints [" + use_list(uses.joints));
    line("segments [" + use_list(uses.segments));
    line("sites [" + use_list(uses.sites));
    close();
  }

  void animation(const Scene& scene) {
    const Timelines& t = scene.timelines;
    line("DEF walk_clock TimeSensor { cycleInterval " + format_number(t.duration, 6) + " loop " +
         (scene.loop ? "TRUE" : "FALSE") + " }");
    if (!scene.loop) line("DEF walk_start ProximitySensor { size 100000 100000 100000 }");
    for (const detail::InterpolatorText& i : detail::interpolators(scene)) {
      open("DEF " + i.name + (i.position ? " PositionInterpolator {" : " OrientationInterpolator {"));
      line("key [ " + i.key + " ]");
      line("keyValue [ " + i.key_value + " ]");
      close();
    }
    for (const detail::RouteText& r : detail::routes(scene)) {
      line("ROUTE " + r.from_node + "." + r.from_field + " TO " + r.to_node + "." +
           detail::vrml_to_field(r.to_field));
    }
  }

  void scene(const Scene& s) {
    out_ << "#VRML V2.0 utf8\n";
    out_ << "# " << s.title
         << "\n# Written by stride: an H-Anim 1.1 humanoid walking, driven by interpolators.\n\n";
    out_ << hanim_protos << '\n';
    line("WorldInfo { title " + quoted(s.title) + " info [ \"Walk synthesised by stride\" ] }");
    line("NavigationInfo { type [ \"EXAMINE\" \"ANY\" ] }");
    line("Background { skyColor [ " + colour(s.sky_colour) + " ] }");
    for (const ViewpointModel& v : s.viewpoints) {
      line("DEF " + v.name + " Viewpoint { description " + quoted(v.description) + " position " +
           vec(v.position, 4) + " orientation " + rotation(v.axis, v.angle) + " fieldOfView " +
           format_number(v.field_of_view, 6) + " }");
    }
    line("DirectionalLight { direction " + vec(s.light_direction, 4) +
         " intensity 0.8 ambientIntensity 0.3 }");
    for (const detail::ShapeGroup& group : detail::shape_groups(s)) {
      open(std::string("DEF ") + group.name + " Group { children [");
      for (const SceneShape* shape_ : group.shapes) shape(*shape_);
      close("] }");
    }
    humanoid(s.humanoid);
    animation(s);
  }

 private:
  std::ostream& out_;
  int depth_ = 0;
};

}  // namespace

stride::Status write_vrml(std::ostream& out, const Scene& scene) {
  std::ostringstream text;
  Vrml(text).scene(scene);
  return detail::put(out, text.str());
}

}  // namespace stride::x3d
