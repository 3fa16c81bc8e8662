// Terrain laid along a path: heights at points of the plane made from known arc lengths and offsets (so the
// expected height is the profile's at that arc length), on straight paths turned every way and on L- and
// U-shaped staircases with landings, and the refusals (a riser on a corner, a path longer than its terrain).
#include "stride/path_terrain.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace {

using glm::dvec2;
using stride::GroundPath;
using stride::PathTerrain;
using stride::Terrain;
using stride::TerrainFeature;

GroundPath path_of(const std::vector<dvec2>& points, double radius) {
  auto path = GroundPath::from_waypoints(points, radius);
  EXPECT_TRUE(path.ok()) << (path.ok() ? "" : path.error().message);
  return std::move(path).value();
}

Terrain profile_of(const std::vector<TerrainFeature>& features) {
  auto terrain = Terrain::from_features(features);
  EXPECT_TRUE(terrain.ok()) << (terrain.ok() ? "" : terrain.error().message);
  return std::move(terrain).value();
}

dvec2 beside(const GroundPath& path, double s, double offset) {
  const stride::PathPoint q = path.at(s);
  return q.position + offset * dvec2{-std::sin(q.heading), std::cos(q.heading)};
}

// Up 6 stairs, a 2 m landing, up 6 more, then 1 m level: 2 + 6 * 0.3 + 2 + 6 * 0.3 + 1 = 8.6 m.
std::vector<TerrainFeature> two_flights() {
  return {TerrainFeature::flat(2.0), TerrainFeature::stairs(6, 0.15, 0.3), TerrainFeature::flat(2.0),
          TerrainFeature::stairs(6, 0.15, 0.3), TerrainFeature::flat(1.0)};
}

TEST(PathTerrain, AStraightPathInAnyDirectionHasTheProfileAcrossItsWidth) {
  const Terrain profile = profile_of(two_flights());
  std::mt19937 random(5);
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi), unit(0, 1),
      aside(-0.5, 0.5);
  for (int trial = 0; trial < 50; ++trial) {
    const double heading = angle(random);
    const dvec2 start{unit(random) * 10, unit(random) * 10};
    const GroundPath path = path_of({start, start + 8.6 * dvec2{std::cos(heading), std::sin(heading)}}, 0.5);
    auto laid = PathTerrain::lay(path, profile, 0.5);
    ASSERT_TRUE(laid.ok()) << laid.error().message;
    for (int k = 0; k < 40; ++k) {
      const double s = unit(random) * 8.6, offset = aside(random);
      const std::optional<double> h = laid->height_at(beside(path, s, offset));
      ASSERT_TRUE(h.has_value()) << "s " << s << " offset " << offset;
      EXPECT_NEAR(*h, profile.height_at(s), 1e-9) << "s " << s << " offset " << offset;
    }
    // Off the strip: no terrain.
    EXPECT_FALSE(laid->height_at(beside(path, 4.0, 0.51)).has_value());
    EXPECT_FALSE(laid->height_at(beside(path, 4.0, -0.6)).has_value());
  }
}

// Heights at random points of the strip, made from their arc length and offset, are the profile's there.
void expect_profile_across_the_strip(const PathTerrain& laid, double up_to) {
  std::mt19937 random(9);
  std::uniform_real_distribution<double> along(0, 1), aside(-laid.half_width(), laid.half_width());
  for (int k = 0; k < 400; ++k) {
    const double s = along(random) * up_to, offset = aside(random);
    const std::optional<double> h = laid.height_at(beside(laid.path(), s, offset));
    ASSERT_TRUE(h.has_value()) << "s " << s << " offset " << offset;
    // Inside a corner a point may be nearer to another arc length, but only on the landing, which is level.
    EXPECT_NEAR(*h, laid.profile().height_at(s), 1e-9) << "s " << s << " offset " << offset;
  }
}

TEST(PathTerrain, AnLShapedStaircaseTurnsOnItsLanding) {
  // The landing of two_flights runs from 3.8 to 5.8 m along the path. One 90 degree left turn of radius 0.4
  // (an arc 0.2 pi m long, each leg cut by 0.4 m) centred on 4.8 m: the corner point at 4.8 - 0.1 pi + 0.4.
  const double r = 0.4, corner = 4.8 - 0.1 * std::numbers::pi + r;
  auto laid =
      PathTerrain::lay(path_of({{0, 0}, {corner, 0}, {corner, 3.5}}, r), profile_of(two_flights()), 0.5);
  ASSERT_TRUE(laid.ok()) << laid.error().field << ": " << laid.error().message;
  expect_profile_across_the_strip(*laid, laid->path().length());
}

TEST(PathTerrain, AUShapedStaircaseTurnsTwiceOnItsLanding) {
  // Up 6, a 3 m landing (3.8-6.8 m along the path), up 6 more. The flights run side by side 1 m apart (their
  // 0.9 m wide strips do not meet); two left turns of radius 0.2 on the landing, the first arc from 4.3 m.
  const Terrain profile =
      profile_of({TerrainFeature::flat(2.0), TerrainFeature::stairs(6, 0.15, 0.3), TerrainFeature::flat(3.0),
                  TerrainFeature::stairs(6, 0.15, 0.3), TerrainFeature::flat(1.0)});
  const double r = 0.2, corner = 4.3 + r;
  auto laid = PathTerrain::lay(path_of({{0, 0}, {corner, 0}, {corner, 1.0}, {0.5, 1.0}}, r), profile, 0.45);
  ASSERT_TRUE(laid.ok()) << laid.error().field << ": " << laid.error().message;
  expect_profile_across_the_strip(*laid, laid->path().length());
  // The second flight climbs back over the first's x beside it, a whole flight (0.9 m) higher.
  EXPECT_NEAR(*laid->height_at({2.5, 1.0}) - *laid->height_at({2.5, 0.0}), 0.9, 1e-9);
}

TEST(PathTerrain, ACornerOnAFlightOrAPathLongerThanItsTerrainIsRefused) {
  const Terrain profile = profile_of(two_flights());
  // The corner at 3 m along x is on the first flight (2.0-3.8 m).
  auto on_flight = PathTerrain::lay(path_of({{0, 0}, {3, 0}, {3, 5}}, 0.3), profile, 0.5);
  ASSERT_FALSE(on_flight.ok());
  EXPECT_EQ(on_flight.error().field, "terrain feature 2");
  EXPECT_NE(on_flight.error().message.find("path point 2"), std::string::npos) << on_flight.error().message;
  // A sharp corner (radius 0) on the flight too.
  EXPECT_FALSE(PathTerrain::lay(path_of({{0, 0}, {3, 0}, {3, 5}}, 0.0), profile, 0.5).ok());
  // A sharp corner on the landing (3.8-5.8 m, its flight's last riser at 3.5 m) with half the width (0.5 m)
  // before it: at 3.9 m that reaches back over the riser, at 4.0 m it just meets it.
  EXPECT_FALSE(PathTerrain::lay(path_of({{0, 0}, {3.9, 0}, {3.9, 4}}, 0.0), profile, 0.5).ok());
  EXPECT_TRUE(PathTerrain::lay(path_of({{0, 0}, {4.0, 0}, {4.0, 4}}, 0.0), profile, 0.5).ok());
  // 9 m of path on 8.6 m of terrain.
  auto too_long = PathTerrain::lay(path_of({{0, 0}, {9, 0}}, 0.0), profile, 0.5);
  ASSERT_FALSE(too_long.ok());
  EXPECT_EQ(too_long.error().field, "path");
  for (double bad : {0.0, -1.0, std::nan(""), 11.0})
    EXPECT_EQ(PathTerrain::lay(path_of({{0, 0}, {8, 0}}, 0.0), profile, bad).error().field,
              "path: halfWidth");
}

TEST(PathTerrain, BeyondThePathsEndsTheStripGoesOnAsFarAsTheProfile) {
  auto profile = Terrain::from_features(
      std::vector{TerrainFeature::flat(1.0), TerrainFeature::step(0.2), TerrainFeature::flat(2.0)}, -0.5);
  ASSERT_TRUE(profile.ok());
  const GroundPath path = path_of({{0, 0}, {0, 2}}, 0.0);  // along +y
  auto laid = PathTerrain::lay(path, *profile, 0.3);
  ASSERT_TRUE(laid.ok()) << laid.error().message;
  EXPECT_NEAR(*laid->height_at({0.1, -0.4}), 0.0, 1e-12);  // 0.4 m before the start, on the first flat
  EXPECT_NEAR(*laid->height_at({-0.1, 2.4}), 0.2, 1e-12);  // 0.4 m beyond the end, on the upper flat
  EXPECT_FALSE(laid->height_at({0, -0.6}).has_value());    // before the profile starts
  EXPECT_FALSE(laid->height_at({0, 2.6}).has_value());     // beyond its end
  EXPECT_FALSE(laid->height_at({std::nan(""), 1}).has_value());
}

}  // namespace

// ---- A path across a height field ---------------------------------------------------------------------------

// A rolling field, spacing 0.5 m, heights a sum of waves (slopes under 20 degrees), 20 m by 16 m from (-2, -8).
stride::HeightField rolling_field(unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> phase(0, 6.28), amplitude(0.05, 0.3), wave(0.2, 0.8);
  const double ax = amplitude(random), ay = amplitude(random), kx = wave(random), ky = wave(random);
  const double px = phase(random), py = phase(random);
  stride::HeightGrid grid;
  grid.origin = {-2, -8};
  grid.x_spacing = grid.y_spacing = 0.5;
  grid.x_count = 41;
  grid.y_count = 33;
  for (std::size_t j = 0; j < grid.y_count; ++j)
    for (std::size_t i = 0; i < grid.x_count; ++i) {
      const double x = grid.origin.x + 0.5 * double(i), y = grid.origin.y + 0.5 * double(j);
      grid.heights.push_back(ax * std::sin(kx * x + px) + ay * std::cos(ky * y + py) +
                             0.1 * std::sin(0.1 * x * y));
    }
  auto field = stride::HeightField::from_grid(std::move(grid));
  EXPECT_TRUE(field.ok()) << (field.ok() ? "" : field.error().message);
  return std::move(field).value();
}

TEST(PathTerrainOverField, TheProfileIsTheFieldUnderTheCentreLine) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const stride::HeightField field = rolling_field(seed);
    // A straight leg, a left turn, a straight leg, a right turn and a last leg, all on the grid.
    const double radius = 1 + 0.1 * seed;  // the corners' arcs fit the 4.5 m middle leg up to 3 m
    const GroundPath path = path_of({{0, 0}, {6, 0}, {8, 4}, {14, 2}}, radius);
    auto laid = PathTerrain::over_field(path, field, 0.6);
    ASSERT_TRUE(laid.ok()) << laid.error().message;
    ASSERT_NE(laid->field(), nullptr);
    const Terrain& profile = laid->profile();
    EXPECT_LT(profile.start_x(), -0.99);  // the overrun behind the start, on the grid
    EXPECT_GT(profile.end_x(), path.length() + 0.99);
    double worst_straight = 0, worst_arc = 0;
    for (int k = 0; k <= 2000; ++k) {
      const double s = path.length() * k / 2000.0;
      const stride::PathPoint q = path.at(s);
      const double error = std::abs(profile.height_at(s) - field.height_at(q.position));
      (q.curvature == 0 ? worst_straight : worst_arc) =
          std::max(q.curvature == 0 ? worst_straight : worst_arc, error);
    }
    EXPECT_LT(worst_straight, 1e-9) << "seed " << seed;
    // The bound of field_profile's comment: the steepest gradient times the sagitta.
    EXPECT_LT(worst_arc, std::tan(field.steepest_slope()) * stride::field_arc_sagitta + 1e-9)
        << "seed " << seed;
    EXPECT_GT(worst_arc, 0) << "seed " << seed;  // the arcs are cut into chords: not exact
    // Heights in 3D are the field's wherever the grid is, the strip or not.
    for (dvec2 p : {dvec2{3, 0.3}, dvec2{-1.5, 7.5}, dvec2{17.9, -7.9}})
      EXPECT_EQ(laid->height_at(p), field.height_at(p));
    EXPECT_FALSE(laid->height_at({18.1, 0}).has_value());
  }
}

TEST(PathTerrainOverField, AFieldTiltedSidewaysIsLevelAlongAPathAcrossTheTilt) {
  stride::HeightGrid grid;
  grid.origin = {-1.3, -2};
  grid.x_spacing = 0.7;
  grid.y_spacing = 0.4;
  grid.x_count = 20;
  grid.y_count = 11;
  for (std::size_t j = 0; j < grid.y_count; ++j)
    for (std::size_t i = 0; i < grid.x_count; ++i)
      grid.heights.push_back(0.3 + std::tan(0.2) * 0.4 * double(j));
  auto field = stride::HeightField::from_grid(grid);
  ASSERT_TRUE(field.ok()) << field.error().message;
  auto laid = PathTerrain::over_field(path_of({{0, 0.1}, {10, 0.1}}, 0), *field, 0.6);
  ASSERT_TRUE(laid.ok()) << laid.error().message;
  for (const stride::TerrainSegment& segment : laid->profile().segments()) EXPECT_TRUE(segment.level());
  EXPECT_NEAR(laid->profile().height_at(5), 0.3 + std::tan(0.2) * 2.1, 1e-12);
  // 0.1 m to the left is higher by the tilt.
  EXPECT_NEAR(*laid->height_at({5, 0.2}) - *laid->height_at({5, 0.1}), 0.1 * std::tan(0.2), 1e-12);
}

TEST(PathTerrainOverField, AStripThatLeavesTheGridIsRefused) {
  const stride::HeightField field = rolling_field(3);
  // The grid covers y from -8 to 8: a path along y = 7.7 with a strip 0.6 m wide either side leaves it.
  for (const std::vector<dvec2>& points :
       {std::vector<dvec2>{{0, 7.7}, {10, 7.7}}, std::vector<dvec2>{{0, 0}, {19, 0}},
        std::vector<dvec2>{{0, 0}, {8, 0}, {8, 9}}}) {
    auto laid = PathTerrain::over_field(path_of(points, 2), field, 0.6);
    ASSERT_FALSE(laid.ok());
    EXPECT_EQ(laid.error().field, "path");
    EXPECT_NE(laid.error().message.find("leaves its height field"), std::string::npos)
        << laid.error().message;
  }
  EXPECT_FALSE(PathTerrain::over_field(path_of({{0, 0}, {5, 0}}, 0), field, 0).ok());
  EXPECT_TRUE(PathTerrain::over_field(path_of({{0, 7.3}, {10, 7.3}}, 0), field, 0.6).ok());
}
