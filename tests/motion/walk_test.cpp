#include <gtest/gtest.h>

#include "walk_checks.hpp"

namespace stride {
namespace {

std::vector<double> evenly(double from, double step, int count) {
  std::vector<double> xs;
  for (int i = 0; i <= count; ++i) xs.push_back(from + step * i);
  return xs;
}

TEST(Walk, FlatGroundTenSteps) {
  const Terrain terrain = Terrain::from_features(std::vector{TerrainFeature::flat(10)}).value();
  const Body body;
  const Result<Motion> motion = walk(terrain, body, evenly(0.5, 0.65, 10));
  ASSERT_TRUE(motion.ok()) << motion.error().message;
  EXPECT_EQ(motion->footsteps.size(), 13u);
  const auto failures = testing::check_walk(terrain, *motion);
  EXPECT_TRUE(failures.empty()) << testing::join(failures);
}

}  // namespace
}  // namespace stride
