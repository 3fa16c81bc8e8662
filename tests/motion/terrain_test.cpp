#include <gtest/gtest.h>

#include <cmath>

#include "stride/stride.hpp"

namespace stride {
namespace {

using F = TerrainFeature;

TEST(Terrain, FeaturesLaidEndToEnd) {
  const Terrain t = Terrain::from_features(std::vector{F::flat(1), F::stairs(2, 0.2, 0.3), F::block(0.2, 0.1),
                                                       F::gap(0.4), F::step(-0.2), F::flat(1)})
                        .value();
  EXPECT_DOUBLE_EQ(t.start_x(), 0);
  EXPECT_NEAR(t.end_x(), 1 + 0.6 + 0.2 + 0.4 + 1, 1e-12);
  EXPECT_DOUBLE_EQ(t.height_at(0.5), 0);
  EXPECT_DOUBLE_EQ(t.height_at(1.1), 0.2);
  EXPECT_DOUBLE_EQ(t.height_at(1.0), 0.2) << "at a riser the higher side counts";
  EXPECT_DOUBLE_EQ(t.height_at(1.45), 0.4);
  EXPECT_DOUBLE_EQ(t.height_at(1.7), 0.5);  // block on the top tread
  EXPECT_DOUBLE_EQ(t.height_at(2.0), 0.4 - gap_depth);
  EXPECT_DOUBLE_EQ(t.height_at(2.5), 0.2);
}

TEST(Terrain, SupportNeedsOneLevelSolidSurfaceWithMargin) {
  const Terrain t =
      Terrain::from_features(std::vector{F::flat(1), F::step(0.1), F::flat(1), F::gap(0.3), F::flat(1)})
          .value();
  EXPECT_EQ(t.support_height(0.2, 0.46, 0.02), 0.0);
  EXPECT_FALSE(t.support_height(0.8, 1.06, 0.02)) << "across the riser";
  EXPECT_FALSE(t.support_height(0.72, 0.99, 0.02)) << "inside the margin of the edge";
  EXPECT_EQ(t.support_height(1.05, 1.31, 0.02), 0.1);
  EXPECT_FALSE(t.support_height(1.9, 2.1, 0.0)) << "over the gap";
  EXPECT_FALSE(t.support_height(-0.1, 0.16, 0.0)) << "before the start";
}

TEST(Terrain, LowestClearanceSeesEveryVertex) {
  const Terrain t = Terrain::from_features(std::vector{F::flat(1), F::block(0.1, 0.15), F::flat(1)}).value();
  // A segment 10 cm above the ground passing over a 15 cm block dips 5 cm into it.
  EXPECT_NEAR(t.lowest_clearance({0.5, 0.1}, {1.5, 0.1}), -0.05, 1e-12);
  EXPECT_NEAR(t.lowest_clearance({0.5, 0.2}, {1.5, 0.2}), 0.05, 1e-12);
  EXPECT_NEAR(t.clearance({0.5, 0.3}), 0.3, 1e-12);
}

TEST(Terrain, ProfilePointsAreRelativeAndMayJump) {
  const Terrain t =
      Terrain::from_features(std::vector{F::flat(1), F::profile({{0, 0}, {1, 0}, {1, 0.2}, {2, 0.2}})})
          .value();
  EXPECT_DOUBLE_EQ(t.height_at(1.5), 0);
  EXPECT_DOUBLE_EQ(t.height_at(2.5), 0.2);
  EXPECT_EQ(t.support_height(2.2, 2.5, 0.02), 0.2);
  const Terrain slope = Terrain::from_features(std::vector{F::profile({{0, 0}, {2, 1}})}).value();
  EXPECT_DOUBLE_EQ(slope.height_at(1), 0.5);
  EXPECT_FALSE(slope.support_height(0.5, 0.8, 0)) << "a slope is not a level surface";
}

TEST(Terrain, BadFeaturesAreNamed) {
  struct Case {
    std::vector<F> features;
    std::string field;
  };
  const std::vector<Case> cases{
      {{}, "terrain"},
      {{F::flat(-1)}, "terrain feature 1 (flat): length"},
      {{F::flat(1), F::stairs(0, 0.1, 0.3)}, "terrain feature 2 (stairs): count"},
      {{F::flat(1), F::stairs(2, 0.1, std::nan(""))}, "terrain feature 2 (stairs): tread"},
      {{F::flat(1), F::block(0.1, 0)}, "terrain feature 2 (block): height"},
      {{F::step(0.1)}, "terrain"},
      {{F::flat(INFINITY)}, "terrain feature 1 (flat): length"},
      {{F::flat(1e308)}, "terrain feature 1 (flat): length"},
      {{F::profile({{0, 0}, {1, 0}, {0.5, 0}})}, "terrain feature 1 (profile): points"},
  };
  for (const Case& c : cases) {
    const Result<Terrain> t = Terrain::from_features(c.features);
    ASSERT_FALSE(t.ok()) << c.field;
    EXPECT_EQ(t.error().field, c.field) << t.error().message;
    EXPECT_EQ(t.error().kind, ErrorKind::invalid_argument);
  }
}

TEST(Terrain, HugeInputIsRefusedWithALimit) {
  const std::vector<F> many(max_terrain_features + 1, F::flat(0.1));
  const Result<Terrain> t = Terrain::from_features(many);
  ASSERT_FALSE(t.ok());
  EXPECT_NE(t.error().message.find("at most"), std::string::npos);
  const Result<Terrain> stairs = Terrain::from_features(std::vector{F::stairs(2'000'000, 0.1, 0.3)});
  EXPECT_FALSE(stairs.ok());
}

}  // namespace
}  // namespace stride
