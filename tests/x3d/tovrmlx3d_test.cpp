// tovrmlx3d (Debian package view3dscene, the Castle Game Engine's converter) reads every .x3d (3.3 and 4.0)
// and .wrl the exporter writes with no warning or error. It exits 0 even on errors, so its stderr is what
// counts.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "stride/x3d/export.hpp"
#include "test_walks.hpp"

namespace stride::x3d {
namespace {

using testing::read_all;

struct Case {
  std::string walk;
  Format format;
  std::string version;
  bool extras;
};
void PrintTo(const Case& c, std::ostream* os) {
  *os << c.walk << " " << to_string(c.format) << " " << c.version << (c.extras ? " markers" : "");
}

class Tovrmlx3d : public ::testing::TestWithParam<Case> {};

TEST_P(Tovrmlx3d, ReadsTheFileWithoutWarnings) {
  if (!testing::have_program("tovrmlx3d"))
    GTEST_SKIP() << "tovrmlx3d not installed (Debian package view3dscene)";
  const Case& c = GetParam();
  STRIDE_MAKE_WALK(w, c.walk);
  ExportOptions options;
  options.x3d_version = *x3d_version_from_string(c.version);
  options.markers = options.pelvis_path = c.extras;
  options.loop = !c.extras;
  const auto dir = testing::fresh_dir("tovrmlx3d");
  const auto file = dir / (c.format == Format::vrml ? "scene.wrl" : "scene.x3d");
  const auto status = write_scene_file(file.string(), w.terrain, w.motion, c.format, options);
  ASSERT_TRUE(status.ok()) << status.error().message;
  const auto err = dir / "stderr.txt";
  const std::string command = "tovrmlx3d '" + file.string() + "' --encoding=xml > '" +
                              (dir / "out.x3d").string() + "' 2> '" + err.string() + "'";
  ASSERT_EQ(std::system(command.c_str()), 0);
  const std::string messages = read_all(err);
  EXPECT_EQ(messages.find("Warning"), std::string::npos) << messages;
  EXPECT_EQ(messages.find("Error"), std::string::npos) << messages;
  // The converter really read the humanoid: its output carries the joints and the interpolators.
  const std::string converted = read_all(dir / "out.x3d");
  EXPECT_NE(converted.find("hanim_l_knee"), std::string::npos);
  EXPECT_NE(converted.find("l_knee_rotation"), std::string::npos);
  std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Files, Tovrmlx3d,
                         ::testing::Values(Case{"flat", Format::x3d, "3.3", false},
                                           Case{"flat", Format::x3d, "4.0", true},
                                           Case{"flat", Format::vrml, "3.3", false},
                                           Case{"stairs_up", Format::x3d, "3.3", true},
                                           Case{"stairs_up", Format::x3d, "4.0", false},
                                           Case{"stairs_up", Format::vrml, "3.3", true},
                                           Case{"stairs_down", Format::x3d, "3.3", true},
                                           Case{"stairs_down", Format::vrml, "3.3", false}),
                         [](const auto& test) {
                           const Case& c = test.param;
                           return c.walk + "_" + (c.format == Format::vrml ? "wrl" : "x3d") +
                                  (c.version == "4.0" ? "_v40" : "") + (c.extras ? "_markers" : "");
                         });

}  // namespace
}  // namespace stride::x3d
