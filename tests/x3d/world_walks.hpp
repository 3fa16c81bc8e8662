#pragma once
// Shipped worlds walked the way `stride walk` walks them (walk_world, tools/src/common.cpp), for the tests that
// judge a world's scene or file.

#include <stdexcept>
#include <string>

#include "stride/planner.hpp"
#include "stride/world/world.hpp"
#include "test_walks.hpp"

namespace stride::x3d::testing {

// The route `stride walk` plans a world on: on a path, with the turning limits of its arcs
// (turning_step_limits).
inline Route planned_route(const LoadedWorld& loaded) {
  Route route = loaded.world().route;
  if (loaded.path_terrain()) route.step_limits = turning_step_limits(loaded.path_terrain()->path());
  return route;
}

struct WorldWalk {
  LoadedWorld loaded;
  Motion motion;
};

// worlds/NAME.xml read and walked on its planned route; throws with the reader's or the planner's message.
inline WorldWalk walk_shipped_world(const std::string& name) {
  auto loaded = read_world_file((source_dir() / "worlds" / (name + ".xml")).string());
  if (!loaded) throw std::runtime_error(loaded.error().message);
  const World& w = loaded->world();
  auto motion = walk_route(loaded->terrain(), w.body, w.planner, planned_route(*loaded), w.inputs, w.walk);
  if (!motion) throw std::runtime_error(motion.error().message);
  return {std::move(loaded).value(), std::move(motion).value()};
}

}  // namespace stride::x3d::testing
