// Key reduction's fast paths against the slow ones: the reduction in place (reduce_keys(Timelines&&)) keeps
// exactly the keys and values the copying reduction keeps, on flat, stairs-up and stairs-down walks.
#include <gtest/gtest.h>

#include "stride/x3d/humanoid.hpp"
#include "stride/x3d/timeline.hpp"
#include "test_walks.hpp"

namespace stride::x3d {
namespace {

void expect_same_keys(const std::vector<double>& got, const std::vector<double>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) EXPECT_EQ(got[i], want[i]) << "key " << i;
}

TEST(KeyReduction, InPlaceKeepsTheSameKeysAsTheCopy) {
  for (const testing::Walk& w :
       {testing::flat_walk(12), testing::stairs_walk(0.17), testing::stairs_walk(-0.17)}) {
    SCOPED_TRACE(w.name);
    const HumanoidModel humanoid = build_humanoid(w.motion.body, NameSet::hanim_v2);
    const Timelines full = sample_timelines(humanoid, w.motion.body, w.motion);
    const Timelines copied = reduce_keys(full, humanoid, ReductionBounds{});
    Timelines moved_from = full;
    const Timelines in_place = reduce_keys(std::move(moved_from), humanoid, ReductionBounds{});
    // Reduction drops keys (the comparison would hold for a reduction that keeps all of them). The root keeps
    // nearly every key (a standing foot keeps them all), the other tracks far fewer.
    std::size_t kept_keys = 0, all_keys = 0;
    for (std::size_t r = 0; r < full.rotations.size(); ++r) {
      kept_keys += copied.rotations[r].key.size();
      all_keys += full.rotations[r].key.size();
    }
    ASSERT_LT(kept_keys, all_keys);
    EXPECT_EQ(in_place.duration, copied.duration);
    EXPECT_EQ(in_place.frames, copied.frames);
    EXPECT_TRUE(in_place.standing.empty());
    expect_same_keys(in_place.root.key, copied.root.key);
    ASSERT_EQ(in_place.root.value.size(), copied.root.value.size());
    for (std::size_t i = 0; i < copied.root.value.size(); ++i)
      EXPECT_EQ(in_place.root.value[i], copied.root.value[i]);
    ASSERT_EQ(in_place.rotations.size(), copied.rotations.size());
    for (std::size_t r = 0; r < copied.rotations.size(); ++r) {
      EXPECT_EQ(in_place.rotations[r].joint, copied.rotations[r].joint);
      expect_same_keys(in_place.rotations[r].key, copied.rotations[r].key);
      ASSERT_EQ(in_place.rotations[r].value.size(), copied.rotations[r].value.size());
      for (std::size_t i = 0; i < copied.rotations[r].value.size(); ++i)
        EXPECT_EQ(in_place.rotations[r].value[i], copied.rotations[r].value[i]);
    }
  }
}

}  // namespace
}  // namespace stride::x3d
