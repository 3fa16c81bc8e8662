#pragma once
// What the contract tests share (the *_test.cpp files beside it that call public functions with bad
// arguments): hostile values, the timing scale of slow builds, and small terrains.

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <limits>

#include "stride/terrain.hpp"

namespace stride::contract {

inline constexpr double nan_value = std::numeric_limits<double>::quiet_NaN();
inline constexpr double inf_value = std::numeric_limits<double>::infinity();
inline constexpr double hostile_values[] = {nan_value, inf_value, -inf_value, 1e308, -1e308};

// Timing bounds are scaled up in slow builds (tools/sanitize.sh sets STRIDE_TEST_TIMEOUT_SCALE).
inline double time_scale() {
  const char* scale = std::getenv("STRIDE_TEST_TIMEOUT_SCALE");
  return scale ? std::max(1.0, std::atof(scale)) : 1.0;
}

inline double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

inline Terrain flat_terrain(double length = 6.0) {
  const TerrainFeature features[] = {TerrainFeature::flat(length)};
  return *Terrain::from_features(features);
}

// Flat ground up to a wall no leg can climb (1 m) at x = `wall`, then more ground: every route across it is
// blocked.
inline Terrain walled_terrain(double wall) {
  const TerrainFeature features[] = {TerrainFeature::flat(wall), TerrainFeature::step(1.0),
                                     TerrainFeature::flat(3.0)};
  return *Terrain::from_features(features);
}

}  // namespace stride::contract
