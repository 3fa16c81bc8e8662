// Headless Chromium opens the X3DOM page and the X_ITE page of a stairs walk, with the scripts served from
// the local npm copies that tools/setup-web.sh installs (build/web/node_modules, or
// $STRIDE_WEB_DIR/node_modules). tests/x3d/browser_check.mjs does the browsing: no console error, a canvas
// that is not blank, and a humanoid whose pose (read from each browser's scene graph) and picture differ
// between two moments.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "stride/x3d/export.hpp"
#include "stride/x3d/web_runtime.hpp"
#include "test_walks.hpp"

namespace stride::x3d {
namespace {

std::filesystem::path web_dir() {
  if (const char* dir = std::getenv("STRIDE_WEB_DIR")) return dir;
  return testing::source_dir() / "build" / "web";
}

std::string chromium_path() {
  for (const char* path : {"/usr/lib/chromium/chromium", "/usr/bin/chromium"}) {
    if (std::filesystem::exists(path)) return path;
  }
  return {};
}

// What the page tests need and this machine lacks ("" when nothing): the npm players and playwright-core in
// `modules` (tools/setup-web.sh), Debian's chromium and node.
std::string missing_browser_tools(const std::filesystem::path& modules) {
  for (const char* package : {"x3dom/x3dom.js", "x_ite/dist/x_ite.min.js", "playwright-core/package.json"}) {
    if (!std::filesystem::exists(modules / package)) {
      return "no " + (modules / package).string() + ": run tools/setup-web.sh";
    }
  }
  if (chromium_path().empty()) return "chromium not installed (Debian package chromium)";
  if (!testing::have_program("node")) return "node not installed (Debian package nodejs)";
  return {};
}

// Runs a command, returns its exit status and what it printed on stdout and stderr.
std::pair<int, std::string> run(const std::string& command) {
  std::string output;
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return {-1, "popen failed"};
  std::array<char, 4096> buffer;
  while (std::fgets(buffer.data(), static_cast<int>(buffer.size()), pipe)) output += buffer.data();
  const int status = ::pclose(pipe);
  return {status, output};
}

TEST(Browser, X3domAndXitePagesPlayTheWalk) {
  const auto modules = web_dir() / "node_modules";
  if (const std::string missing = missing_browser_tools(modules); !missing.empty()) GTEST_SKIP() << missing;
  const std::string chromium = chromium_path();
  STRIDE_MAKE_WALK(w, "stairs_up");

  const auto dir = testing::fresh_dir("browser");
  ExportOptions options;
  options.title = "stride: eight stairs up";
  options.markers = true;
  options.x3dom_script = "../web/x3dom/x3dom.js";
  options.x3dom_css = "../web/x3dom/x3dom.css";
  options.x_ite_script = "../web/x_ite/dist/x_ite.min.js";
  ASSERT_TRUE(
      write_scene_file((dir / "stairs.html").string(), w.terrain, w.motion, Format::x3dom_html, options)
          .ok());
  options.x3d_version = X3dVersion::v4_0;
  ASSERT_TRUE(
      write_scene_file((dir / "stairs.xite.html").string(), w.terrain, w.motion, Format::xite_html, options)
          .ok());

  const auto script = testing::source_dir() / "tests" / "x3d" / "browser_check.mjs";
  const auto [status, output] =
      run("node '" + script.string() + "' --web '" + modules.string() + "' --pages '" + dir.string() +
          "' --chromium '" + chromium + "' x3dom:stairs.html xite:stairs.xite.html");
  EXPECT_EQ(status, 0) << output;
  EXPECT_NE(output.find("\"page\":\"stairs.html\""), std::string::npos) << output;
  EXPECT_NE(output.find("\"page\":\"stairs.xite.html\""), std::string::npos) << output;
  EXPECT_EQ(output.find("\"ok\":false"), std::string::npos) << output;
  if (!HasFailure()) std::filesystem::remove_all(dir);
}

// --web-runtime local and embed from file:// with the network off (every request refused and counted as an
// error): each page plays (the same checks as above); a cdn page offline says in the page that its player did
// not load. Local pages get their player's folder beside them (write_scene_file writes it).
TEST(Browser, LocalAndEmbeddedPagesPlayFromFilesWithNoNetwork) {
  const auto modules = web_dir() / "node_modules";
  if (const std::string missing = missing_browser_tools(modules); !missing.empty()) GTEST_SKIP() << missing;
  const std::string chromium = chromium_path();
  STRIDE_MAKE_WALK(w, "stairs_up");
  auto x3dom = read_web_runtime(false, modules.string());
  auto xite = read_web_runtime(true, modules.string());
  ASSERT_TRUE(x3dom) << x3dom.error().message;
  ASSERT_TRUE(xite) << xite.error().message;

  const auto dir = testing::fresh_dir("browser_offline");
  std::vector<std::string> pages;
  for (const WebRuntime runtime : {WebRuntime::local, WebRuntime::embed, WebRuntime::cdn}) {
    const std::string mode = to_string(runtime);
    std::filesystem::create_directories(dir / mode);
    ExportOptions options;
    options.title = std::string("stride: stairs up, ") + mode;
    options.web_runtime = runtime;
    options.runtime_files = std::make_shared<const WebRuntimeFiles>(*x3dom);
    if (runtime == WebRuntime::cdn) options.runtime_files.reset();
    ASSERT_TRUE(write_scene_file((dir / mode / "stairs.html").string(), w.terrain, w.motion,
                                 Format::x3dom_html, options)
                    .ok());
    options.x3d_version = X3dVersion::v4_0;
    if (runtime != WebRuntime::cdn) options.runtime_files = std::make_shared<const WebRuntimeFiles>(*xite);
    ASSERT_TRUE(write_scene_file((dir / mode / "stairs.xite.html").string(), w.terrain, w.motion,
                                 Format::xite_html, options)
                    .ok());
    const std::string how = runtime == WebRuntime::cdn ? "offline" : "file";
    pages.push_back("x3dom:" + mode + "/stairs.html:" + how);
    pages.push_back("xite:" + mode + "/stairs.xite.html:" + how);
  }
  EXPECT_TRUE(std::filesystem::exists(dir / "local" / "x_ite" / "x_ite.min.js"));
  EXPECT_TRUE(std::filesystem::exists(dir / "local" / "x3dom" / "x3dom.js"));
  EXPECT_FALSE(std::filesystem::exists(dir / "embed" / "x_ite")) << "an embedded page needs no folder";

  const auto script = testing::source_dir() / "tests" / "x3d" / "browser_check.mjs";
  std::string command = "node '" + script.string() + "' --web '" + modules.string() + "' --pages '" +
                        dir.string() + "' --chromium '" + chromium + "'";
  for (const std::string& page : pages) command += " '" + page + "'";
  const auto [status, output] = run(command);
  EXPECT_EQ(status, 0) << output;
  for (const std::string& page : pages) {
    const std::string file = page.substr(page.find(':') + 1, page.rfind(':') - page.find(':') - 1);
    EXPECT_NE(output.find("\"page\":\"" + file + "\""), std::string::npos) << file << "\n" << output;
  }
  EXPECT_EQ(output.find("\"ok\":false"), std::string::npos) << output;
  if (!HasFailure()) std::filesystem::remove_all(dir);
}

// The cdn pages load pinned versions with integrity, and the hashes are those of the npm packages' files
// (which jsDelivr serves unchanged).
TEST(Browser, CdnIntegrityHashesAreTheNpmFiles) {
  const auto modules = web_dir() / "node_modules";
  if (!std::filesystem::exists(modules / "x_ite/dist/x_ite.min.js") ||
      !std::filesystem::exists(modules / "x3dom/x3dom.js")) {
    GTEST_SKIP() << "no npm packages in " << modules.string() << ": run tools/setup-web.sh";
  }
  if (!testing::have_program("openssl")) GTEST_SKIP() << "openssl not installed";
  const std::pair<std::string, const char*> files[] = {
      {"x3dom/x3dom.js", x3dom_cdn_script_integrity},
      {"x3dom/x3dom.css", x3dom_cdn_css_integrity},
      {"x_ite/dist/x_ite.min.js", x_ite_cdn_script_integrity}};
  for (const auto& [file, integrity] : files) {
    const auto [status, output] =
        run("openssl dgst -sha384 -binary '" + (modules / file).string() + "' | openssl base64 -A");
    ASSERT_EQ(status, 0) << output;
    EXPECT_EQ("sha384-" + output, integrity) << file;
  }
  STRIDE_MAKE_WALK(w, "flat");
  std::ostringstream page;
  ASSERT_TRUE(write_scene(page, w.terrain, w.motion, Format::xite_html, ExportOptions{}).ok());
  EXPECT_NE(page.str().find(std::string("src=\"") + x_ite_cdn_script + "\""), std::string::npos);
  EXPECT_NE(page.str().find(std::string("integrity=\"") + x_ite_cdn_script_integrity + "\""),
            std::string::npos);
}

}  // namespace
}  // namespace stride::x3d
