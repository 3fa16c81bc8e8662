// VRML97 writer: the scene tree (scene_tree.hpp) for VRML97, in the classic encoding, with the H-Anim 1.1
// PROTOs declared in the file.
#include <algorithm>
#include <sstream>

#include "stride/x3d/writers.hpp"
#include "writer_common.hpp"

namespace stride::x3d {

namespace {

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

// A field value as VRML97 writes it, appended to `out`: TRUE / FALSE, quoted strings, lists in brackets.
void append_value(std::string& out, const tree::Value& value) {
  if (const bool* b = std::get_if<bool>(&value)) {
    out += *b ? "TRUE" : "FALSE";
  } else if (const std::string* s = std::get_if<std::string>(&value)) {
    out += detail::quoted(*s);
  } else if (const tree::Strings* list = std::get_if<tree::Strings>(&value)) {
    out += '[';
    for (const std::string& item : list->values) (out += ' ') += detail::quoted(item);
    out += " ]";
  } else if (detail::is_list(value)) {
    out += "[ ";
    detail::append_number_text(out, value);
    out += " ]";
  } else {
    detail::append_number_text(out, value);
  }
}

bool is_index_list(const tree::Field& f) { return std::holds_alternative<tree::Int32s>(f.value); }

// The classic encoding, laid out for reading:
// - a node without child nodes and with at most one list goes on one line ("Box { size 1 2 3 }"); others
//   (the interpolators' key and keyValue, nodes holding nodes) one field a line;
// - index lists come after the other fields and the nodes, after the coordinates they index;
// - a list of USE references goes on one line; a field holding one node writes it without brackets, except
//   in the H-Anim PROTO nodes, whose node lists keep theirs as the H-Anim 1.1 examples write them;
// - a Group holding only children opens them on its own line ("DEF terrain Group { children [").
class ClassicEncoder {
 public:
  explicit ClassicEncoder(std::string& out) : out_(out) {}

  void node(const tree::Node& n, const std::string& prefix) {
    const std::string head = prefix + (n.def.empty() ? "" : "DEF " + n.def + " ") + n.type;
    if (one_line(n)) {
      indent();
      out_ += head;
      out_ += " {";
      for (const tree::Field& f : n.fields) {
        ((out_ += ' ') += f.name) += ' ';
        append_value(out_, f.value);
      }
      out_ += " }\n";
    } else if (n.type == "Group" && n.fields.empty() && n.children.size() == 1 &&
               n.children.front().name == "children") {
      open(head + " { children [");
      for (const tree::Node& child : n.children.front().nodes) node(child, "");
      close("] }");
    } else {
      open(head + " {");
      for (const tree::Field& f : n.fields) {
        if (!is_index_list(f)) field_line(f);
      }
      for (const tree::NodeField& field : n.children) node_field(n, field);
      for (const tree::Field& f : n.fields) {
        if (is_index_list(f)) field_line(f);
      }
      close();
    }
  }

  void document(const tree::Document& doc, const std::string& title) {
    out_ += "#VRML V2.0 utf8\n";
    out_ +=
        "# " + title + "\n# Written by stride: an H-Anim 1.1 humanoid walking, driven by interpolators.\n\n";
    if (doc.hanim_1_1_protos) (out_ += hanim_protos) += '\n';
    for (const tree::Node& n : doc.nodes) node(n, "");
    for (const tree::Route& r : doc.routes) {
      const std::string to = r.to_field.rfind("set_", 0) == 0 ? r.to_field : "set_" + r.to_field;
      line("ROUTE " + r.from_node + "." + r.from_field + " TO " + r.to_node + "." + to);
    }
  }

 private:
  static bool one_line(const tree::Node& n) {
    const auto lists = std::count_if(n.fields.begin(), n.fields.end(),
                                     [](const tree::Field& f) { return detail::is_list(f.value); });
    return n.children.empty() && lists <= 1;
  }
  static bool hanim_proto(const std::string& type) {
    return type == "Humanoid" || type == "Joint" || type == "Segment" || type == "Site";
  }

  void node_field(const tree::Node& parent, const tree::NodeField& field) {
    const bool references = std::all_of(field.nodes.begin(), field.nodes.end(),
                                        [](const tree::Node& n) { return !n.use.empty(); });
    if (references) {
      std::string text = field.name + " [";
      for (const tree::Node& n : field.nodes) text += " USE " + n.use;
      line(text + " ]");
    } else if (field.nodes.size() == 1 && !hanim_proto(parent.type)) {
      node(field.nodes.front(), field.name + " ");
    } else {
      open(field.name + " [");
      for (const tree::Node& n : field.nodes) node(n, "");
      close("]");
    }
  }

  void indent() { out_.append(static_cast<std::size_t>(2 * depth_), ' '); }
  void line(const std::string& text) {
    indent();
    (out_ += text) += '\n';
  }
  // "name value" on a line of its own, the value appended in place (a key list is some 100 kB).
  void field_line(const tree::Field& f) {
    indent();
    (out_ += f.name) += ' ';
    append_value(out_, f.value);
    out_ += '\n';
  }
  void open(const std::string& text) {
    line(text);
    ++depth_;
  }
  void close(const std::string& text = "}") {
    --depth_;
    line(text);
  }

  std::string& out_;
  int depth_ = 0;
};

}  // namespace

namespace detail {
std::string vrml_text(const Scene& scene) {
  std::string text;
  text.reserve(expected_bytes(scene));
  ClassicEncoder(text).document(tree::for_vrml97(tree::build_document(scene)), scene.title);
  return text;
}
}  // namespace detail

stride::Status write_vrml(std::ostream& out, const Scene& scene) {
  return detail::put(out, detail::vrml_text(scene));
}

}  // namespace stride::x3d
