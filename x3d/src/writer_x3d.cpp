// X3D XML writer and the two HTML pages, through libxml2's xmlTextWriter.
#include <libxml/xmlwriter.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>

#include "stride/x3d/writers.hpp"
#include "writer_common.hpp"

namespace stride::x3d {

std::string format_number(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  std::string s = text;
  if (s.find('.') != std::string::npos) {
    while (!s.empty() && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
  }
  if (s == "-0" || s.empty()) return "0";
  return s;
}

namespace {

using detail::colour;
using detail::put;
using detail::rotation;
using detail::vec;
using detail::write_error;

// An XML document built in memory with xmlTextWriter. Every call records the first failure.
class XmlOut {
 public:
  explicit XmlOut(bool full_end_tags) : full_end_(full_end_tags) {
    buffer_ = xmlBufferCreate();
    if (buffer_) writer_ = xmlNewTextWriterMemory(buffer_, 0);
    ok_ = writer_ != nullptr;
    if (ok_) {
      xmlTextWriterSetIndent(writer_, 1);
      xmlTextWriterSetIndentString(writer_, reinterpret_cast<const xmlChar*>(" "));
    }
  }
  ~XmlOut() {
    if (writer_) xmlFreeTextWriter(writer_);
    if (buffer_) xmlBufferFree(buffer_);
  }
  XmlOut(const XmlOut&) = delete;
  XmlOut& operator=(const XmlOut&) = delete;

  void check(int rc) {
    if (rc < 0) ok_ = false;
  }
  static const xmlChar* x(const char* s) { return reinterpret_cast<const xmlChar*>(s); }
  void start_document() {
    if (ok_) check(xmlTextWriterStartDocument(writer_, "1.0", "UTF-8", nullptr));
  }
  void doctype(const char* name, const char* public_id, const char* system_id) {
    if (ok_) check(xmlTextWriterWriteDTD(writer_, x(name), x(public_id), x(system_id), nullptr));
  }
  void start(const char* name) {
    if (ok_) check(xmlTextWriterStartElement(writer_, x(name)));
  }
  void attr(const char* name, const std::string& value) {
    if (ok_) check(xmlTextWriterWriteAttribute(writer_, x(name), x(value.c_str())));
  }
  void text(const std::string& value) {
    if (ok_) check(xmlTextWriterWriteString(writer_, x(value.c_str())));
  }
  void raw(const std::string& value) {
    if (ok_) check(xmlTextWriterWriteRaw(writer_, x(value.c_str())));
  }
  void end() {
    if (ok_) check(full_end_ ? xmlTextWriterFullEndElement(writer_) : xmlTextWriterEndElement(writer_));
  }
  void end_short() {  // for HTML void elements
    if (ok_) check(xmlTextWriterEndElement(writer_));
  }
  // Finishes the document and returns its text, or nothing on failure.
  std::optional<std::string> finish() {
    if (ok_) check(xmlTextWriterEndDocument(writer_));
    if (ok_) check(xmlTextWriterFlush(writer_));
    if (!ok_) return std::nullopt;
    return std::string(reinterpret_cast<const char*>(xmlBufferContent(buffer_)),
                       static_cast<std::size_t>(xmlBufferLength(buffer_)));
  }

 private:
  xmlBufferPtr buffer_ = nullptr;
  xmlTextWriterPtr writer_ = nullptr;
  bool full_end_ = false;
  bool ok_ = false;
};

enum class Dialect { x3d33, x3d40, x3dom };

struct Emitter {
  XmlOut& out;
  Dialect dialect;
  bool hanim() const { return dialect != Dialect::x3dom; }

  void shape(const SceneShape& s) {
    out.start("Transform");
    if (s.translation != glm::dvec3{0}) out.attr("translation", vec(s.translation));
    if (s.angle != 0) out.attr("rotation", rotation(s.axis, s.angle));
    out.start("Shape");
    out.start("Appearance");
    out.start("Material");
    if (s.kind == SceneShape::Kind::lines) {
      out.attr("diffuseColor", "0 0 0");
      out.attr("emissiveColor", colour(s.colour));
    } else {
      out.attr("diffuseColor", colour(s.colour));
    }
    if (s.transparency > 0) out.attr("transparency", format_number(s.transparency, 3));
    out.end();  // Material
    out.end();  // Appearance
    switch (s.kind) {
      case SceneShape::Kind::box:
        out.start("Box");
        out.attr("size", vec(s.size));
        out.end();
        break;
      case SceneShape::Kind::cylinder:
        out.start("Cylinder");
        out.attr("radius", format_number(s.radius, 5));
        out.attr("height", format_number(s.height, 5));
        out.end();
        break;
      case SceneShape::Kind::sphere:
        out.start("Sphere");
        out.attr("radius", format_number(s.radius, 5));
        out.end();
        break;
      case SceneShape::Kind::faces: {
        out.start("IndexedFaceSet");
        out.attr("coordIndex", detail::face_index(s));
        out.attr("solid", "false");
        points(s);
        out.end();
        break;
      }
      case SceneShape::Kind::lines: {
        out.start("IndexedLineSet");
        out.attr("coordIndex", detail::polyline_index(s));
        points(s);
        out.end();
        break;
      }
    }
    out.end();  // Shape
    out.end();  // Transform
  }
  void points(const SceneShape& s) {
    out.start("Coordinate");
    out.attr("point", detail::point_list(s));
    out.end();
  }

  void joint(const HumanoidModel& h, std::size_t i) {
    const JointModel& j = h.joints[i];
    out.start(hanim() ? "HAnimJoint" : "Transform");
    out.attr("DEF", "hanim_" + j.name);
    if (hanim()) out.attr("name", j.name);
    out.attr("center", vec(j.center));
    if (i == 0 && hanim()) out.attr("containerField", "skeleton");
    if (!j.segment.name.empty()) {
      out.start(hanim() ? "HAnimSegment" : "Group");
      out.attr("DEF", "hanim_" + j.segment.name);
      if (hanim()) out.attr("name", j.segment.name);
      for (const Primitive& p : j.segment.shapes) shape(detail::shape_of(p));
      for (const SiteModel& site : j.segment.sites) {
        out.start(hanim() ? "HAnimSite" : "Transform");
        out.attr("DEF", "hanim_" + site.name);
        if (hanim()) out.attr("name", site.name);
        out.attr("translation", vec(site.position));
        out.end();
      }
      out.end();
    }
    for (std::size_t c = 0; c < h.joints.size(); ++c) {
      if (h.joints[c].parent == static_cast<int>(i)) joint(h, c);
    }
    out.end();
  }

  void humanoid(const HumanoidModel& h) {
    if (!hanim()) {
      out.start("Group");
      out.attr("DEF", "hanim_" + h.name);
      joint(h, 0);
      out.end();
      return;
    }
    out.start("HAnimHumanoid");
    out.attr("DEF", "hanim_" + h.name);
    out.attr("name", h.name);
    out.attr("version", "2.0");
    out.attr("info", "\"authorName=stride\" \"humanoidVersion=1\"");
    joint(h, 0);
    const detail::HumanoidUses uses = detail::humanoid_uses(h);
    for (const std::string& name : uses.joints) use("HAnimJoint", name, "joints");
    for (const std::string& name : uses.segments) use("HAnimSegment", name, "segments");
    for (const std::string& name : uses.sites) use("HAnimSite", name, "sites");
    out.end();
  }

  void use(const char* element, const std::string& name, const char* container_field) {
    out.start(element);
    out.attr("USE", name);
    out.attr("containerField", container_field);
    out.end();
  }

  void animation(const Scene& scene) {
    const Timelines& t = scene.timelines;
    out.start("TimeSensor");
    out.attr("DEF", "walk_clock");
    out.attr("cycleInterval", format_number(t.duration, 6));
    out.attr("loop", scene.loop ? "true" : "false");
    out.end();
    if (!scene.loop) {
      out.start("ProximitySensor");
      out.attr("DEF", "walk_start");
      out.attr("size", "100000 100000 100000");
      out.end();
    }
    for (const detail::InterpolatorText& i : detail::interpolators(scene)) {
      out.start(i.position ? "PositionInterpolator" : "OrientationInterpolator");
      out.attr("DEF", i.name);
      out.attr("key", i.key);
      out.attr("keyValue", i.key_value);
      out.end();
    }
    for (const detail::RouteText& r : detail::routes(scene)) {
      out.start("ROUTE");
      out.attr("fromNode", r.from_node);
      out.attr("fromField", r.from_field);
      out.attr("toNode", r.to_node);
      out.attr("toField", r.to_field);
      out.end();
    }
  }

  void scene_body(const Scene& scene) {
    out.start("WorldInfo");
    out.attr("title", scene.title);
    out.attr("info", "\"Walk synthesised by stride; H-Anim humanoid driven by interpolators.\"");
    out.end();
    out.start("NavigationInfo");
    out.attr("type", "\"EXAMINE\" \"ANY\"");
    out.end();
    out.start("Background");
    out.attr("skyColor", colour(scene.sky_colour));
    out.end();
    for (const ViewpointModel& v : scene.viewpoints) {
      out.start("Viewpoint");
      out.attr("DEF", v.name);
      out.attr("description", v.description);
      out.attr("position", vec(v.position, 4));
      out.attr("orientation", rotation(v.axis, v.angle));
      out.attr("fieldOfView", format_number(v.field_of_view, 6));
      out.end();
    }
    out.start("DirectionalLight");
    out.attr("direction", vec(scene.light_direction, 4));
    out.attr("intensity", "0.8");
    out.attr("ambientIntensity", "0.3");
    out.end();
    for (const detail::ShapeGroup& group : detail::shape_groups(scene)) {
      out.start("Group");
      out.attr("DEF", group.name);
      for (const SceneShape* s : group.shapes) shape(*s);
      out.end();
    }
    humanoid(scene.humanoid);
    animation(scene);
  }
};

std::optional<std::string> x3d_document(const Scene& scene, const std::string& version) {
  const bool v4 = version == "4.0";
  XmlOut out(false);
  out.start_document();
  if (v4) {
    out.doctype("X3D", "ISO//Web3D//DTD X3D 4.0//EN", "https://www.web3d.org/specifications/x3d-4.0.dtd");
  } else {
    out.doctype("X3D", "ISO//Web3D//DTD X3D 3.3//EN", "http://www.web3d.org/specifications/x3d-3.3.dtd");
  }
  out.start("X3D");
  out.attr("profile", "Immersive");
  out.attr("version", v4 ? "4.0" : "3.3");
  out.attr("xmlns:xsd", "http://www.w3.org/2001/XMLSchema-instance");
  out.attr("xsd:noNamespaceSchemaLocation", v4 ? "https://www.web3d.org/specifications/x3d-4.0.xsd"
                                               : "http://www.web3d.org/specifications/x3d-3.3.xsd");
  out.start("head");
  out.start("component");
  out.attr("name", v4 ? "HAnim" : "H-Anim");
  out.attr("level", "1");
  out.end();
  out.start("meta");
  out.attr("name", "title");
  out.attr("content", scene.title);
  out.end();
  out.start("meta");
  out.attr("name", "generator");
  out.attr("content", "stride exporter");
  out.end();
  out.end();  // head
  out.start("Scene");
  Emitter emitter{out, v4 ? Dialect::x3d40 : Dialect::x3d33};
  emitter.scene_body(scene);
  out.end();  // Scene
  out.end();  // X3D
  return out.finish();
}

// The start of an HTML page: <html lang="en"><head>, the charset and the title.
void open_page(XmlOut& page, const std::string& title) {
  page.start("html");
  page.attr("lang", "en");
  page.start("head");
  page.start("meta");
  page.attr("charset", "utf-8");
  page.end_short();
  page.start("title");
  page.text(title);
  page.end();
}

void script_element(XmlOut& page, const std::string& src) {
  page.start("script");
  page.attr("type", "text/javascript");
  page.attr("src", src);
  page.text("");
  page.end();
}

// The page's style sheet, the end of its head, and the start of its body with the title as a heading.
void open_body(XmlOut& page, const std::string& title, const std::string& style) {
  page.start("style");
  page.text(style);
  page.end();
  page.end();  // head
  page.start("body");
  page.start("h1");
  page.text(title);
  page.end();
}

// Ends the body and the page and writes it to `out` after an HTML5 DOCTYPE (finish() adds no XML declaration
// since the document was never started with one).
stride::Status close_page(XmlOut& page, std::ostream& out, const char* failure) {
  page.end();  // body
  page.end();  // html
  auto text = page.finish();
  if (!text) return write_error(failure);
  return put(out, "<!DOCTYPE html>\n" + *text);
}

}  // namespace

stride::Status write_x3d(std::ostream& out, const Scene& scene, const std::string& x3d_version) {
  auto doc = x3d_document(scene, x3d_version);
  if (!doc) return write_error("libxml2 could not write the X3D document");
  return put(out, *doc);
}

stride::Status write_x3dom_page(std::ostream& out, const Scene& scene, const ExportOptions& options) {
  const std::string script = options.x3dom_script.empty() ? default_x3dom_script : options.x3dom_script;
  const std::string css = options.x3dom_css.empty() ? default_x3dom_css : options.x3dom_css;
  XmlOut page(true);
  open_page(page, scene.title);
  page.start("link");
  page.attr("rel", "stylesheet");
  page.attr("type", "text/css");
  page.attr("href", css);
  page.end_short();
  script_element(page, script);
  open_body(page, scene.title, "body { font-family: sans-serif; } x3d { border: 1px solid #888; }");
  page.start("x3d");
  page.attr("id", "stride_x3d");
  page.attr("width", "960px");
  page.attr("height", "540px");
  page.start("scene");
  Emitter emitter{page, Dialect::x3dom};
  emitter.scene_body(scene);
  page.end();  // scene
  page.end();  // x3d
  page.start("p");
  page.text(
      "Viewpoints: side view and three-quarter view (PgUp / PgDn). The skeleton is made of Transforms named "
      "after the H-Anim joints.");
  page.end();
  return close_page(page, out, "libxml2 could not write the X3DOM page");
}

stride::Status write_xite_page(std::ostream& out, const Scene& scene, const ExportOptions& options) {
  const std::string script = options.x_ite_script.empty() ? default_x_ite_script : options.x_ite_script;
  auto x3d = x3d_document(scene, options.x3d_version);
  if (!x3d) return write_error("libxml2 could not write the X3D document");
  XmlOut page(true);
  open_page(page, scene.title);
  script_element(page, script);
  open_body(
      page, scene.title,
      "body { font-family: sans-serif; } x3d-canvas { width: 960px; height: 540px; border: 1px solid #888; "
      "}");
  page.start("x3d-canvas");
  page.attr("id", "stride_canvas");
  page.text("");
  page.end();
  page.start("script");
  page.attr("type", "model/x3d+xml");
  page.attr("id", "stride_scene");
  page.raw("\n" + *x3d);
  page.end();
  page.start("script");
  page.attr("type", "text/javascript");
  page.raw(
      "\n(async function () {\n"
      "  const browser = X3D.getBrowser(\"#stride_canvas\");\n"
      "  const text = document.getElementById(\"stride_scene\").textContent.trim();\n"
      "  const scene = await browser.createX3DFromString(text);\n"
      "  await browser.replaceWorld(scene);\n"
      "  document.body.dataset.strideLoaded = \"true\";\n"
      "})();\n");
  page.end();
  return close_page(page, out, "libxml2 could not write the X_ITE page");
}

}  // namespace stride::x3d
