#pragma once
// Where an HTML page's X3D player (X3DOM for .html, X_ITE for .xite.html) comes from:
//
//   cdn    <script src> from jsDelivr at a pinned version, with the file's sha384 as its integrity (jsDelivr
//          serves the npm packages' files unchanged, so the hashes are those of the npm files; a test checks
//          them against the copies tools/setup-web.sh installs). Needs the network.
//   local  the player's files copied into a folder beside the page ("x3dom/" or "x_ite/"), loaded from there.
//   embed  one self-contained HTML file: the player's files inline. Plays from file:// with no network.
//
// X_ITE from file:// (local and embed): Chromium refuses module imports, fetches and crossorigin style sheets
// from file:// URLs, and X_ITE loads its components (import()), its style sheet (a <link> with integrity) and a
// WebAssembly helper (fetch) that way. So those pages carry the files X_ITE asks for as data: URLs: an import
// map maps the components' addresses to them, and a small script maps the style sheet's and the helper's
// addresses (fetch and the <link>'s href) to theirs. An embedded X_ITE also reads its own address from
// document.currentScript, which an inline script has none of; the page gives it the address a local copy
// would have for as long as the player's script runs. The components carried are the external ones the
// scene's profile (Immersive) and component (HAnim) need.
//
// The files come from the npm packages (read_web_runtime): x3dom (x3dom.js, x3dom.css) and x_ite
// (dist/x_ite.min.js, dist/x_ite.css, dist/assets/components/*Component.min.js, dist/assets/lib/...).

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "stride/result.hpp"

namespace stride::x3d {

enum class WebRuntime { cdn, local, embed };
const char* to_string(WebRuntime runtime);
std::optional<WebRuntime> web_runtime_from_string(std::string_view text);

// Pinned players: npm versions, the addresses cdn pages load, and their files' sha384 (SRI form).
inline constexpr const char* x3dom_version = "1.8.3";
inline constexpr const char* x_ite_version = "15.0.1";
inline constexpr const char* x3dom_cdn_script = "https://cdn.jsdelivr.net/npm/x3dom@1.8.3/x3dom.js";
inline constexpr const char* x3dom_cdn_script_integrity =
    "sha384-w8ORWjdI7HWkA1nJ1+2+fC+tGuvNaL+vnbcMsCCG5HkvwKXgEgdGBx1uqh2wVuri";
inline constexpr const char* x3dom_cdn_css = "https://cdn.jsdelivr.net/npm/x3dom@1.8.3/x3dom.css";
inline constexpr const char* x3dom_cdn_css_integrity =
    "sha384-rVRMZrgMA6SaDQGaoPcnpA+ILV3OYdc3yMT3eg08bxgtM9OowE4X8gd4AlKOYNl2";
inline constexpr const char* x_ite_cdn_script = "https://cdn.jsdelivr.net/npm/x_ite@15.0.1/dist/x_ite.min.js";
inline constexpr const char* x_ite_cdn_script_integrity =
    "sha384-FSg3i9JlMgXnZ8llOraVRw6Au56UrKyTQrvD8e9r5u7cASmL3vT4tXNOHmr2+u8f";

// One player's files for local and embed pages, as they sit in the folder beside a local page.
struct WebRuntimeFiles {
  std::string folder;  // "x3dom" or "x_ite"
  struct File {
    std::string path;   // in the folder: "x_ite.min.js", "assets/components/HAnimComponent.min.js"
    std::string bytes;  // the file
  };
  std::vector<File> files;  // the player's script first
  const File* find(std::string_view path) const;
};

// Reads the player for `xite` (X_ITE) or X3DOM from an npm node_modules folder (what tools/setup-web.sh
// installs: build/web/node_modules). Fails (io) naming the first missing file and the folder; (invalid_argument)
// when the package there is not the pinned version.
Result<WebRuntimeFiles> read_web_runtime(bool xite, const std::string& node_modules_dir);

}  // namespace stride::x3d
