#pragma once
// Shared by the world module's source files (x3d/world/src/); not part of the public API.

#include <string>
#include <vector>

#include "stride/world/world.hpp"

namespace stride::world_detail {

// Where each part of a world came from, for messages. Line 0: unknown (a world built in memory).
struct WorldLines {
  std::string file;
  int world = 0, body = 0, planner = 0, weights = 0, motion = 0, terrain = 0, height_field = 0, path = 0,
      route = 0;
  std::vector<int> features;     // one per terrain feature
  std::vector<int> path_points;  // one per <point> of the path
  std::vector<int> inputs;       // one per input
};

// The one way a LoadedWorld is made: by check_engine_rules, once every rule holds.
struct Access {
  static LoadedWorld make(World world, Terrain terrain, std::optional<PathTerrain> path_terrain) {
    return LoadedWorld(std::move(world), std::move(terrain), std::move(path_terrain));
  }
};

// "FILE:LINE: " (or "FILE: " when the line is unknown).
std::string where(const std::string& file, int line);
// "element attribute 'name': what is wrong": with where() in front, the one form of a message about a field.
std::string attribute_problem(const std::string& element, const std::string& attribute,
                              const std::string& what);

// One invalid_argument Error whose message has one line per problem.
Error world_error(const std::vector<std::string>& problems, std::string field = "world");

// Checks the world by the engine's rules, given its terrain as built from its features (or why that failed):
// the checked world, or one message per problem, each naming the file, the line and the field (by its
// world-file attribute name).
Result<LoadedWorld> check_engine_rules(World world, Result<Terrain> terrain, const WorldLines& lines);

// The world's path built (GroundPath::from_waypoints), or why not; nothing when the world has none.
std::optional<Result<GroundPath>> build_path(const World& world);

// Shortest decimal text that reads back to the same double.
std::string format_number(double value);

}  // namespace stride::world_detail
