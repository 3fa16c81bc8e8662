// X3D XML writer and the two HTML pages, through libxml2's xmlTextWriter.
#include <libxml/xmlwriter.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>

#include "stride/x3d/writers.hpp"
#include "writer_common.hpp"

namespace stride::x3d {

std::string format_number(double value, int decimals) {
  std::string text;
  detail::append_number(text, value, decimals);
  return text;
}

namespace {

using detail::put;
using detail::write_error;

// An XML document built in memory with xmlTextWriter. Every call records the first failure.
class XmlOut {
 public:
  // `expected_bytes`: the text is reserved once at that size.
  explicit XmlOut(bool full_end_tags, std::size_t expected_bytes = 0) : full_end_(full_end_tags) {
    text_.reserve(expected_bytes);
    // libxml2 writes straight into text_ (its own memory buffer grows by copying, and the result would be
    // copied once more).
    xmlOutputBufferPtr output = xmlOutputBufferCreateIO(&XmlOut::append, &XmlOut::close, &text_, nullptr);
    if (output) writer_ = xmlNewTextWriter(output);  // owns `output` from here on
    ok_ = writer_ != nullptr;
    if (ok_) {
      xmlTextWriterSetIndent(writer_, 1);
      xmlTextWriterSetIndentString(writer_, reinterpret_cast<const xmlChar*>(" "));
    }
  }
  ~XmlOut() {
    if (writer_) xmlFreeTextWriter(writer_);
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
  // An attribute whose value needs no escaping (numbers), copied as it is.
  void raw_attr(const char* name, const std::string& value) {
    if (ok_) check(xmlTextWriterStartAttribute(writer_, x(name)));
    if (ok_) check(xmlTextWriterWriteRaw(writer_, x(value.c_str())));
    if (ok_) check(xmlTextWriterEndAttribute(writer_));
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
    if (writer_) xmlFreeTextWriter(writer_);
    writer_ = nullptr;
    if (!ok_) return std::nullopt;
    return std::move(text_);
  }

 private:
  static int append(void* text, const char* buffer, int length) {
    static_cast<std::string*>(text)->append(buffer, static_cast<std::size_t>(length));
    return length;
  }
  static int close(void*) { return 0; }
  std::string text_;
  xmlTextWriterPtr writer_ = nullptr;
  bool full_end_ = false;
  bool ok_ = false;
};

// The containerField a node takes when none is written (X3D's defaults for the node types used here).
const char* default_container(const std::string& type) {
  if (type == "Material") return "material";
  if (type == "Appearance") return "appearance";
  if (type == "Coordinate") return "coord";
  if (type == "Box" || type == "Cylinder" || type == "Sphere" || type == "IndexedFaceSet" ||
      type == "IndexedLineSet") {
    return "geometry";
  }
  return "children";
}

// An attribute's text: booleans "true" / "false", strings as they are, MFString as "a" "b".
std::string attribute_text(const tree::Value& value) {
  if (const bool* b = std::get_if<bool>(&value)) return *b ? "true" : "false";
  if (const std::string* s = std::get_if<std::string>(&value)) return *s;
  if (const tree::Strings* list = std::get_if<tree::Strings>(&value)) {
    std::string text;
    for (const std::string& s : list->values) text += (text.empty() ? "" : " ") + detail::quoted(s);
    return text;
  }
  return detail::number_text(value);
}

bool is_number(const tree::Value& value) {
  return !std::holds_alternative<bool>(value) && !std::holds_alternative<std::string>(value) &&
         !std::holds_alternative<tree::Strings>(value);
}

// The XML encoding: a node is an element named after its type, DEF or USE first, its value fields as
// attributes, containerField when its parent's field is not the type's default, its child nodes inside.
struct XmlEncoder {
  XmlOut& out;

  void node(const tree::Node& n, const std::string& container) {
    out.start(n.type.c_str());
    if (!n.use.empty()) out.attr("USE", n.use);
    if (!n.def.empty()) out.attr("DEF", n.def);
    for (const tree::Field& f : n.fields) {
      // Number text is digits, signs, points, spaces and commas: nothing to escape.
      if (is_number(f.value)) {
        out.raw_attr(f.name.c_str(), detail::number_text(f.value));
      } else {
        out.attr(f.name.c_str(), attribute_text(f.value));
      }
    }
    if (container != default_container(n.type)) out.attr("containerField", container);
    for (const tree::NodeField& field : n.children) {
      for (const tree::Node& child : field.nodes) node(child, field.name);
    }
    out.end();
  }

  void scene_nodes(const tree::Document& doc) {
    for (const tree::Node& n : doc.nodes) node(n, "children");
    for (const tree::Route& r : doc.routes) {
      out.start("ROUTE");
      out.attr("fromNode", r.from_node);
      out.attr("fromField", r.from_field);
      out.attr("toNode", r.to_node);
      out.attr("toField", r.to_field);
      out.end();
    }
  }
};

std::optional<std::string> x3d_document(const Scene& scene) {
  const tree::Document doc = tree::build_document(scene);
  const bool v4 = doc.version == X3dVersion::v4_0;
  XmlOut out(false, detail::expected_bytes(scene));
  out.start_document();
  if (v4) {
    out.doctype("X3D", "ISO//Web3D//DTD X3D 4.0//EN", "https://www.web3d.org/specifications/x3d-4.0.dtd");
  } else {
    out.doctype("X3D", "ISO//Web3D//DTD X3D 3.3//EN", "http://www.web3d.org/specifications/x3d-3.3.dtd");
  }
  out.start("X3D");
  out.attr("profile", "Immersive");
  out.attr("version", to_string(doc.version));
  out.attr("xmlns:xsd", "http://www.w3.org/2001/XMLSchema-instance");
  out.attr("xsd:noNamespaceSchemaLocation", v4 ? "https://www.web3d.org/specifications/x3d-4.0.xsd"
                                               : "http://www.web3d.org/specifications/x3d-3.3.xsd");
  out.start("head");
  out.start("component");
  out.attr("name", doc.component);
  out.attr("level", "1");
  out.end();
  for (const auto& [name, content] : doc.meta) {
    out.start("meta");
    out.attr("name", name);
    out.attr("content", content);
    out.end();
  }
  out.end();  // head
  out.start("Scene");
  XmlEncoder{out}.scene_nodes(doc);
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

stride::Status validate(const PageOptions& options) {
  const std::pair<const char*, const std::string*> addresses[] = {{"x3dom_script", &options.x3dom_script},
                                                                  {"x3dom_css", &options.x3dom_css},
                                                                  {"x_ite_script", &options.x_ite_script}};
  for (const auto& [name, value] : addresses) {
    if (value->find_first_of("\"'<>") != std::string::npos ||
        std::any_of(value->begin(), value->end(),
                    [](char c) { return static_cast<unsigned char>(c) < 0x20; })) {
      return Error::invalid_argument(name,
                                     std::string(name) + " has a quote, '<', '>' or a control character");
    }
  }
  return Ok{};
}

std::optional<std::string> detail::x3d_text(const Scene& scene) { return x3d_document(scene); }

stride::Status write_x3d(std::ostream& out, const Scene& scene) {
  auto doc = x3d_document(scene);
  if (!doc) return write_error("libxml2 could not write the X3D document");
  return put(out, *doc);
}

stride::Status write_x3dom_page(std::ostream& out, const Scene& scene, const PageOptions& options) {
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
  XmlEncoder{page}.scene_nodes(tree::for_x3dom(tree::build_document(scene)));
  page.end();  // scene
  page.end();  // x3d
  page.start("p");
  page.text(
      "Viewpoints: side view and three-quarter view (PgUp / PgDn). The skeleton is made of Transforms named "
      "after the H-Anim joints.");
  page.end();
  return close_page(page, out, "libxml2 could not write the X3DOM page");
}

stride::Status write_xite_page(std::ostream& out, const Scene& scene, const PageOptions& options) {
  const std::string script = options.x_ite_script.empty() ? default_x_ite_script : options.x_ite_script;
  auto x3d = x3d_document(scene);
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
