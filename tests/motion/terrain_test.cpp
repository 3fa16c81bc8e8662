#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "contract_support.hpp"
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

// lowest_clearance walks the vertices with a cursor and skips the division on level segments; it must give,
// bit for bit, the plain definition: the least of line - height_at over both ends and every vertex between.
TEST(Terrain, LowestClearanceIsThePlainMinimumBitForBit) {
  std::mt19937 random(12);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int compared = 0;
  for (int course = 0; course < 40; ++course) {
    std::vector<TerrainFeature> features{F::flat(0.5 + unit(random))};
    for (int i = 0; i < 6; ++i) {
      switch (static_cast<int>(unit(random) * 6)) {
        case 0:
          features.push_back(F::stairs(1 + static_cast<int>(unit(random) * 4), 0.05 + 0.15 * unit(random),
                                       0.25 + 0.15 * unit(random)));
          break;
        case 1:
          features.push_back(F::block(0.1 + 0.3 * unit(random), 0.05 + 0.2 * unit(random)));
          break;
        case 2:
          features.push_back(F::gap(0.1 + 0.3 * unit(random)));
          break;
        case 3:
          features.push_back(F::step(0.3 * unit(random) - 0.15));
          break;
        case 4:
          features.push_back(F::profile({{0, 0}, {0.4, 0.1 * unit(random)}, {0.8, -0.05 * unit(random)}}));
          break;
        default:
          features.push_back(F::flat(0.2 + unit(random)));
      }
    }
    features.push_back(F::flat(1));
    const Terrain t = Terrain::from_features(features).value();
    for (int q = 0; q < 200; ++q) {
      const double x0 = t.start_x() - 0.2 + (t.end_x() - t.start_x() + 0.4) * unit(random);
      const glm::dvec2 a{x0, 0.4 * unit(random) - 0.1},
          b{q % 10 == 0 ? x0 : x0 + 0.6 * unit(random) - 0.1, 0.4 * unit(random) - 0.1};
      const glm::dvec2 lo = b.x < a.x ? b : a, hi = b.x < a.x ? a : b;
      auto line_z = [&](double x) {
        return hi.x == lo.x ? std::min(lo.y, hi.y) : lo.y + (x - lo.x) / (hi.x - lo.x) * (hi.y - lo.y);
      };
      double plain = lo.y - t.height_at(lo.x);
      for (const TerrainSegment& s : t.segments()) {
        for (double x : {s.x0, s.x1}) {
          if (x >= lo.x && x <= hi.x) plain = std::min(plain, line_z(x) - t.height_at(x));
        }
      }
      plain = std::min(plain, hi.y - t.height_at(hi.x));
      EXPECT_EQ(t.lowest_clearance(a, b), plain) << "course " << course << " from " << a.x << " to " << b.x;
      ++compared;
    }
  }
  EXPECT_EQ(compared, 8000);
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

// ---- The contract for bad arguments ----

namespace {

using namespace stride;
using namespace stride::contract;

// ---------------------------------------------------------------------------------------------------------------
// Terrain (terrain.hpp): from_features fails naming the feature and field; from_points needs two points.

TEST(TerrainContract, EmptyFeatureListIsRefused) {
  auto t = Terrain::from_features(std::span<const TerrainFeature>{});
  ASSERT_FALSE(t.ok());
  EXPECT_EQ(t.error().kind, ErrorKind::invalid_argument);
  EXPECT_FALSE(t.error().message.empty());
}

TEST(TerrainContract, NonFiniteAndHugeValuesAreRefusedNamingFeatureAndField) {
  for (double v : hostile_values) {
    const std::vector<std::pair<TerrainFeature, std::string>> cases = {
        {TerrainFeature::flat(v), "length"},
        {TerrainFeature::gap(v), "length"},
        {TerrainFeature::step(v), "rise"},
        {TerrainFeature::stairs(3, v, 0.3), "rise"},
        {TerrainFeature::stairs(3, 0.15, v), "tread"},
        {TerrainFeature::block(v, 0.1), "length"},
        {TerrainFeature::block(0.2, v), "height"},
        {TerrainFeature::profile({{0, 0}, {1, v}}), "points"},
        {TerrainFeature::profile({{0, 0}, {v, 0}}), "points"},
    };
    for (const auto& [feature, field] : cases) {
      const TerrainFeature features[] = {TerrainFeature::flat(1.0), feature};
      auto t = Terrain::from_features(features);
      ASSERT_FALSE(t.ok()) << to_string(feature.kind()) << " " << field << " = " << v;
      EXPECT_EQ(t.error().kind, ErrorKind::invalid_argument);
      EXPECT_NE(t.error().field.find("terrain feature 2"), std::string::npos) << t.error().field;
      EXPECT_NE(t.error().message.find(to_string(feature.kind())), std::string::npos) << t.error().message;
    }
  }
}

TEST(TerrainContract, ZeroAndNegativeSizesAreRefused) {
  for (double v : {0.0, -0.0, -1.0, -1e-300}) {
    for (const TerrainFeature& f :
         {TerrainFeature::flat(v), TerrainFeature::gap(v), TerrainFeature::block(v, 0.1),
          TerrainFeature::block(0.2, v), TerrainFeature::stairs(2, 0.15, v)}) {
      const TerrainFeature features[] = {f};
      EXPECT_FALSE(Terrain::from_features(features).ok()) << to_string(f.kind()) << " " << v;
    }
  }
  for (int count : {0, -1, std::numeric_limits<int>::min()}) {
    const TerrainFeature features[] = {TerrainFeature::flat(1), TerrainFeature::stairs(count, 0.15, 0.3)};
    auto t = Terrain::from_features(features);
    ASSERT_FALSE(t.ok()) << count;
    EXPECT_NE(t.error().message.find("count"), std::string::npos) << t.error().message;
  }
}

TEST(TerrainContract, ProfileWhoseXDecreasesIsRefused) {
  const TerrainFeature features[] = {TerrainFeature::profile({{0, 0}, {1, 0}, {0.5, 0.2}, {2, 0.2}})};
  auto t = Terrain::from_features(features);
  ASSERT_FALSE(t.ok());
  EXPECT_NE(t.error().message.find("decreases"), std::string::npos) << t.error().message;
}

// A feature's kind is the type of its shape (a variant), so there is no invalid kind to refuse: each
// constructor makes its own kind, named in the error of a bad value of it.
TEST(TerrainContract, EachConstructorMakesItsKindNamedInErrors) {
  const std::pair<TerrainFeature, TerrainFeature::Kind> made[] = {
      {TerrainFeature::flat(-1), TerrainFeature::Kind::flat},
      {TerrainFeature::step(0), TerrainFeature::Kind::step},
      {TerrainFeature::stairs(0, 0.1, 0.3), TerrainFeature::Kind::stairs},
      {TerrainFeature::block(0.1, -1), TerrainFeature::Kind::block},
      {TerrainFeature::gap(0), TerrainFeature::Kind::gap},
      {TerrainFeature::profile({{0, 0}}), TerrainFeature::Kind::profile},
      {TerrainFeature::ramp(1, 1.01), TerrainFeature::Kind::ramp}};
  static_assert(std::variant_size_v<TerrainFeature::Shape> == 7);
  for (const auto& [feature, kind] : made) {
    EXPECT_EQ(feature.kind(), kind);
    const TerrainFeature features[] = {TerrainFeature::flat(1.0), feature, TerrainFeature::flat(1.0)};
    auto t = Terrain::from_features(features);
    ASSERT_FALSE(t.ok()) << to_string(kind) << " was accepted";
    EXPECT_EQ(t.error().kind, ErrorKind::invalid_argument);
    EXPECT_NE(t.error().field.find("terrain feature 2"), std::string::npos) << t.error().field;
    const std::string named = std::string("terrain feature 2 (") + to_string(kind) + ")";
    EXPECT_NE(t.error().message.find(named), std::string::npos) << t.error().message;
  }
}

// A ramp is one straight sloped segment from where it starts, refused (naming the field) where it has no
// length, no rise, a non-finite value or a slope steeper than 45 degrees, which no foot stands on.
TEST(TerrainContract, ARampIsOneSlopedSegmentAndATooSteepOneIsRefused) {
  const TerrainFeature ramp[] = {TerrainFeature::flat(1), TerrainFeature::ramp(2, 0.3),
                                 TerrainFeature::flat(1)};
  const Terrain t = Terrain::from_features(ramp).value();
  ASSERT_EQ(t.segments().size(), 3u);
  EXPECT_EQ(t.segments()[1].x0, 1.0);
  EXPECT_EQ(t.segments()[1].x1, 3.0);
  EXPECT_NEAR(t.segments()[1].z1, 0.3, 1e-15);
  EXPECT_NEAR(t.height_at(2.0), 0.15, 1e-12);
  EXPECT_NEAR(t.height_at(3.5), 0.3, 1e-12);
  const std::pair<TerrainFeature, const char*> bad[] = {
      {TerrainFeature::ramp(0, 0.1), "length"},    {TerrainFeature::ramp(-1, 0.1), "length"},
      {TerrainFeature::ramp(1, 0), "rise"},        {TerrainFeature::ramp(1, 1.2), "steeper"},
      {TerrainFeature::ramp(1, -1.2), "steeper"},  {TerrainFeature::ramp(NAN, 0.1), "length"},
      {TerrainFeature::ramp(1, INFINITY), "rise"}, {TerrainFeature::ramp(1e300, 1e300), "length"}};
  for (const auto& [feature, word] : bad) {
    const TerrainFeature features[] = {TerrainFeature::flat(1), feature};
    auto refused = Terrain::from_features(features);
    ASSERT_FALSE(refused.ok()) << word;
    EXPECT_NE(refused.error().message.find("terrain feature 2 (ramp)"), std::string::npos)
        << refused.error().message;
    EXPECT_NE(refused.error().message.find(word), std::string::npos) << refused.error().message;
  }
  // 45 degrees exactly is the steepest made.
  const TerrainFeature steepest[] = {TerrainFeature::ramp(1, 1)};
  EXPECT_TRUE(Terrain::from_features(steepest).ok());
}

TEST(TerrainContract, NonFiniteOrHugeStartIsRefused) {
  const TerrainFeature features[] = {TerrainFeature::flat(1.0)};
  for (double v : hostile_values) {
    EXPECT_FALSE(Terrain::from_features(features, v, 0.0).ok()) << "start_x " << v;
    EXPECT_FALSE(Terrain::from_features(features, 0.0, v).ok()) << "start_height " << v;
  }
}

// A finite value beyond the limits (1e308, max_terrain_extent) is out of range, not "not finite"; NaN and
// infinities are not finite. Each message names the field.
TEST(TerrainContract, HugeFiniteValuesAreOutOfRangeNotNonFinite) {
  const TerrainFeature flat[] = {TerrainFeature::flat(1.0)};
  auto says = [](const Result<Terrain>& t, const std::string& field, const std::string& what) {
    EXPECT_FALSE(t.ok()) << field;
    if (t.ok()) return;
    EXPECT_NE(t.error().message.find(field), std::string::npos) << t.error().message;
    EXPECT_NE(t.error().message.find(what), std::string::npos) << t.error().message;
    EXPECT_EQ(t.error().message.find(what == "out of range" ? "finite" : "out of range"), std::string::npos)
        << t.error().message;
  };
  for (double v : {1e308, -1e308, 2 * max_terrain_extent}) {
    says(Terrain::from_features(flat, v, 0.0), "start_x", "out of range");
    says(Terrain::from_features(flat, 0.0, v), "start_height", "out of range");
    const TerrainFeature step[] = {TerrainFeature::flat(1.0), TerrainFeature::step(v)};
    says(Terrain::from_features(step), "rise", "out of range");
    const TerrainFeature stairs[] = {TerrainFeature::stairs(2, v, 0.3)};
    says(Terrain::from_features(stairs), "rise", "out of range");
    const TerrainFeature profile[] = {TerrainFeature::profile({{0, 0}, {1, v}})};
    says(Terrain::from_features(profile), "pair 2", "out of range");
    const glm::dvec2 points[] = {{0, 0}, {v, 0}};
    says(Terrain::from_points(points), "point 2", "out of range");
  }
  for (double v : {nan_value, inf_value, -inf_value}) {
    says(Terrain::from_features(flat, v, 0.0), "start_x", "not a finite number");
    const TerrainFeature step[] = {TerrainFeature::flat(1.0), TerrainFeature::step(v)};
    says(Terrain::from_features(step), "rise", "not a finite number");
  }
  // Within the limits: accepted.
  EXPECT_TRUE(Terrain::from_features(flat, -max_terrain_extent + 10, max_terrain_extent).ok());
}

TEST(TerrainContract, BeyondTheExtentIsRefused) {
  // 10000 treads of 20 m: 200 km, twice max_terrain_extent.
  const TerrainFeature features[] = {TerrainFeature::stairs(10000, 0.1, 20.0)};
  auto t = Terrain::from_features(features);
  ASSERT_FALSE(t.ok());
  EXPECT_NE(t.error().message.find("100 km"), std::string::npos) << t.error().message;
}

TEST(TerrainContract, AMillionFeaturesAreRefusedAtOnceNamingTheLimit) {
  const std::vector<TerrainFeature> features(1'000'000, TerrainFeature::flat(0.01));
  const auto start = std::chrono::steady_clock::now();
  auto t = Terrain::from_features(features);
  const double seconds = seconds_since(start);
  ASSERT_FALSE(t.ok());
  EXPECT_NE(t.error().message.find(std::to_string(max_terrain_features)), std::string::npos)
      << t.error().message;
  EXPECT_LT(seconds, 0.5 * time_scale());
}

TEST(TerrainContract, TooManySegmentsAreRefused) {
  // 101 staircases of 10000 steps: over max_terrain_segments, each step 1 mm so the extent stays small.
  const std::vector<TerrainFeature> features(101, TerrainFeature::stairs(10000, 0.001, 0.001));
  auto t = Terrain::from_features(features);
  ASSERT_FALSE(t.ok());
  EXPECT_NE(t.error().message.find(std::to_string(max_terrain_segments)), std::string::npos)
      << t.error().message;
}

TEST(TerrainContract, HundredThousandFeaturesAreBuiltAndQueriedInLinearTime) {
  auto build_and_query = [](std::size_t n) {
    std::vector<TerrainFeature> features;
    for (std::size_t i = 0; i < n; ++i) {
      features.push_back(i % 2 ? TerrainFeature::step(i % 4 == 1 ? 0.1 : -0.1) : TerrainFeature::flat(0.5));
    }
    const auto start = std::chrono::steady_clock::now();
    auto t = Terrain::from_features(features);
    EXPECT_TRUE(t.ok()) << (t.ok() ? "" : t.error().message);
    if (!t.ok()) return 0.0;
    double sum = 0;
    for (int i = 0; i < 10000; ++i) sum += t->height_at(t->end_x() * i / 10000.0);
    EXPECT_TRUE(std::isfinite(sum));
    EXPECT_FALSE(t->level_surfaces().empty());
    return seconds_since(start);
  };
  const double small = build_and_query(10'000);
  const double large = build_and_query(max_terrain_features);
  EXPECT_LT(large, 5.0 * time_scale());
  // Ten times the features: well under a hundred times the time (a generous bound for a loaded machine).
  EXPECT_LT(large, std::max(0.05, small) * 40) << "10k: " << small << " s, 100k: " << large << " s";
}

TEST(TerrainContract, FromPointsNeedsTwoFinitePointsGoingForward) {
  EXPECT_FALSE(Terrain::from_points(std::span<const glm::dvec2>{}).ok());
  const glm::dvec2 one[] = {{0, 0}};
  EXPECT_FALSE(Terrain::from_points(one).ok());
  const glm::dvec2 zero_span[] = {{1, 0}, {1, 0.5}};
  EXPECT_FALSE(Terrain::from_points(zero_span).ok());
  const glm::dvec2 backwards[] = {{0, 0}, {2, 0}, {1, 0}};
  EXPECT_FALSE(Terrain::from_points(backwards).ok());
  for (double v : hostile_values) {
    const glm::dvec2 bad_x[] = {{0, 0}, {v, 0}};
    const glm::dvec2 bad_z[] = {{0, 0}, {1, v}};
    EXPECT_FALSE(Terrain::from_points(bad_x).ok()) << v;
    EXPECT_FALSE(Terrain::from_points(bad_z).ok()) << v;
  }
}

// Queries (terrain.hpp): NaN x has NaN height, beyond the ends the end's height; clearances of a non-finite
// point are NaN; no support is found at a non-finite or reversed sole.
TEST(TerrainContract, QueriesAtNonFiniteValuesAreDocumented) {
  const TerrainFeature features[] = {TerrainFeature::flat(2.0), TerrainFeature::step(0.2),
                                     TerrainFeature::flat(2.0)};
  const Terrain t = *Terrain::from_features(features);
  EXPECT_TRUE(std::isnan(t.height_at(nan_value)));
  EXPECT_EQ(t.height_at(inf_value), 0.2);
  EXPECT_EQ(t.height_at(-inf_value), 0.0);
  EXPECT_EQ(t.height_at(1e308), 0.2);
  EXPECT_EQ(t.height_at(-1e308), 0.0);
  for (double v : {nan_value, inf_value, -inf_value}) {
    EXPECT_TRUE(std::isnan(t.clearance({v, 0.5}))) << v;
    EXPECT_TRUE(std::isnan(t.clearance({1.0, v}))) << v;
    EXPECT_TRUE(std::isnan(t.lowest_clearance({v, 0.5}, {1, 0.5}))) << v;
    EXPECT_TRUE(std::isnan(t.lowest_clearance({0, 0.5}, {v, 0.5}))) << v;
    EXPECT_TRUE(std::isnan(t.lowest_clearance({0, v}, {1, 0.5}))) << v;
    EXPECT_TRUE(std::isnan(t.lowest_clearance({0, 0.5}, {1, v}))) << v;
  }
  EXPECT_DOUBLE_EQ(t.clearance({1.0, 0.5}), 0.5);
  EXPECT_DOUBLE_EQ(t.lowest_clearance({1.0, 0.5}, {3.0, 0.5}), 0.3);
  EXPECT_FALSE(t.support_height(nan_value, 0.2, 0.0).has_value());
  EXPECT_FALSE(t.support_height(0.1, nan_value, 0.0).has_value());
  EXPECT_FALSE(t.support_height(0.1, 0.3, nan_value).has_value());
  EXPECT_FALSE(t.support_height(-inf_value, inf_value, 0.0).has_value());
  EXPECT_FALSE(t.support_height(0.3, 0.1, 0.0).has_value());
  EXPECT_FALSE(t.support_height(-0.1, 0.2, 0.0).has_value());  // beyond the start
  EXPECT_EQ(t.support_height(0.1, 0.3, 0.0), 0.0);
  EXPECT_STREQ(to_string(static_cast<TerrainFeature::Kind>(42)), "?");
}

}  // namespace
