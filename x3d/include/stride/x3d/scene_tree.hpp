#pragma once
// The scene as a tree of X3D nodes, built once and then encoded: writers.hpp's XML encoder (X3D, and the
// scene inside the HTML pages) and classic encoder (VRML97) walk the same tree, as Castle Game Engine saves
// XML and classic VRML from one node graph. The formats that need other node types get a transformation of
// the tree, not a walker of their own:
//   for_vrml97   HAnim nodes -> the H-Anim 1.1 PROTO instances (Humanoid, Joint, Segment, Site), the
//                skeleton field -> humanoidBody, humanoid version 1.1
//   for_x3dom    HAnim nodes -> Transform / Group with the same DEF names (X3DOM's core has no HAnim), and
//                an ElevationGrid -> an IndexedFaceSet of the same triangles (nor has it an ElevationGrid)
// Both drop a skin (neither draws one; write_scene gives those formats the rigid segments).
//
// A Node has a type, a DEF name or a USE reference, value fields (name and a typed value, in the order they
// are written) and child nodes grouped by the field that holds them (its containerField: "children",
// "geometry", "skeleton" ...). Numbers carry the decimals they are written with, so both encodings print the
// same digits.
#include <cstdint>
#include <glm/vec3.hpp>
#include <string>
#include <variant>
#include <vector>

#include "stride/x3d/scene.hpp"

namespace stride::x3d::tree {

struct Number {  // SFFloat / SFTime
  double value = 0;
  int decimals = 5;
};
struct Vec3 {  // SFVec3f
  glm::dvec3 value{0};
  int decimals = 5;
};
struct Rotation {  // SFRotation: axis and angle (rad), 6 decimals each
  glm::dvec3 axis{0, 0, 1};
  double angle = 0;
};
struct Colour {  // SFColor, 3 decimals
  glm::dvec3 rgb{0};
};
struct Strings {  // MFString
  std::vector<std::string> values;
};
struct Numbers {  // MFFloat
  std::vector<double> values;
  int decimals = 5;
};
struct Int32s {  // MFInt32
  std::vector<std::int32_t> values;
};
struct Vec3s {  // MFVec3f
  std::vector<glm::dvec3> values;
  int decimals = 5;
};
struct Rotations {  // MFRotation
  std::vector<Rotation> values;
};
struct Colours {  // MFColor
  std::vector<glm::dvec3> values;
};
// bool is SFBool, std::string SFString.
using Value = std::variant<bool, std::string, Number, Vec3, Rotation, Colour, Strings, Numbers, Int32s, Vec3s,
                           Rotations, Colours>;

struct Field {
  std::string name;
  Value value;
};

struct Node;
struct NodeField {   // child nodes held by one field of their parent
  std::string name;  // "children", "geometry", "skeleton", ...
  std::vector<Node> nodes;
};

struct Node {
  std::string type;  // "Transform", "HAnimJoint", ...
  std::string def;   // DEF name, or empty
  std::string use;   // USE reference (then nothing else is set), or empty
  std::vector<Field> fields;
  std::vector<NodeField> children;  // in the order they are written

  Node() = default;
  explicit Node(std::string type_name, std::string def_name = {})
      : type(std::move(type_name)), def(std::move(def_name)) {}
  static Node reference(std::string type_name, std::string def_name);  // a USE node

  Node& set(std::string name, Value value);         // appends a value field
  Node& add(const std::string& field, Node child);  // appends to that node field (made when missing)
  const Field* field(const std::string& name) const;
  Field* field(const std::string& name);
  const NodeField* child_field(const std::string& name) const;
};

struct Route {
  std::string from_node, from_field, to_node, to_field;  // X3D field names ("translation")
};

struct Document {
  X3dVersion version = X3dVersion::v3_3;
  std::string component;  // the profile Immersive's extra component, level 1 ("H-Anim", "HAnim")
  std::vector<std::pair<std::string, std::string>> meta;  // head meta name / content
  std::vector<Node> nodes;                                // the Scene's nodes, in order
  std::vector<Route> routes;                              // after the nodes
  bool hanim_1_1_protos = false;  // VRML97: the file declares the H-Anim 1.1 PROTOs before the nodes
};

// The scene as X3D nodes (the version's names and component).
Document build_document(const Scene& scene);
// The same scene for VRML97 with the H-Anim 1.1 PROTOs, and for X3DOM's core (see above).
Document for_vrml97(Document document);
Document for_x3dom(Document document);

// Every node of the tree, parents before children (the document's top-level nodes in order).
template <class Visit>
void visit(const Node& node, Visit&& visit_node) {
  visit_node(node);
  for (const NodeField& field : node.children) {
    for (const Node& child : field.nodes) visit(child, visit_node);
  }
}

}  // namespace stride::x3d::tree
