#include "stride/x3d/web_runtime.hpp"

#include <filesystem>

#include "stride/files/files.hpp"

namespace stride::x3d {

const char* to_string(WebRuntime runtime) {
  switch (runtime) {
    case WebRuntime::cdn:
      return "cdn";
    case WebRuntime::local:
      return "local";
    case WebRuntime::embed:
      return "embed";
  }
  return "?";
}

std::optional<WebRuntime> web_runtime_from_string(std::string_view text) {
  if (text == "cdn") return WebRuntime::cdn;
  if (text == "local") return WebRuntime::local;
  if (text == "embed") return WebRuntime::embed;
  return std::nullopt;
}

const WebRuntimeFiles::File* WebRuntimeFiles::find(std::string_view path) const {
  for (const File& f : files) {
    if (f.path == path) return &f;
  }
  return nullptr;
}

Result<WebRuntimeFiles> read_web_runtime(bool xite, const std::string& node_modules_dir) {
  namespace fs = std::filesystem;
  const fs::path package = fs::path(node_modules_dir) / (xite ? "x_ite" : "x3dom");
  const std::string version = xite ? x_ite_version : x3dom_version;
  auto manifest = files::read_file((package / "package.json").string(), 1 << 20, "package manifest");
  if (!manifest) return manifest.error();
  if (manifest->find("\"version\": \"" + version + "\"") == std::string::npos &&
      manifest->find("\"version\":\"" + version + "\"") == std::string::npos) {
    return Error::invalid_argument("", (package / "package.json").string() + ": not version " + version +
                                           " (tools/setup-web.sh installs it)");
  }
  WebRuntimeFiles runtime;
  runtime.folder = xite ? "x_ite" : "x3dom";
  // Where each file sits in the package, and where it goes in the folder beside a page.
  std::vector<std::pair<std::string, std::string>> wanted;
  if (xite) {
    wanted = {{"dist/x_ite.min.js", "x_ite.min.js"},
              {"dist/x_ite.css", "x_ite.css"},
              {"dist/LICENSE.md", "LICENSE.md"},
              {"dist/assets/lib/mikktspace_bg.wasm", "assets/lib/mikktspace_bg.wasm"}};
    // The external components the Immersive profile and the HAnim component need (x_ite.min.js lists
    // which components are external).
    for (const char* component :
         {"EventUtilities", "Geometry2D", "KeyDeviceSensor", "Scripting", "Text", "HAnim"}) {
      const std::string file = std::string("assets/components/") + component + "Component.min.js";
      wanted.push_back({"dist/" + file, file});
    }
  } else {
    wanted = {{"x3dom.js", "x3dom.js"}, {"x3dom.css", "x3dom.css"}};
  }
  if (xite) {
    // The user interface's font (X_ITE adds it with FontFace).
    for (const char* font : {"Regular", "Bold", "Italic"}) {
      const std::string file = std::string("assets/fonts/PT_Sans/PTSans-") + font + ".woff2";
      wanted.push_back({"dist/" + file, file});
    }
  }
  for (const auto& [from, to] : wanted) {
    auto bytes = files::read_file((package / from).string(), 64u << 20, "web player file");
    if (!bytes) return bytes.error();
    runtime.files.push_back({to, std::move(*bytes)});
  }
  if (xite) {
    // The images the style sheet names (url(assets/images/...)).
    const std::string css = runtime.files[1].bytes;
    for (std::size_t at = css.find("url(assets/"); at != std::string::npos;
         at = css.find("url(assets/", at + 1)) {
      const std::size_t end = css.find(')', at);
      if (end == std::string::npos) break;
      const std::string file = css.substr(at + 4, end - at - 4);
      if (runtime.find(file)) continue;
      auto bytes = files::read_file((package / "dist" / file).string(), 1u << 20, "web player file");
      if (!bytes) return bytes.error();
      runtime.files.push_back({file, std::move(*bytes)});
    }
  }
  return runtime;
}

}  // namespace stride::x3d
