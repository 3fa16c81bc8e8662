// The exporter's API: formats from file names, option rules, the file wrapper (temporary file + rename;
// nothing left behind on failure, an existing file untouched), statistics, and what each format starts with.
#include "stride/x3d/export.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <limits>
#include <sstream>

#include "stride/x3d/writers.hpp"
#include "test_walks.hpp"
#include "xml_support.hpp"

namespace stride::x3d {
namespace {

using testing::read_all;

TEST(Export, FormatFromPath) {
  EXPECT_EQ(format_from_path("walk.x3d"), Format::x3d);
  EXPECT_EQ(format_from_path("dir/WALK.X3D"), Format::x3d);
  EXPECT_EQ(format_from_path("walk.wrl"), Format::vrml);
  EXPECT_EQ(format_from_path("walk.html"), Format::x3dom_html);
  EXPECT_EQ(format_from_path("walk.xite.html"), Format::xite_html);
  EXPECT_EQ(format_from_path("walk.svg"), std::nullopt);
  EXPECT_EQ(format_from_path("x3d"), std::nullopt);
}

TEST(Export, ValidateNamesTheBrokenOption) {
  EXPECT_TRUE(validate(ExportOptions{}).ok());
  ExportOptions o;
  o.x3d_version = static_cast<X3dVersion>(7);  // not one of the enum's
  EXPECT_EQ(validate(o).error().field, "x3d_version");
  EXPECT_EQ(x3d_version_from_string("3.0"), std::nullopt);
  EXPECT_EQ(x3d_version_from_string("4.0"), X3dVersion::v4_0);
  EXPECT_STREQ(to_string(X3dVersion::v3_3), "3.3");
  o = {};
  o.joint_tolerance_deg = 0;
  EXPECT_EQ(validate(o).error().field, "joint_tolerance_deg");
  o = {};
  o.foot_tolerance_m = std::nan("");
  EXPECT_EQ(validate(o).error().field, "foot_tolerance_m");
  o = {};
  o.x_ite_script = "x.js\"><script>";
  EXPECT_EQ(validate(o).error().field, "x_ite_script");
  o = {};
  o.title = "two\nlines";
  EXPECT_EQ(validate(o).error().field, "title");
  for (double width : {0.0, -1.0, 100.5, std::nan(""), std::numeric_limits<double>::infinity()}) {
    o = {};
    o.terrain_width_m = width;
    EXPECT_EQ(validate(o).error().field, "terrain_width_m") << width;
  }
  o = {};
  o.terrain_width_m = 100;
  EXPECT_TRUE(validate(o).ok());
}

TEST(Export, RefusesAnEmptyMotion) {
  const testing::Walk w = testing::flat_walk(2);
  Motion empty;
  std::ostringstream out;
  const auto status = write_scene(out, w.terrain, empty, Format::x3d, {});
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.error().kind, ErrorKind::invalid_argument);
  EXPECT_TRUE(out.str().empty());
}

TEST(Export, EachFormatStartsAsItShould) {
  const testing::Walk w = testing::flat_walk(2);
  const std::pair<Format, std::string> starts[] = {
      {Format::x3d, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>"},
      {Format::vrml, "#VRML V2.0 utf8"},
      {Format::x3dom_html, "<!DOCTYPE html>"},
      {Format::xite_html, "<!DOCTYPE html>"}};
  for (const auto& [format, start] : starts) {
    std::ostringstream out;
    ExportStats stats;
    ASSERT_TRUE(write_scene(out, w.terrain, w.motion, format, {}, &stats).ok()) << to_string(format);
    EXPECT_EQ(out.str().rfind(start, 0), 0u) << to_string(format);
    EXPECT_EQ(stats.bytes, out.str().size());
    EXPECT_GT(stats.frames, 10u);
    // root + pelvis, trunk, hips, knees, ankles, toes, shoulders, elbows
    EXPECT_EQ(stats.keys_per_interpolator.size(), 15u);
  }
  // X3DOM: no HAnim nodes, explicit closing tags; X_ITE: HAnim nodes.
  std::ostringstream x3dom, xite;
  ASSERT_TRUE(write_scene(x3dom, w.terrain, w.motion, Format::x3dom_html, {}).ok());
  ASSERT_TRUE(write_scene(xite, w.terrain, w.motion, Format::xite_html, {}).ok());
  EXPECT_EQ(x3dom.str().find("HAnim"), std::string::npos);
  // Inside <x3d> every element has an explicit closing tag (the page's own HTML after it may have void ones).
  const std::size_t x3d_start = x3dom.str().find("<x3d"), x3d_end = x3dom.str().find("</x3d>");
  ASSERT_NE(x3d_end, std::string::npos);
  EXPECT_GT(x3dom.str().find("/>", x3d_start), x3d_end);
  EXPECT_NE(x3dom.str().find("</Transform>"), std::string::npos);
  EXPECT_NE(xite.str().find("<HAnimHumanoid"), std::string::npos);
}

// The terrain's boxes are as wide across the walk as SceneOptions::terrain_width_m says (world files carry
// it); the ground stays wider than the terrain.
TEST(Export, TerrainBoxesHaveTheOptionsWidth) {
  const testing::Walk w = testing::flat_walk(2);
  const std::vector<TerrainFeature> features{TerrainFeature::flat(2), TerrainFeature::stairs(3, 0.17, 0.3),
                                             TerrainFeature::flat(2)};
  const Terrain terrain = Terrain::from_features(features).value();
  for (double width : {1.2, 2.5}) {
    ExportOptions options;
    if (width != 1.2) options.terrain_width_m = width;  // 1.2: the default
    std::ostringstream x3d, vrml;
    ASSERT_TRUE(write_scene(x3d, terrain, w.motion, Format::x3d, options).ok());
    const std::vector<double> widths = testing::terrain_box_widths(x3d.str());
    ASSERT_GE(widths.size(), 5u) << "the level pieces (flat, the treads, flat) and the ground";
    for (std::size_t i = 0; i + 1 < widths.size(); ++i) EXPECT_DOUBLE_EQ(widths[i], width) << i;
    EXPECT_GT(widths.back(), width + 7);
    // VRML97 writes the same boxes.
    ASSERT_TRUE(write_scene(vrml, terrain, w.motion, Format::vrml, options).ok());
    const std::string box = "geometry Box { size " + format_number(width, 5) + " ";
    std::size_t boxes = 0;
    for (std::size_t at = vrml.str().find(box); at != std::string::npos; at = vrml.str().find(box, at + 1))
      ++boxes;
    EXPECT_EQ(boxes, widths.size() - 1) << box;
  }
}

TEST(Export, FileWrapperReplacesAtomicallyAndLeavesNothingOnFailure) {
  const testing::Walk w = testing::flat_walk(2);
  const auto dir = testing::fresh_dir("export");
  const auto path = dir / "walk.x3d";
  ASSERT_TRUE(write_scene_file(path.string(), w.terrain, w.motion, Format::x3d, {}).ok());
  const std::string first = read_all(path);
  EXPECT_NE(first.find("<HAnimHumanoid"), std::string::npos);
  // A failing export (invalid options) leaves the existing file as it was and no temporary file.
  ExportOptions bad;
  bad.joint_tolerance_deg = 90;
  const auto status = write_scene_file(path.string(), w.terrain, w.motion, Format::x3d, bad);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().message.find(path.string()), std::string::npos) << status.error().message;
  EXPECT_EQ(read_all(path), first);
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1u);
  // A directory that does not exist: an error naming the path, nothing created.
  const auto missing = dir / "no" / "walk.wrl";
  const auto s2 = write_scene_file(missing.string(), w.terrain, w.motion, Format::vrml, {});
  ASSERT_FALSE(s2.ok());
  EXPECT_NE(s2.error().message.find(missing.string()), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(missing));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace stride::x3d
