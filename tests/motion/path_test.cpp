// The ground-plane path: its shape (length, continuity, corners) checked against geometry computed another
// way, over seeded random paths, and every refusal of a bad path.
#include "stride/path.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>
#include <random>
#include <vector>

namespace {

using glm::dvec2;
using stride::GroundPath;

constexpr double pi = std::numbers::pi;

GroundPath build(const std::vector<dvec2>& points, double radius) {
  auto path = GroundPath::from_waypoints(points, radius);
  EXPECT_TRUE(path.ok()) << (path.ok() ? "" : path.error().field + ": " + path.error().message);
  return std::move(path).value();
}

double wrapped(double angle) { return std::remainder(angle, 2 * pi); }

// A random path of 2-6 waypoints with corners of 10-150 degrees either way and legs long enough for the
// corner radius, as a world's paths will be.
std::vector<dvec2> random_waypoints(std::mt19937& random, double radius, int most_points = 6) {
  std::uniform_int_distribution<int> count(2, most_points);
  std::uniform_real_distribution<double> turn(10, 150), leg(0.5, 4.0), side(0, 1);
  std::vector<dvec2> points{{0, 0}};
  double heading = 0;
  const int n = count(random);
  for (int i = 1; i < n; ++i) {
    // Long enough for both rounded corners at their sharpest (150 degrees: r * tan(75 degrees) each).
    points.push_back(points.back() + (leg(random) + 2 * radius * std::tan(75 * pi / 180)) *
                                         dvec2{std::cos(heading), std::sin(heading)});
    heading += (side(random) < 0.5 ? 1 : -1) * turn(random) * pi / 180;
  }
  return points;
}

TEST(GroundPath, TwoPointsAreAStraightRoute) {
  const GroundPath path = build({{1, 2}, {4, 6}}, 0.5);
  EXPECT_DOUBLE_EQ(path.length(), 5.0);
  const stride::PathPoint middle = path.at(2.5);
  EXPECT_NEAR(middle.position.x, 2.5, 1e-12);
  EXPECT_NEAR(middle.position.y, 4.0, 1e-12);
  EXPECT_NEAR(middle.heading, std::atan2(4.0, 3.0), 1e-12);
  EXPECT_EQ(middle.curvature, 0);
  // Beyond the ends: the ends.
  EXPECT_NEAR(path.at(-1).position.x, 1, 1e-12);
  EXPECT_NEAR(path.at(99).position.y, 6, 1e-12);
  EXPECT_TRUE(std::isnan(path.at(std::nan("")).position.x));
}

TEST(GroundPath, ARightAngleCornerIsAQuarterCircle) {
  // 3 m along x, a left turn of 90 degrees, 2 m along y; radius 1: each leg loses 1 m to the arc.
  const GroundPath path = build({{0, 0}, {3, 0}, {3, 2}}, 1.0);
  ASSERT_EQ(path.pieces().size(), 3u);
  EXPECT_NEAR(path.length(), 2 + pi / 2 + 1, 1e-12);
  const stride::PathPoint arc_middle = path.at(2 + pi / 4);
  // The arc's centre is (2, 1); its middle is at 45 degrees from it.
  EXPECT_NEAR(arc_middle.position.x, 2 + std::sin(pi / 4), 1e-12);
  EXPECT_NEAR(arc_middle.position.y, 1 - std::cos(pi / 4), 1e-12);
  EXPECT_NEAR(arc_middle.heading, pi / 4, 1e-12);
  EXPECT_NEAR(arc_middle.curvature, 1.0, 1e-12);
  EXPECT_NEAR(path.at(path.length()).position.y, 2, 1e-12);
}

TEST(GroundPath, RandomPathsRunFromFirstToLastPointWithoutJumps) {
  std::mt19937 random(20261218);
  for (int trial = 0; trial < 200; ++trial) {
    const double radius = trial % 4 == 0 ? 0.0 : 0.2 + 0.1 * (trial % 7);
    const std::vector<dvec2> points = random_waypoints(random, radius);
    const GroundPath path = build(points, radius);
    SCOPED_TRACE("trial " + std::to_string(trial));
    EXPECT_LT(glm::distance(path.at(0).position, points.front()), 1e-9);
    EXPECT_LT(glm::distance(path.at(path.length()).position, points.back()), 1e-9);
    // Rounding a corner shortens the path by 2 r tan(turn / 2) - r turn; summed, that is the waypoints' length.
    double expected = 0;
    for (std::size_t i = 0; i + 1 < points.size(); ++i) expected += glm::distance(points[i], points[i + 1]);
    for (std::size_t i = 1; i + 1 < points.size(); ++i) {
      const dvec2 in = points[i] - points[i - 1], out = points[i + 1] - points[i];
      const double turn = std::abs(std::atan2(in.x * out.y - in.y * out.x, glm::dot(in, out)));
      expected -= 2 * radius * std::tan(turn / 2) - radius * turn;
    }
    EXPECT_NEAR(path.length(), expected, 1e-9);
    // Walking it in 1 cm steps: the position moves by at most the step, and with rounded corners the heading
    // turns by at most step / radius, the same way as the curvature says.
    const double ds = 0.01;
    for (double s = 0; s + ds <= path.length(); s += ds) {
      const stride::PathPoint a = path.at(s), b = path.at(s + ds);
      ASSERT_LE(glm::distance(a.position, b.position), ds + 1e-9) << "at s = " << s;
      if (radius > 0) {
        ASSERT_LE(std::abs(wrapped(b.heading - a.heading)), ds / radius + 1e-9) << "at s = " << s;
      }
      // The heading is the direction the position moves (within one piece: a sharp corner turns in between).
      const dvec2 moved = b.position - a.position;
      if (a.curvature == b.curvature && (radius > 0 || a.heading == b.heading)) {
        ASSERT_NEAR(wrapped(std::atan2(moved.y, moved.x) - (a.heading + b.heading) / 2), 0, 1e-6)
            << "at s = " << s;
      }
    }
  }
}

TEST(GroundPath, AProjectionFindsThePointItWasMadeFrom) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> along(0, 1), aside(-0.15, 0.15);
  for (int trial = 0; trial < 100; ++trial) {
    // One corner at most, so no other part of the path comes near.
    const double radius = 0.5;
    const GroundPath path = build(random_waypoints(random, radius, 3), radius);
    for (int k = 0; k < 20; ++k) {
      // A point beside the path, nearer to it than the corner radius, projects back to where it was made.
      const double s = along(random) * path.length(), offset = aside(random);
      const stride::PathPoint q = path.at(s);
      const dvec2 left{-std::sin(q.heading), std::cos(q.heading)};
      const stride::PathProjection projection = path.project(q.position + offset * left);
      EXPECT_NEAR(projection.s, s, 1e-6) << "trial " << trial;
      EXPECT_NEAR(projection.offset, offset, 1e-9) << "trial " << trial;
      EXPECT_NEAR(projection.distance, std::abs(offset), 1e-9) << "trial " << trial;
    }
  }
}

struct BadPath {
  const char* why;
  std::vector<dvec2> points;
  double radius;
  const char* field;
};

TEST(GroundPath, BadPathsAreRefusedNamingTheField) {
  const double nan = std::nan("");
  const std::vector<BadPath> cases = {
      {"one point", {{0, 0}}, 0.5, "path"},
      {"no points", {}, 0.5, "path"},
      {"a NaN coordinate", {{0, 0}, {1, nan}}, 0.5, "path point 2"},
      {"an infinite coordinate", {{0, 0}, {INFINITY, 0}}, 0.5, "path point 2"},
      {"beyond the terrain's extent", {{0, 0}, {2e5, 0}}, 0.5, "path point 2"},
      {"a repeated point", {{0, 0}, {1, 0}, {1, 0.001}}, 0.5, "path point 3"},
      {"a corner that turns back", {{0, 0}, {2, 0}, {0, 0.01}}, 0.0, "path point 2"},
      {"a negative radius", {{0, 0}, {1, 0}}, -1, "path: cornerRadius"},
      {"a NaN radius", {{0, 0}, {1, 0}}, nan, "path: cornerRadius"},
      {"a radius over the limit", {{0, 0}, {1, 0}}, 2000, "path: cornerRadius"},
      // Two 90 degree corners of radius 1 need 2 m of the 1.5 m leg between them.
      {"corners that do not fit", {{0, 0}, {2, 0}, {2, 1.5}, {4, 1.5}}, 1.0, "path point 3"},
  };
  for (const BadPath& c : cases) {
    auto path = GroundPath::from_waypoints(c.points, c.radius);
    ASSERT_FALSE(path.ok()) << c.why;
    EXPECT_EQ(path.error().kind, stride::ErrorKind::invalid_argument) << c.why;
    EXPECT_EQ(path.error().field, c.field) << c.why << ": " << path.error().message;
    EXPECT_FALSE(path.error().message.empty()) << c.why;
  }
  std::vector<dvec2> too_many(stride::max_path_points + 1);
  for (std::size_t i = 0; i < too_many.size(); ++i) too_many[i] = {double(i), 0};
  EXPECT_FALSE(GroundPath::from_waypoints(too_many, 0).ok());
}

}  // namespace
