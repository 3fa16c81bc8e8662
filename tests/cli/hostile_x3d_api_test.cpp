// The stride::x3d API contract for bad arguments (x3d/include/stride/x3d/*.hpp): the world reader's limits
// and errors, the exporter's option rules, write_scene's refusals and write_scene_file's promise that a
// failure leaves nothing at the path and an existing file untouched. (In cli_tests because it links
// stride::x3d.)
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include "cli_support.hpp"
#include "stride/planner.hpp"
#include "stride/x3d/export.hpp"
#include "stride/x3d/scene.hpp"
#include "stride/x3d/world.hpp"
#include "stride/x3d/writers.hpp"

namespace {

using stride::cli_testing::read_all;

namespace fs = std::filesystem;
using namespace stride;

constexpr double nan_value = std::numeric_limits<double>::quiet_NaN();
constexpr double inf_value = std::numeric_limits<double>::infinity();

const char* const good_world =
    "<world><terrain><flat length=\"4\"/></terrain><route from=\"0.3\" to=\"3\"/></world>";

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("stride-x3d-api-" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

struct Walked {
  Terrain terrain;
  Motion motion;
};

Walked short_walk() {
  auto world = x3d::read_world_string(good_world, "good.xml");
  EXPECT_TRUE(world.ok()) << world.error().message;
  auto motion = walk_route(*world->terrain, world->body, world->planner, world->route);
  EXPECT_TRUE(motion.ok()) << motion.error().message;
  return {*world->terrain, *motion};
}

// ---------------------------------------------------------------------------------------------------------------
// World reader (world.hpp).

TEST(WorldReaderContract, OverTheSizeLimitIsRefusedNamingIt) {
  const std::string text(x3d::max_world_bytes + 1, ' ');
  auto w = x3d::read_world_string(text, "big.xml");
  ASSERT_FALSE(w.ok());
  EXPECT_EQ(w.error().kind, ErrorKind::invalid_argument);
  EXPECT_NE(w.error().message.find(std::to_string(x3d::max_world_bytes)), std::string::npos);
  EXPECT_EQ(w.error().message.rfind("big.xml", 0), 0u) << w.error().message;
}

TEST(WorldReaderContract, EmptyAndGarbageTextAreRefusedNamingTheFile) {
  for (const std::string& text : {std::string(), std::string("\0\0\0", 3), std::string("not xml"),
                                  std::string("<world>"), std::string("\xff\xfe<\x00w\x00", 6)}) {
    auto w = x3d::read_world_string(text, "in-memory.xml");
    ASSERT_FALSE(w.ok());
    EXPECT_EQ(w.error().kind, ErrorKind::invalid_argument);
    EXPECT_EQ(w.error().message.rfind("in-memory.xml", 0), 0u) << w.error().message;
  }
}

TEST(WorldReaderContract, EntitiesAreNeverExpandedNorLoaded) {
  const std::string laughs =
      "<?xml version=\"1.0\"?><!DOCTYPE world [<!ENTITY a \"aaaaaaaaaa\"><!ENTITY b \"&a;&a;&a;&a;&a;&a;\">]>"
      "<world name=\"&b;\"><terrain><flat length=\"4\"/></terrain></world>";
  const std::string passwd =
      "<?xml version=\"1.0\"?><!DOCTYPE world [<!ENTITY p SYSTEM \"file:///etc/passwd\">]>"
      "<world name=\"&p;\"><terrain><flat length=\"4\"/></terrain></world>";
  for (const std::string& text : {laughs, passwd}) {
    auto w = x3d::read_world_string(text, "entities.xml");
    ASSERT_FALSE(w.ok());
    EXPECT_NE(w.error().message.find("DOCTYPE"), std::string::npos) << w.error().message;
    EXPECT_EQ(w.error().message.find("root:"), std::string::npos) << w.error().message;
  }
}

TEST(WorldReaderContract, FilesThatCannotBeReadAreIoErrors) {
  const fs::path dir = fresh_dir("io");
  for (const fs::path& path : {dir / "missing.xml", dir}) {
    auto w = x3d::read_world_file(path.string());
    ASSERT_FALSE(w.ok()) << path;
    EXPECT_EQ(w.error().field, "io") << path << ": " << w.error().message;
    EXPECT_NE(w.error().message.find(path.string()), std::string::npos) << w.error().message;
  }
}

TEST(WorldReaderContract, CheckWorldRefusesABadWorldBuiltInMemory) {
  x3d::World empty;
  EXPECT_FALSE(x3d::check_world(empty).ok());
  EXPECT_FALSE(empty.terrain.has_value());
  x3d::World world;
  world.features = {TerrainFeature::flat(4)};
  world.route = {0.3, 3};
  EXPECT_TRUE(x3d::check_world(world).ok());
  for (double v : {nan_value, inf_value, 0.0, -1.0, 1e308}) {
    x3d::World bad = world;
    bad.width = v;
    EXPECT_FALSE(x3d::check_world(bad).ok()) << "width " << v;
    bad = world;
    bad.walk.fps = v;
    EXPECT_FALSE(x3d::check_world(bad).ok()) << "fps " << v;
    bad = world;
    bad.route.to = v;
    EXPECT_FALSE(x3d::check_world(bad).ok()) << "route.to " << v;
  }
}

TEST(WorldReaderContract, ShippedWorldsRoundTripThroughWriteWorld) {
  for (const auto& entry : fs::directory_iterator(fs::path(STRIDE_SOURCE_DIR) / "worlds")) {
    if (entry.path().extension() != ".xml") continue;
    auto w = x3d::read_world_file(entry.path().string());
    ASSERT_TRUE(w.ok()) << w.error().message;
    const std::string written = x3d::write_world(*w);
    auto again = x3d::read_world_string(written, "again.xml");
    ASSERT_TRUE(again.ok()) << entry.path() << ": " << again.error().message << "\n" << written;
    EXPECT_EQ(x3d::write_world(*again), written) << entry.path();
  }
}

// ---------------------------------------------------------------------------------------------------------------
// Exporter (export.hpp, writers.hpp).

TEST(ExportContract, FormatFromPath) {
  EXPECT_FALSE(x3d::format_from_path("").has_value());
  EXPECT_FALSE(x3d::format_from_path("scene").has_value());
  EXPECT_FALSE(x3d::format_from_path(".").has_value());
  EXPECT_FALSE(x3d::format_from_path("scene.x3dv").has_value());
  EXPECT_EQ(x3d::format_from_path("A.X3D"), x3d::Format::x3d);
  EXPECT_EQ(x3d::format_from_path("a.WRL"), x3d::Format::vrml);
  EXPECT_EQ(x3d::format_from_path("a.html"), x3d::Format::x3dom_html);
  EXPECT_EQ(x3d::format_from_path("a.xite.html"), x3d::Format::xite_html);
}

TEST(ExportContract, OptionRules) {
  EXPECT_TRUE(x3d::validate(x3d::ExportOptions{}).ok());
  auto refused = [](auto change) {
    x3d::ExportOptions o;
    change(o);
    auto status = x3d::validate(o);
    if (!status.ok()) {
      EXPECT_EQ(status.error().kind, ErrorKind::invalid_argument);
    }
    return !status.ok();
  };
  EXPECT_TRUE(refused([](x3d::ExportOptions& o) { o.x3d_version = static_cast<x3d::X3dVersion>(2); }));
  EXPECT_FALSE(x3d::x3d_version_from_string("").has_value());
  for (double v : {nan_value, inf_value, -inf_value, 0.0, -1.0, 1e308}) {
    EXPECT_TRUE(refused([v](x3d::ExportOptions& o) { o.joint_tolerance_deg = v; })) << v;
    EXPECT_TRUE(refused([v](x3d::ExportOptions& o) { o.foot_tolerance_m = v; })) << v;
  }
  EXPECT_TRUE(refused([](x3d::ExportOptions& o) { o.joint_tolerance_deg = 10.5; }));
  EXPECT_TRUE(refused([](x3d::ExportOptions& o) { o.foot_tolerance_m = 0.11; }));
  EXPECT_TRUE(refused([](x3d::ExportOptions& o) { o.title = "a\nb"; }));
  EXPECT_TRUE(refused([](x3d::ExportOptions& o) { o.title = std::string("a\0b", 3); }));
  EXPECT_TRUE(refused([](x3d::ExportOptions& o) { o.x3dom_script = "x.js\"><script>"; }));
  EXPECT_TRUE(refused([](x3d::ExportOptions& o) { o.x_ite_script = "<x>"; }));
  EXPECT_FALSE(refused([](x3d::ExportOptions& o) { o.joint_tolerance_deg = 10; }));
  EXPECT_FALSE(refused([](x3d::ExportOptions& o) { o.title = "caf\xc3\xa9 <&> \"walk\""; }));
}

TEST(ExportContract, WriteSceneRefusesEmptyMotionBadBodyAndBadOptions) {
  const Walked w = short_walk();
  for (x3d::Format format :
       {x3d::Format::x3d, x3d::Format::vrml, x3d::Format::x3dom_html, x3d::Format::xite_html}) {
    std::ostringstream out;
    EXPECT_EQ(x3d::write_scene(out, w.terrain, Motion{}, format, {}).error().kind,
              ErrorKind::invalid_argument);
    Motion bad_body = w.motion;
    bad_body.body.thigh = nan_value;
    EXPECT_EQ(x3d::write_scene(out, w.terrain, bad_body, format, {}).error().kind,
              ErrorKind::invalid_argument);
    x3d::ExportOptions bad_options;
    bad_options.joint_tolerance_deg = nan_value;
    EXPECT_EQ(x3d::write_scene(out, w.terrain, w.motion, format, bad_options).error().kind,
              ErrorKind::invalid_argument);
    EXPECT_FALSE(x3d::build_scene(w.terrain, Motion{}, {}).ok());
    std::ostringstream good;
    EXPECT_TRUE(x3d::write_scene(good, w.terrain, w.motion, format, {}).ok()) << x3d::to_string(format);
    EXPECT_GT(good.str().size(), 1000u);
  }
}

TEST(ExportContract, WriteSceneReportsAFailedStream) {
  const Walked w = short_walk();
  std::ostringstream out;
  out.setstate(std::ios::badbit);
  EXPECT_FALSE(x3d::write_scene(out, w.terrain, w.motion, x3d::Format::vrml, {}).ok());
  EXPECT_FALSE(x3d::write_scene(out, w.terrain, w.motion, x3d::Format::x3d, {}).ok());
}

TEST(ExportContract, WriteSceneFileLeavesNothingOnFailure) {
  const Walked w = short_walk();
  const fs::path dir = fresh_dir("files");
  const fs::path existing = dir / "existing.x3d";
  { std::ofstream(existing) << "precious"; }
  x3d::ExportOptions bad;
  bad.foot_tolerance_m = -1;
  // Bad options onto an existing file; empty motion; a directory; a missing directory; a parent that is a
  // file.
  EXPECT_FALSE(x3d::write_scene_file(existing.string(), w.terrain, w.motion, x3d::Format::x3d, bad).ok());
  EXPECT_FALSE(x3d::write_scene_file(existing.string(), w.terrain, Motion{}, x3d::Format::x3d, {}).ok());
  fs::create_directory(dir / "a-dir.x3d");
  for (const fs::path& path : {dir / "a-dir.x3d", dir / "missing" / "o.x3d", existing / "o.x3d"}) {
    auto status = x3d::write_scene_file(path.string(), w.terrain, w.motion, x3d::Format::x3d, {});
    ASSERT_FALSE(status.ok()) << path;
    EXPECT_NE(status.error().message.find(path.string()), std::string::npos) << status.error().message;
  }
  EXPECT_EQ(read_all(existing), "precious");
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"a-dir.x3d", "existing.x3d"}));
  EXPECT_TRUE(fs::is_empty(dir / "a-dir.x3d"));
  // And a success replaces the file whole.
  ASSERT_TRUE(x3d::write_scene_file(existing.string(), w.terrain, w.motion, x3d::Format::vrml, {}).ok());
  EXPECT_EQ(read_all(existing).rfind("#VRML V2.0", 0), 0u);
  fs::remove_all(dir.parent_path());
}

TEST(ExportContract, FormatNumberNeverWritesMinusZero) {
  EXPECT_EQ(x3d::format_number(-0.0, 3), "0");
  EXPECT_EQ(x3d::format_number(-0.0001, 3), "0");
  EXPECT_EQ(x3d::format_number(0.25, 3), "0.25");
  // Not documented for NaN and infinities: must not crash.
  (void)x3d::format_number(nan_value, 3);
  (void)x3d::format_number(inf_value, 3);
}

}  // namespace
