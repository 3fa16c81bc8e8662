#pragma once
// libxml2 helpers for tests that read a written scene back (tests/x3d, and tests/cli includes it too).

#include <libxml/parser.h>
#include <libxml/tree.h>

#include <string>
#include <vector>

namespace stride::x3d::testing {

// The attribute's value, or "" when the element has none.
inline std::string attribute(xmlNodePtr node, const char* name) {
  xmlChar* v = xmlGetProp(node, reinterpret_cast<const xmlChar*>(name));
  if (!v) return {};
  std::string s = reinterpret_cast<const char*>(v);
  xmlFree(v);
  return s;
}

// The x (across the walk) of each Box size under the X3D scene's Group DEF "terrain", in document order: the
// terrain's boxes, then the ground.
inline std::vector<double> terrain_box_widths(const std::string& x3d) {
  std::vector<double> widths;
  xmlDocPtr doc =
      xmlReadMemory(x3d.data(), static_cast<int>(x3d.size()), "scene.x3d", nullptr, XML_PARSE_NONET);
  if (!doc) return widths;
  const auto visit = [&](auto&& self, xmlNodePtr node, bool in_terrain) -> void {
    for (xmlNodePtr n = node; n; n = n->next) {
      if (n->type != XML_ELEMENT_NODE) continue;
      const std::string name = reinterpret_cast<const char*>(n->name);
      const bool inside = in_terrain || (name == "Group" && attribute(n, "DEF") == "terrain");
      if (inside && name == "Box") widths.push_back(std::stod(attribute(n, "size")));
      self(self, n->children, inside);
    }
  };
  visit(visit, xmlDocGetRootElement(doc), false);
  xmlFreeDoc(doc);
  return widths;
}

}  // namespace stride::x3d::testing
