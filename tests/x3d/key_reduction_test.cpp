// Key reduction's fast paths: the reduction (done in place, reduce_keys(Timelines&&)) keeps some of the full
// timelines' keys, in order, with their values bit for bit, on flat, stairs-up and stairs-down walks; the
// chord's verdict on a rotation key (chord_check.hpp) is never other than the slerp's.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "../../x3d/src/chord_check.hpp"
#include "stride/x3d/humanoid.hpp"
#include "stride/x3d/timeline.hpp"
#include "test_walks.hpp"

namespace stride::x3d {
namespace {

// `reduced` holds, in order, some of `full`'s keys with their values bit for bit, the first and the last
// among them.
template <class Track>
void expect_kept_subset(const Track& reduced, const Track& full) {
  ASSERT_EQ(reduced.key.size(), reduced.value.size());
  ASSERT_GE(reduced.key.size(), 2u);
  EXPECT_EQ(reduced.key.front(), full.key.front());
  EXPECT_EQ(reduced.key.back(), full.key.back());
  std::size_t j = 0;
  for (std::size_t i = 0; i < reduced.key.size(); ++i) {
    while (j < full.key.size() && full.key[j] != reduced.key[i]) ++j;
    ASSERT_LT(j, full.key.size()) << "key " << i << " is not one of the full track's, or out of order";
    EXPECT_EQ(reduced.value[i], full.value[j]) << "key " << i;
    ++j;
  }
}

TEST(KeyReduction, KeepsSomeOfTheFullKeysWithTheirValues) {
  for (const testing::Walk& w :
       {testing::flat_walk(12), testing::stairs_walk(0.17), testing::stairs_walk(-0.17)}) {
    SCOPED_TRACE(w.name);
    const HumanoidModel humanoid = build_humanoid(w.motion.body, NameSet::hanim_v2);
    const Timelines full = sample_timelines(humanoid, w.motion.body, w.motion);
    const Timelines reduced = reduce_keys(full, humanoid, ReductionBounds{});
    // Reduction drops keys (the subset check would hold for a reduction that keeps all of them). The root
    // keeps nearly every key (a standing foot keeps them all), the other tracks far fewer.
    std::size_t kept_keys = 0, all_keys = 0;
    for (std::size_t r = 0; r < full.rotations.size(); ++r) {
      kept_keys += reduced.rotations[r].key.size();
      all_keys += full.rotations[r].key.size();
    }
    ASSERT_LT(kept_keys, all_keys);
    EXPECT_EQ(reduced.duration, full.duration);
    EXPECT_EQ(reduced.frames, full.frames);
    EXPECT_TRUE(reduced.standing.empty());
    expect_kept_subset(reduced.root, full.root);
    ASSERT_EQ(reduced.rotations.size(), full.rotations.size());
    for (std::size_t r = 0; r < full.rotations.size(); ++r) {
      EXPECT_EQ(reduced.rotations[r].joint, full.rotations[r].joint);
      expect_kept_subset(reduced.rotations[r], full.rotations[r]);
    }
  }
}

glm::dquat random_unit(std::mt19937_64& random) {
  std::normal_distribution<double> normal;
  return glm::normalize(glm::dquat{normal(random), normal(random), normal(random), normal(random)});
}
// A unit quaternion orthogonal to `q`.
glm::dquat orthogonal_to(const glm::dquat& q, std::mt19937_64& random) {
  const glm::dquat r = random_unit(random);
  return glm::normalize(r - q * glm::dot(q, r));
}

// Keys off the slerp by angles around the bound's (and right at it, to 1e-6 of it) on arcs of every length
// the chord takes: where the chord says reproduced or not, the slerp (X3D's rule, evaluate()) says the same.
TEST(KeyReduction, TheChordNeverDecidesOtherwiseThanTheSlerp) {
  std::mt19937_64 random(20261218);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::size_t reproduced = 0, not_reproduced = 0, unsure = 0;
  for (const double joint_rad : {0.25 * degrees, 0.01 * degrees, 2.0 * degrees, 20.0 * degrees}) {
    const double bound = 1 - std::cos(0.95 * joint_rad / 2);  // as reduce_keys
    const double beta = std::acos(1 - bound);
    for (int trial = 0; trial < 40000; ++trial) {
      const glm::dquat a = random_unit(random);
      const double phi = std::pow(unit(random), 3) * 0.99;  // mostly short arcs, as kept stretches are
      const glm::dquat b = a * std::cos(phi) + orthogonal_to(a, random) * std::sin(phi);
      const double d = glm::dot(a, b);
      if (!detail::ChordCheck::applies(d, bound)) continue;
      RotationTrack track;
      track.key = {0.0, 1.0};
      track.value = {a, b};
      const double u = unit(random);
      const glm::dquat s = evaluate(track, u);
      const double off = trial % 4 == 0 ? beta * (1 + (unit(random) - 0.5) * 2e-6) : beta * 2 * unit(random);
      glm::dquat q = s * std::cos(off) + orthogonal_to(s, random) * std::sin(off);
      if (trial % 2 == 1) q = -q;  // the check is on |dot|
      const bool slerp_reproduces = !(1 - std::abs(glm::dot(s, q)) > bound);
      switch (detail::ChordCheck(a, b, d, bound).at(u, q)) {
        case detail::ChordVerdict::reproduced:
          ++reproduced;
          EXPECT_TRUE(slerp_reproduces)
              << "phi " << phi << " u " << u << " off " << off << " bound " << bound;
          break;
        case detail::ChordVerdict::not_reproduced:
          ++not_reproduced;
          EXPECT_FALSE(slerp_reproduces)
              << "phi " << phi << " u " << u << " off " << off << " bound " << bound;
          break;
        case detail::ChordVerdict::unsure:
          ++unsure;
          break;
      }
    }
  }
  // The chord decides most keys itself (else it would save nothing), and leaves some to the slerp.
  EXPECT_GT(reproduced, 20000u);
  EXPECT_GT(not_reproduced, 20000u);
  EXPECT_GT(unsure, 100u);
}

}  // namespace
}  // namespace stride::x3d
