#pragma once
// Shared by the world reader's source files (world_reader*.cpp); not part of the public API.

#include <string>
#include <vector>

#include "stride/world/world.hpp"

namespace stride::world_detail {

// Where each part of a world came from, for messages. Line 0: unknown (a world built in memory).
struct WorldLines {
  std::string file;
  int world = 0, body = 0, planner = 0, weights = 0, motion = 0, terrain = 0, route = 0;
  std::vector<int> features;  // one per terrain feature
  std::vector<int> inputs;    // one per input
};

// "FILE:LINE: " (or "FILE: " when the line is unknown).
std::string where(const std::string& file, int line);

// Builds world.terrain and checks the world by the engine's rules; one message per problem, each naming the
// file, the line and the field (by its world-file attribute name).
std::vector<std::string> check_engine_rules(World& world, const WorldLines& lines);

// Shortest decimal text that reads back to the same double.
std::string format_number(double value);

}  // namespace stride::world_detail
