// Headless Chromium opens the X3DOM page and the X_ITE page of a stairs walk, with the scripts served from
// the local npm copies that tools/setup-web.sh installs (build/web/node_modules, or
// $STRIDE_WEB_DIR/node_modules). tests/x3d/browser_check.mjs does the browsing: no console error, a canvas
// that is not blank, and a humanoid whose pose (read from each browser's scene graph) and picture differ
// between two moments.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "stride/x3d/export.hpp"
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
  for (const char* package : {"x3dom/x3dom.js", "x_ite/dist/x_ite.min.js", "playwright-core/package.json"}) {
    if (!std::filesystem::exists(modules / package)) {
      GTEST_SKIP() << "no " << (modules / package).string() << ": run tools/setup-web.sh";
    }
  }
  const std::string chromium = chromium_path();
  if (chromium.empty()) GTEST_SKIP() << "chromium not installed (Debian package chromium)";
  if (!testing::have_program("node")) GTEST_SKIP() << "node not installed (Debian package nodejs)";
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

}  // namespace
}  // namespace stride::x3d
