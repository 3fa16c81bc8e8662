// X3D XML writer and the two HTML pages, through libxml2's xmlTextWriter.
#include <libxml/xmlwriter.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <sstream>
#include <string_view>

#include "stride/files/number_text.hpp"
#include "stride/x3d/web_runtime.hpp"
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
using files::json_string;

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
  // An attribute whose value is number text (digits, signs, points, spaces and commas: nothing to escape),
  // written straight into the document's text: libxml2's buffer is flushed into it first, so the text lands
  // after ` name="`, and the closing quote after the text. Through xmlTextWriterWriteRaw a key list was
  // written into a string of its own, then copied into libxml2's buffer and from there into the document
  // (a scene's keys are most of its megabytes).
  void number_attr(const char* name, const tree::Value& value) {
    if (ok_) check(xmlTextWriterStartAttribute(writer_, x(name)));
    if (ok_) check(xmlTextWriterFlush(writer_));
    if (ok_) detail::append_number_text(text_, value);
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
  if (type == "Normal") return "normal";
  if (type == "Color") return "color";
  if (type == "Box" || type == "Cylinder" || type == "Sphere" || type == "IndexedFaceSet" ||
      type == "IndexedLineSet" || type == "IndexedTriangleSet") {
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
      if (is_number(f.value)) {
        out.number_attr(f.name.c_str(), f.value);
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

// <script src> (with its integrity and CORS mode when `integrity` is given).
void script_element(XmlOut& page, const std::string& src, const std::string& integrity = {}) {
  page.start("script");
  page.attr("type", "text/javascript");
  page.attr("src", src);
  if (!integrity.empty()) {
    page.attr("integrity", integrity);
    page.attr("crossorigin", "anonymous");
  }
  page.text("");
  page.end();
}

// Script text made safe inside <script>...</script>: "</script" and "<!--" cannot end or change the element
// (in JavaScript "<\/" and "<\!" mean the same inside strings, regular expressions and templates).
std::string inline_script_text(std::string_view code) {
  std::string out;
  out.reserve(code.size() + 64);
  for (std::size_t i = 0; i < code.size(); ++i) {
    if (code[i] == '<' && i + 1 < code.size() && (code[i + 1] == '/' || code[i + 1] == '!')) {
      const std::string_view rest = code.substr(i + 1);
      if (rest.size() >= 7 && (rest.substr(0, 7) == "/script" || rest.substr(0, 7) == "/SCRIPT")) {
        out += "<\\";
        continue;
      }
      if (rest.substr(0, 3) == "!--") {
        out += "<\\";
        continue;
      }
    }
    out += code[i];
  }
  return out;
}

void inline_script(XmlOut& page, std::string_view code, const char* type = "text/javascript") {
  page.start("script");
  page.attr("type", type);
  page.raw("\n" + inline_script_text(code) + "\n");
  page.end();
}

std::string base64(std::string_view bytes) {
  static constexpr char digits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    std::uint32_t v = 0;
    for (std::size_t k = 0; k < 3; ++k)
      v = (v << 8) | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    for (std::size_t k = 0; k < 4; ++k) out += k <= n ? digits[(v >> (18 - 6 * k)) & 63] : '=';
  }
  return out;
}

std::string data_url(const char* type, std::string_view bytes) {
  return std::string("data:") + type + ";base64," + base64(bytes);
}

const WebRuntimeFiles::File& runtime_file(const WebRuntimeFiles& runtime, const std::string& path) {
  static const WebRuntimeFiles::File none;
  const WebRuntimeFiles::File* f = runtime.find(path);
  return f ? *f : none;
}

// X_ITE from file:// (web_runtime.hpp): the import map that maps its components' addresses (beside the page in
// x_ite/, where a local page has them and where an embedded X_ITE is told it is) to data: URLs, and the
// script that maps the style sheet's and the WebAssembly helper's addresses to theirs.
void xite_file_shims(XmlOut& page, const WebRuntimeFiles& runtime) {
  std::string imports = "{ \"imports\": {";
  bool first = true;
  for (const WebRuntimeFiles::File& f : runtime.files) {
    if (f.path.rfind("assets/components/", 0) != 0) continue;
    imports += first ? "\n  " : ",\n  ";
    first = false;
    imports += json_string("./" + runtime.folder + "/" + f.path) + ": " +
               json_string(data_url("text/javascript", f.bytes));
  }
  imports += "\n} }";
  inline_script(page, imports, "importmap");
  // The style sheet with the images it names inline (its own address is a data: URL, against which
  // url(assets/...) means nothing).
  std::string css = runtime_file(runtime, "x_ite.css").bytes;
  for (std::size_t at = css.find("url(assets/"); at != std::string::npos;
       at = css.find("url(assets/", at + 1)) {
    const std::size_t end = css.find(')', at);
    if (end == std::string::npos) break;
    const std::string path = css.substr(at + 4, end - at - 4);
    const char* type =
        path.size() > 4 && path.compare(path.size() - 4, 4, ".svg") == 0 ? "image/svg+xml" : "image/png";
    const std::string inline_url = "url(\"" + data_url(type, runtime_file(runtime, path).bytes) + "\")";
    css.replace(at, end - at + 1, inline_url);
    at += inline_url.size() - 1;
  }
  std::string files = "{";
  first = true;
  auto add_file = [&](const std::string& path, const std::string& url) {
    files += first ? "\n    " : ",\n    ";
    first = false;
    files += json_string(path) + ": " + json_string(url);
  };
  add_file("x_ite.css", data_url("text/css", css));
  for (const WebRuntimeFiles::File& f : runtime.files) {
    if (f.path.rfind("assets/lib/", 0) == 0) add_file(f.path, data_url("application/wasm", f.bytes));
    if (f.path.rfind("assets/fonts/", 0) == 0) add_file(f.path, data_url("font/woff2", f.bytes));
  }
  files += "\n  }";
  inline_script(
      page,
      "// stride: X_ITE's style sheet, font and WebAssembly helper as data: URLs (file:// pages may not\n"
      "// fetch files): for fetch(), a <link>'s href (its integrity is that of the file, not of the copy\n"
      "// with the images inline) and FontFace.\n"
      "(function () {\n"
      "  const folder = new URL(" +
          json_string(runtime.folder + "/") +
          ", document.baseURI).href;\n"
          "  const files = " +
          files +
          ";\n"
          "  const inline = (url) => {\n"
          "    try {\n"
          "      const href = new URL(String(url), document.baseURI).href;\n"
          "      return href.startsWith(folder) ? files[href.slice(folder.length)] : undefined;\n"
          "    } catch (e) {\n"
          "      return undefined;\n"
          "    }\n"
          "  };\n"
          "  const fetchFile = window.fetch.bind(window);\n"
          "  window.fetch = (input, init) =>\n"
          "    fetchFile((typeof input === \"string\" || input instanceof URL) && inline(input) || input, "
          "init);\n"
          "  const setAttribute = Element.prototype.setAttribute;\n"
          "  Element.prototype.setAttribute = function (name, value) {\n"
          "    if (this instanceof HTMLLinkElement && name === \"href\" && inline(value)) {\n"
          "      this.removeAttribute(\"integrity\");\n"
          "      value = inline(value);\n"
          "    }\n"
          "    return setAttribute.call(this, name, value);\n"
          "  };\n"
          "  const NativeFontFace = window.FontFace;\n"
          "  window.FontFace = function (family, source, descriptors) {\n"
          "    if (typeof source === \"string\")\n"
          "      source = source.replace(/url\\(([^)]*)\\)/g, (all, url) => {\n"
          "        const file = inline(url.replace(/[\"']/g, \"\"));\n"
          "        return file ? `url(${file})` : all;\n"
          "      });\n"
          "    return new NativeFontFace(family, source, descriptors);\n"
          "  };\n"
          "  window.FontFace.prototype = NativeFontFace.prototype;\n"
          "})();");
}

// The line that says what the page is doing and, when the player fails, why; the page's scripts fill it.
void status_line(XmlOut& page, const std::string& text) {
  page.start("p");
  page.attr("id", "stride_status");
  page.attr("role", "status");
  page.text(text);
  page.end();
}

// The message when the player's script did not load, per runtime.
std::string player_missing_message(const char* player, WebRuntime runtime, const std::string& source) {
  std::string m = std::string("The ") + player + " player did not load";
  switch (runtime) {
    case WebRuntime::cdn:
      m +=
          " from " + source +
          " (no network, or the address is blocked). A page written with --web-runtime embed plays without a "
          "network.";
      break;
    case WebRuntime::local:
      m += " from " + source + " beside this page (the folder must be copied with it).";
      break;
    case WebRuntime::embed:
      m += " (the page is damaged, or the browser cannot run it).";
      break;
  }
  return m;
}

// The style sheet, the end of the head, and the start of the body with the title as a heading.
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

// Local and embed pages need the player's files.
stride::Status check_runtime(const PageOptions& options, const char* folder, const char* player) {
  if (options.web_runtime == WebRuntime::cdn) return Ok{};
  if (!options.runtime_files || options.runtime_files->folder != folder) {
    return Error::invalid_argument("runtime_files", std::string("--web-runtime ") +
                                                        to_string(options.web_runtime) + " needs the " +
                                                        player + " player's files (read_web_runtime)");
  }
  return Ok{};
}

const char* page_style =
    "body { font-family: sans-serif; } x3d, x3d-canvas { display: block; width: 960px; height: 540px; "
    "border: 1px "
    "solid #888; } #stride_status { color: #a00; } #stride_status:empty { display: none; }";

// The page's controls (play / pause, a time slider, speed, the viewpoints, loop or once) and the script that
// runs them: the page owns the clock (the scene's walk_clock is switched off) and sends each frame's fraction
// to every interpolator walk_clock drives; the player's script calls strideControls with how to do that in
// its browser. The bar stays hidden until then.
void page_controls(XmlOut& page, const Scene& scene) {
  const tree::Document doc = tree::build_document(scene);
  std::string interpolators = "[";
  for (const tree::Route& r : doc.routes) {
    if (r.from_node != "walk_clock" || r.from_field != "fraction_changed") continue;
    interpolators += (interpolators.size() > 1 ? ", " : "") + json_string(r.to_node);
  }
  interpolators += "]";
  page.start("div");
  page.attr("id", "stride_controls");
  page.attr("hidden", "hidden");
  page.start("button");
  page.attr("id", "stride_play");
  page.attr("type", "button");
  page.text("Pause");
  page.end();
  page.start("input");
  page.attr("id", "stride_time");
  page.attr("type", "range");
  page.attr("min", "0");
  page.attr("max", "1000");
  page.attr("value", "0");
  page.attr("aria-label", "Time");
  page.end_short();
  page.start("label");
  page.text(" Speed ");
  page.start("select");
  page.attr("id", "stride_speed");
  for (const char* speed : {"0.25", "0.5", "1", "2"}) {
    page.start("option");
    page.attr("value", speed);
    if (std::string_view(speed) == "1") page.attr("selected", "selected");
    page.text(std::string(speed) + "x");
    page.end();
  }
  page.end();  // select
  page.end();  // label
  page.start("label");
  page.text(" View ");
  page.start("select");
  page.attr("id", "stride_view");
  for (const ViewpointModel& v : scene.viewpoints) {
    page.start("option");
    page.attr("value", v.name);
    page.text(v.description);
    page.end();
  }
  page.end();  // select
  page.end();  // label
  page.start("label");
  page.start("input");
  page.attr("id", "stride_loop");
  page.attr("type", "checkbox");
  if (scene.loop) page.attr("checked", "checked");
  page.end_short();
  page.text(" Loop");
  page.end();  // label
  page.end();  // div
  char duration[32];
  std::snprintf(duration, sizeof duration, "%.6f", scene.timelines.duration);
  inline_script(
      page, std::string("// stride: the page's clock and its controls.\n"
                        "window.strideControls = function (player) {\n"
                        "  const duration = ") +
                duration + ", interpolators = " + interpolators +
                ";\n"
                "  const $ = (id) => document.getElementById(id);\n"
                "  const play = $(\"stride_play\"), time = $(\"stride_time\"), speed = $(\"stride_speed\");\n"
                "  const view = $(\"stride_view\"), loop = $(\"stride_loop\");\n"
                "  player.stopClock();\n"
                "  let t = 0, playing = true, last = performance.now();\n"
                "  const show = () => {\n"
                "    const f = Math.min(1, Math.max(0, t / duration));\n"
                "    player.setFraction(interpolators, f);\n"
                "    time.value = String(Math.round(f * 1000));\n"
                "  };\n"
                "  const setPlaying = (on) => {\n"
                "    playing = on;\n"
                "    play.textContent = on ? \"Pause\" : \"Play\";\n"
                "  };\n"
                "  play.onclick = () => {\n"
                "    if (!playing && t >= duration) t = 0;\n"
                "    setPlaying(!playing);\n"
                "  };\n"
                "  time.oninput = () => {\n"
                "    t = (Number(time.value) / 1000) * duration;\n"
                "    show();\n"
                "  };\n"
                "  view.onchange = () => player.bind(view.value);\n"
                "  const tick = (now) => {\n"
                "    const dt = Math.min(0.25, (now - last) / 1000);\n"
                "    last = now;\n"
                "    if (playing) {\n"
                "      t += dt * Number(speed.value);\n"
                "      if (t >= duration) {\n"
                "        if (loop.checked) t %= duration;\n"
                "        else {\n"
                "          t = duration;\n"
                "          setPlaying(false);\n"
                "        }\n"
                "      }\n"
                "      show();\n"
                "    }\n"
                "    requestAnimationFrame(tick);\n"
                "  };\n"
                "  show();\n"
                "  requestAnimationFrame(tick);\n"
                "  $(\"stride_controls\").hidden = false;\n"
                "  document.body.dataset.strideControls = \"true\";\n"
                "};");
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
  if (auto status = check_runtime(options, "x3dom", "X3DOM"); !status) return status;
  const bool own_address = !options.x3dom_script.empty();
  const std::string script = own_address ? options.x3dom_script : x3dom_cdn_script;
  const std::string css = options.x3dom_css.empty() ? x3dom_cdn_css : options.x3dom_css;
  XmlOut page(true);
  open_page(page, scene.title);
  std::string source = script;
  switch (options.web_runtime) {
    case WebRuntime::cdn:
      page.start("link");
      page.attr("rel", "stylesheet");
      page.attr("type", "text/css");
      page.attr("href", css);
      if (options.x3dom_css.empty()) {
        page.attr("integrity", x3dom_cdn_css_integrity);
        page.attr("crossorigin", "anonymous");
      }
      page.end_short();
      script_element(page, script, own_address ? "" : x3dom_cdn_script_integrity);
      break;
    case WebRuntime::local:
      page.start("link");
      page.attr("rel", "stylesheet");
      page.attr("type", "text/css");
      page.attr("href", "x3dom/x3dom.css");
      page.end_short();
      source = "x3dom/x3dom.js";
      script_element(page, source);
      break;
    case WebRuntime::embed:
      page.start("style");
      page.raw(inline_script_text(runtime_file(*options.runtime_files, "x3dom.css").bytes));
      page.end();
      inline_script(page, runtime_file(*options.runtime_files, "x3dom.js").bytes);
      break;
  }
  open_body(page, scene.title, page_style);
  page.start("x3d");
  page.attr("id", "stride_x3d");
  page.attr("width", "960px");
  page.attr("height", "540px");
  page.start("scene");
  XmlEncoder{page}.scene_nodes(tree::for_x3dom(tree::build_document(scene)));
  page.end();  // scene
  page.end();  // x3d
  status_line(page, "Loading the X3DOM player...");
  page_controls(page, scene);
  page.start("p");
  page.text(
      "Viewpoints: side view and three-quarter view (PgUp / PgDn). The skeleton is made of Transforms named "
      "after the H-Anim joints.");
  page.end();
  inline_script(
      page,
      "(function () {\n"
      "  const status = document.getElementById(\"stride_status\");\n"
      "  if (typeof x3dom === \"undefined\") {\n"
      "    status.textContent = " +
          json_string(player_missing_message("X3DOM", options.web_runtime, source)) +
          ";\n"
          "    return;\n"
          "  }\n"
          "  const node = (def) => document.querySelector(`[DEF='${def}']`);\n"
          "  x3dom.runtime.ready = function () {\n"
          "    status.textContent = \"\";\n"
          "    strideControls({\n"
          "      stopClock: () => node(\"walk_clock\").setAttribute(\"enabled\", \"false\"),\n"
          "      setFraction: (names, f) => {\n"
          "        for (const name of names) node(name).setAttribute(\"set_fraction\", String(f));\n"
          "      },\n"
          "      bind: (def) => node(def).setAttribute(\"set_bind\", \"true\"),\n"
          "    });\n"
          "    document.body.dataset.strideLoaded = \"true\";\n"
          "  };\n"
          "})();");
  return close_page(page, out, "libxml2 could not write the X3DOM page");
}

stride::Status write_xite_page(std::ostream& out, const Scene& scene, const PageOptions& options) {
  if (auto status = check_runtime(options, "x_ite", "X_ITE"); !status) return status;
  const bool own_address = !options.x_ite_script.empty();
  const std::string script = own_address ? options.x_ite_script : x_ite_cdn_script;
  auto x3d = x3d_document(scene);
  if (!x3d) return write_error("libxml2 could not write the X3D document");
  XmlOut page(true, x3d->size() + (options.runtime_files ? 4 * (1u << 20) : 0));
  open_page(page, scene.title);
  std::string source = script;
  switch (options.web_runtime) {
    case WebRuntime::cdn:
      script_element(page, script, own_address ? "" : x_ite_cdn_script_integrity);
      break;
    case WebRuntime::local:
      xite_file_shims(page, *options.runtime_files);
      source = "x_ite/x_ite.min.js";
      script_element(page, source);
      break;
    case WebRuntime::embed:
      xite_file_shims(page, *options.runtime_files);
      // X_ITE finds its files from its own address: the one a local copy would have, while its script runs.
      inline_script(page,
                    "Object.defineProperty(document, \"currentScript\", { configurable: true,\n"
                    "  get: () => ({ src: new URL(\"x_ite/x_ite.min.js\", document.baseURI).href }) });");
      inline_script(page, runtime_file(*options.runtime_files, "x_ite.min.js").bytes);
      inline_script(page, "delete document.currentScript;");
      break;
  }
  open_body(page, scene.title, page_style);
  page.start("x3d-canvas");
  page.attr("id", "stride_canvas");
  page.text("");
  page.end();
  status_line(page, "Loading the X_ITE player...");
  page_controls(page, scene);
  page.start("script");
  page.attr("type", "model/x3d+xml");
  page.attr("id", "stride_scene");
  page.raw("\n" + *x3d);
  page.end();
  inline_script(page,
                "(async function () {\n"
                "  const status = document.getElementById(\"stride_status\");\n"
                "  if (typeof X3D === \"undefined\") {\n"
                "    status.textContent = " +
                    json_string(player_missing_message("X_ITE", options.web_runtime, source)) +
                    ";\n"
                    "    return;\n"
                    "  }\n"
                    "  try {\n"
                    "    const browser = X3D.getBrowser(\"#stride_canvas\");\n"
                    "    const text = document.getElementById(\"stride_scene\").textContent.trim();\n"
                    "    const scene = await browser.createX3DFromString(text);\n"
                    "    await browser.replaceWorld(scene);\n"
                    "    status.textContent = \"\";\n"
                    "    const node = (def) => browser.currentScene.getNamedNode(def);\n"
                    "    strideControls({\n"
                    "      stopClock: () => { node(\"walk_clock\").enabled = false; },\n"
                    "      setFraction: (names, f) => {\n"
                    "        for (const name of names) node(name).set_fraction = f;\n"
                    "      },\n"
                    "      bind: (def) => { node(def).set_bind = true; },\n"
                    "    });\n"
                    "    document.body.dataset.strideLoaded = \"true\";\n"
                    "  } catch (error) {\n"
                    "    status.textContent = \"X_ITE could not load the scene: \" + error;\n"
                    "  }\n"
                    "})();");
  return close_page(page, out, "libxml2 could not write the X_ITE page");
}

}  // namespace stride::x3d
