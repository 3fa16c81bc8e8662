// The height field: heights, normals and sections checked against surfaces whose heights are known another way
// (planes, which the triangles must reproduce exactly, and the grid points themselves), over seeded random
// grids, and every refusal of a bad grid.
#include "stride/height_field.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <random>
#include <vector>

namespace {

using glm::dvec2;
using stride::HeightField;
using stride::HeightGrid;

HeightGrid plane_grid(double slope_x, double slope_y, std::size_t nx, std::size_t ny) {
  HeightGrid g{{-1.0, 2.0}, 0.5, 0.25, nx, ny, {}};
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t i = 0; i < nx; ++i)
      g.heights.push_back(0.3 + slope_x * 0.5 * double(i) + slope_y * 0.25 * double(j));
  return g;
}

HeightField build(HeightGrid g) {
  auto field = HeightField::from_grid(std::move(g));
  EXPECT_TRUE(field.ok()) << (field.ok() ? "" : field.error().field + ": " + field.error().message);
  return std::move(field).value();
}

TEST(HeightField, APlaneIsReproducedEverywhere) {
  // z = 0.3 + 0.2 (x + 1) - 0.1 (y - 2): a tilted plane sampled on the grid.
  const HeightField field = build(plane_grid(0.2, -0.1, 9, 13));
  std::mt19937 random(3);
  std::uniform_real_distribution<double> x(-1, 3), y(2, 5);
  for (int k = 0; k < 500; ++k) {
    const dvec2 p{x(random), y(random)};
    ASSERT_NEAR(field.height_at(p), 0.3 + 0.2 * (p.x + 1) - 0.1 * (p.y - 2), 1e-12);
    const glm::dvec3 n = field.normal_at(p);
    ASSERT_NEAR(glm::dot(n, glm::normalize(glm::dvec3{-0.2, 0.1, 1})), 1.0, 1e-12);
  }
  EXPECT_NEAR(field.steepest_slope(), std::atan(std::hypot(0.2, 0.1)), 1e-12);
  // Outside the grid: the nearest edge point's height.
  EXPECT_NEAR(field.height_at({-5, 2}), field.height_at({-1, 2}), 1e-12);
  EXPECT_TRUE(std::isnan(field.height_at({std::nan(""), 2})));
}

TEST(HeightField, GridPointsKeepTheirHeights) {
  std::mt19937 random(11);
  std::uniform_real_distribution<double> height(-0.2, 0.2);
  HeightGrid g{{0, 0}, 1.0, 1.0, 7, 5, {}};
  for (std::size_t k = 0; k < 35; ++k) g.heights.push_back(height(random));
  const HeightField field = build(g);
  for (std::size_t j = 0; j < 5; ++j)
    for (std::size_t i = 0; i < 7; ++i)
      ASSERT_DOUBLE_EQ(field.height_at({double(i), double(j)}), g.heights[i + 7 * j]);
}

TEST(HeightField, ASectionIsTheHeightUnderItsLineAndStraightBetweenItsPoints) {
  std::mt19937 random(20261218);
  std::uniform_real_distribution<double> height(-0.3, 0.3), unit(0, 1);
  for (int trial = 0; trial < 100; ++trial) {
    HeightGrid g{{-2, -3}, 0.7, 0.4, 12, 17, {}};
    for (std::size_t k = 0; k < 12 * 17; ++k) g.heights.push_back(0.1 * height(random));
    const HeightField field = build(g);
    const dvec2 lo = field.min_corner(), hi = field.max_corner();
    auto somewhere = [&] { return lo + dvec2{unit(random), unit(random)} * (hi - lo); };
    const dvec2 a = somewhere(), b = somewhere();
    auto section = field.section(a, b);
    ASSERT_TRUE(section.ok()) << section.error().message;
    EXPECT_NEAR(section->end_x(), glm::distance(a, b), 1e-9);
    // Any point of the line: the section's height there is the field's (the section has a point at every
    // crossing, so between its points the field is linear too).
    for (int k = 0; k <= 200; ++k) {
      const double t = k / 200.0;
      ASSERT_NEAR(section->height_at(t * glm::distance(a, b)), field.height_at(a + t * (b - a)), 1e-9)
          << "trial " << trial << " t " << t;
    }
  }
}

TEST(HeightField, BadGridsAreRefusedNamingTheField) {
  struct Bad {
    const char* why;
    HeightGrid grid;
    const char* field;
  };
  auto flat = [](std::size_t nx, std::size_t ny) {
    return HeightGrid{{0, 0}, 1, 1, nx, ny, std::vector<double>(nx * ny, 0.0)};
  };
  std::vector<Bad> cases;
  cases.push_back({"one point across", flat(1, 4), "height field: xCount"});
  cases.push_back({"no points", flat(3, 0), "height field: yCount"});
  HeightGrid short_list = flat(3, 3);
  short_list.heights.pop_back();
  cases.push_back({"a height missing", short_list, "height field: heights"});
  // 10^8 points: refused from the counts alone, before any height is read or stored.
  cases.push_back({"10^8 points", HeightGrid{{0, 0}, 1, 1, 10000, 10000, {}}, "height field: xCount"});
  cases.push_back(
      {"counts that overflow", HeightGrid{{0, 0}, 1, 1, SIZE_MAX, SIZE_MAX, {}}, "height field: xCount"});
  HeightGrid nan_height = flat(3, 3);
  nan_height.heights[4] = std::nan("");
  cases.push_back({"a NaN height", nan_height, "height field: heights"});
  HeightGrid zero_spacing = flat(3, 3);
  zero_spacing.y_spacing = 0;
  cases.push_back({"a zero spacing", zero_spacing, "height field: ySpacing"});
  HeightGrid far = flat(3, 3);
  far.x_spacing = 99;
  far.origin.x = 99990;
  cases.push_back({"beyond the extent", far, "height field: origin"});
  HeightGrid cliff = flat(3, 3);
  cliff.heights[4] = 1.0;  // 1 m up over 1 m: 45 degrees
  cases.push_back({"too steep to stand on", cliff, "height field: heights"});
  for (Bad& c : cases) {
    auto field = HeightField::from_grid(std::move(c.grid));
    ASSERT_FALSE(field.ok()) << c.why;
    EXPECT_EQ(field.error().field, c.field) << c.why << ": " << field.error().message;
  }
  // A slope just under the limit stands.
  EXPECT_TRUE(HeightField::from_grid(plane_grid(std::tan(stride::max_standing_slope) - 1e-6, 0, 3, 3)).ok());
}

TEST(HeightField, SectionsThatLeaveTheGridAreRefused) {
  const HeightField field = build(plane_grid(0.1, 0.1, 5, 5));
  EXPECT_FALSE(field.section({0, 2.5}, {0, 2.5}).ok());
  EXPECT_FALSE(field.section({0, 2.5}, {10, 2.5}).ok());
  EXPECT_FALSE(field.section({0, std::nan("")}, {0.5, 2.5}).ok());
}

}  // namespace
