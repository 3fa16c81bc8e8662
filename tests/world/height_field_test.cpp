// Height fields in world files (<terrain><heightField/></terrain>): read into a HeightGrid and a PathTerrain
// over it, written back to the same world, and bad grids refused on the heightField's line naming the
// attribute, a grid of 10^8 points before its heights are looked at.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "refusal_checks.hpp"
#include "stride/world/world.hpp"

namespace stride {
namespace {

// A grid of nx by ny points 0.5 m apart from (-2, -3), each height `height(i, j)`, as a heights list.
template <class F>
std::string heights_of(int nx, int ny, F height) {
  std::string text;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) text += (text.empty() ? "" : " ") + std::to_string(height(i, j));
  return text;
}

// A world on a field tilted sideways by 10 degrees (the height grows with y), a path straight along x over it
// (line 4) after the field (line 3).
std::string tilted_world(const std::string& field_attributes = "", const std::string& heights = "",
                         const std::string& path = "<path><point x='0' y='0'/><point x='8' y='0'/></path>") {
  const std::string tilt =
      heights.empty() ? heights_of(25, 13, [](int, int j) { return 0.5 * j * std::tan(0.1745); }) : heights;
  return "<world name='tilted'>\n<terrain>\n"
         "<heightField xDimension='25' yDimension='13' xSpacing='0.5' ySpacing='0.5' originX='-2' "
         "originY='-3'"
         " heights='" +
         tilt + "'" + field_attributes + "/>\n</terrain>\n" + path + "\n</world>\n";
}

TEST(WorldHeightField, ReadsTheGridAndLaysThePathOverIt) {
  auto w = read_world_string(tilted_world(), "tilted.xml");
  ASSERT_TRUE(w.ok()) << w.error().message;
  ASSERT_TRUE(w->world().height_field.has_value());
  const HeightGrid& grid = *w->world().height_field;
  EXPECT_EQ(grid.x_count, 25u);
  EXPECT_EQ(grid.y_count, 13u);
  EXPECT_EQ(grid.origin, glm::dvec2(-2, -3));
  ASSERT_EQ(grid.heights.size(), 25u * 13u);
  ASSERT_TRUE(w->path_terrain().has_value());
  const PathTerrain& laid = *w->path_terrain();
  ASSERT_NE(laid.field(), nullptr);
  // The walk's terrain is the profile under the path: level at y = 0 (6 rows up the tilt), from a metre behind
  // the first point to a metre past the last.
  EXPECT_NEAR(w->terrain().height_at(4), 3 * std::tan(0.1745), 1e-6);
  EXPECT_NEAR(w->terrain().start_x(), -1, 1e-12);
  EXPECT_NEAR(w->terrain().end_x(), 9, 1e-12);
  // A point beside the path has the field's height, higher to the left.
  EXPECT_GT(*laid.height_at({4, 0.5}), *laid.height_at({4, 0}));
  EXPECT_EQ(w->world().route.from, 0.0);
  EXPECT_EQ(w->world().route.to, 8.0);
}

TEST(WorldHeightField, WritesBackTheSameWorld) {
  auto w = read_world_string(tilted_world(), "tilted.xml");
  ASSERT_TRUE(w.ok()) << w.error().message;
  const std::string text = write_world(w->world());
  EXPECT_NE(text.find("<heightField xDimension=\"25\""), std::string::npos) << text.substr(0, 400);
  auto again = read_world_string(text, "again.xml");
  ASSERT_TRUE(again.ok()) << again.error().message;
  ASSERT_TRUE(again->world().height_field.has_value());
  const HeightGrid &a = *w->world().height_field, &b = *again->world().height_field;
  EXPECT_EQ(a.x_count, b.x_count);
  EXPECT_EQ(a.y_count, b.y_count);
  EXPECT_EQ(a.x_spacing, b.x_spacing);
  EXPECT_EQ(a.y_spacing, b.y_spacing);
  EXPECT_EQ(a.origin, b.origin);
  EXPECT_EQ(a.heights, b.heights);  // bit for bit: the shortest text that reads back
  EXPECT_EQ(write_world(again->world()), text);
}

TEST(WorldHeightField, BadGridsAreRefusedOnTheirLineNamingTheAttribute) {
  const std::string path = "<path><point x='0' y='0'/><point x='8' y='0'/></path>";
  expect_refused_on_line(tilted_world("", heights_of(25, 12, [](int, int) { return 0.0; })), 3,
                         "heights': has 300 heights where 25 by 13 grid points need 325", "a short list");
  expect_refused_on_line(
      tilted_world("", heights_of(25, 13, [](int i, int j) { return 0.0 * i * j; }) + " 0"), 3,
      "has 326 heights", "a long list");
  std::string with_nan = heights_of(25, 13, [](int, int) { return 0.0; });
  with_nan.replace(with_nan.find("0.000000"), 8, "nan");
  expect_refused_on_line(tilted_world("", with_nan), 3, "heights': height 1 ('nan') is not a finite number",
                         "NaN");
  std::string with_word = heights_of(25, 13, [](int, int) { return 0.0; });
  with_word.replace(with_word.rfind("0.000000"), 8, "1e999");
  expect_refused_on_line(tilted_world("", with_word), 3, "height 325 ('1e999')", "out of range");
  // 40 degrees across y: steeper than any foot stands on.
  expect_refused_on_line(
      tilted_world("", heights_of(25, 13, [](int, int j) { return 0.5 * j * std::tan(0.698); })), 3,
      "heights': has a slope of 39.99", "too steep");
  expect_refused_on_line(tilted_world("", "", ""), 3, "needs a <path>", "no path");
  expect_refused_on_line(tilted_world("", "", "<path><point x='0' y='0'/><point x='11' y='0'/></path>"), 5,
                         "leaves its height field", "a path off the grid");
  expect_refused_on_line(tilted_world("", "", "<path><point x='0' y='2.7'/><point x='8' y='2.7'/></path>"), 5,
                         "leaves its height field", "a strip off the grid");
  expect_refused_on_line(
      "<world><terrain startX='1'>\n<heightField xDimension='2' yDimension='2' xSpacing='1' "
      "ySpacing='1' heights='0 0 0 0'/>\n</terrain>\n"
      "<path><point x='0.6' y='0.5'/><point x='0.9' y='0.5'/></path></world>",
      1, "startX", "startX with a field");
  expect_refused_on_line(
      "<world><terrain>\n<flat length='2'/>\n<heightField xDimension='2' yDimension='2' "
      "xSpacing='1' ySpacing='1' heights='0 0 0 0'/>\n</terrain>\n"
      "<path><point x='0.6' y='0.5'/><point x='0.9' y='0.5'/></path></world>",
      3, "whole terrain", "a feature beside the field");
  expect_refused_on_line(
      "<world><terrain>\n<heightField xDimension='1' yDimension='2' "
      "xSpacing='1' ySpacing='1' heights='0 0'/>\n</terrain>\n</world>",
      2, "xDimension", "one column");
  expect_refused_on_line(
      "<world><terrain>\n<heightField xDimension='2' yDimension='2' "
      "xSpacing='0' ySpacing='1' heights='0 0 0 0'/>\n</terrain>\n</world>",
      2, "xSpacing", "zero spacing");
  expect_refused_on_line(
      "<world><terrain>\n<heightField xDimension='2' yDimension='2' "
      "xSpacing='200' ySpacing='1' heights='0 0 0 0'/>\n</terrain>\n"
      "<path><point x='0.6' y='0.5'/><point x='0.9' y='0.5'/></path></world>",
      2, "xSpacing", "spacing over 100 m");
}

// 10^4 by 10^4 grid points (10^8 cells' worth) are refused from the dimensions alone, before the schema and
// before the heights (here a list of one) are counted. (Time and memory: tests/cli/hostile_cli_test.cpp.)
TEST(WorldHeightField, AHundredMillionPointsAreRefusedBeforeTheHeights) {
  for (const char* dims :
       {"xDimension='10000' yDimension='10000'", "xDimension='4000000' yDimension='4000000'",
        "xDimension='18446744073709551615' yDimension='18446744073709551615'"}) {
    const std::string text = std::string("<world><terrain>\n<heightField ") + dims +
                             " xSpacing='0.5' ySpacing='0.5' heights='0'/>\n</terrain>\n</world>";
    auto w = read_world_string(text, "bad.xml");
    ASSERT_FALSE(w.ok()) << dims;
    EXPECT_EQ(w.error().message.rfind("bad.xml:2: heightField attribute 'xDimension'", 0), 0u)
        << w.error().message;
  }
}

}  // namespace
}  // namespace stride
