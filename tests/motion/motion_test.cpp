// walk() and MotionBuilder (motion.hpp).
// The contract for bad arguments (every public function whose header comment says what it does with bad
// input is called with NaN, infinities, 1e308, zero, negative values, empty spans, invalid enums and zero
// budgets, and must do exactly that: return the documented error kind, naming the field where the header
// says so, never crash, never hang, never return NaN).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <span>
#include <vector>

#include "contract_support.hpp"
#include "stride/stride.hpp"

namespace {

using namespace stride;
using namespace stride::contract;

// ---------------------------------------------------------------------------------------------------------------
// walk() (motion.hpp): invalid fps, body or footholds are invalid_argument; unsupported footholds fail with
// the step index and x.

const double bad_fps[] = {0.0, -0.0, -30.0, 0.5, 1000.5, nan_value, inf_value, -inf_value, 1e308, -1e308};

TEST(WalkContract, BadFpsIsInvalidArgument) {
  const Terrain t = flat_terrain();
  const double xs[] = {1.0, 1.6, 2.2};
  for (double fps : bad_fps) {
    auto m = walk(t, Body{}, xs, WalkOptions{fps});
    ASSERT_FALSE(m.ok()) << fps;
    EXPECT_EQ(m.error().kind, ErrorKind::invalid_argument) << fps;
    EXPECT_EQ(m.error().field, "fps") << fps;
    auto live = LiveWalker::start(t, Body{}, {}, Route{0.5, 3}, WalkOptions{fps});
    ASSERT_FALSE(live.ok()) << fps;
    EXPECT_EQ(live.error().field, "fps") << fps;
  }
  EXPECT_TRUE(walk(t, Body{}, xs, WalkOptions{1}).ok());
  EXPECT_TRUE(walk(t, Body{}, xs, WalkOptions{1000}).ok());
}

// MotionBuilder emits frames at k / fps until the piece ends: with fps 0, negative or NaN it would never end.
TEST(MotionBuilderContract, BadFpsIsInvalidArgumentNamingFps) {
  for (double fps : bad_fps) {
    auto b = MotionBuilder::create(Body{}, Foothold{1.0, 0.0}, fps);
    ASSERT_FALSE(b.ok()) << fps;
    EXPECT_EQ(b.error().kind, ErrorKind::invalid_argument) << fps;
    EXPECT_EQ(b.error().field, "fps") << fps;
  }
  const Terrain t = flat_terrain();
  for (double fps : {1.0, 30.0, 1000.0}) {
    auto b = MotionBuilder::create(Body{}, Foothold{1.0, 0.0}, fps);
    ASSERT_TRUE(b.ok()) << fps << ": " << b.error().message;
    auto step = synthesise_step(t, Body{}, {1.0, 0.0}, {1.6, 0.0});
    ASSERT_TRUE(step.ok()) << step.error().message;
    b->add_step(Body{}, *step);
    b->finish();
    EXPECT_GE(b->motion().frames.size(), 2u) << fps;
    EXPECT_EQ(b->motion().fps, fps);
    // After finish(): add_step and finish add nothing and return the frame count.
    const std::size_t frames = b->motion().frames.size(), footsteps = b->motion().footsteps.size();
    EXPECT_EQ(b->add_step(Body{}, *step), frames);
    EXPECT_EQ(b->finish(), frames);
    EXPECT_EQ(b->motion().frames.size(), frames);
    EXPECT_EQ(b->motion().footsteps.size(), footsteps);
  }
  EXPECT_STREQ(to_string(Foot::left), "left");
  EXPECT_STREQ(to_string(static_cast<Foot>(5)), "right");
}

TEST(WalkContract, BadFootholdListsAreInvalidArgument) {
  const Terrain t = flat_terrain();
  EXPECT_EQ(walk(t, Body{}, std::span<const double>{}).error().kind, ErrorKind::invalid_argument);
  const double one[] = {1.0};
  EXPECT_EQ(walk(t, Body{}, one).error().kind, ErrorKind::invalid_argument);
  const double backwards[] = {2.0, 1.4};
  EXPECT_EQ(walk(t, Body{}, backwards).error().kind, ErrorKind::invalid_argument);
  const double repeated[] = {1.0, 1.0};
  EXPECT_EQ(walk(t, Body{}, repeated).error().kind, ErrorKind::invalid_argument);
  for (double v : hostile_values) {
    const double bad[] = {1.0, v};
    auto m = walk(t, Body{}, bad);
    ASSERT_FALSE(m.ok()) << v;
    // Not finite or not ahead: invalid_argument; finite and ahead but off the terrain (1e308): not supported.
    EXPECT_EQ(m.error().kind,
              std::isfinite(v) && v > 1.0 ? ErrorKind::infeasible : ErrorKind::invalid_argument)
        << v;
    EXPECT_EQ(m.error().step, 1) << v;
  }
  Body body;
  body.geometry.thigh = nan_value;
  const double xs[] = {1.0, 1.6};
  EXPECT_EQ(walk(t, body, xs).error().kind, ErrorKind::invalid_argument);
}

TEST(WalkContract, UnsupportedFootholdNamesTheStepAndX) {
  const TerrainFeature features[] = {TerrainFeature::flat(2.0), TerrainFeature::gap(0.5),
                                     TerrainFeature::flat(2.0)};
  const Terrain t = *Terrain::from_features(features);
  const double xs[] = {1.0, 1.6, 2.25, 2.9};  // 2.25 is over the gap
  auto m = walk(t, Body{}, xs);
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().step, 2);
  EXPECT_DOUBLE_EQ(m.error().x, 2.25);
}

}  // namespace
