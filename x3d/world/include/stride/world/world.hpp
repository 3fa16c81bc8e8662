#pragma once
// World files (stride::world): a walk described in XML (worlds/*.xml, schema worlds/world.xsd) — the terrain,
// the body, the planner, the route and the user's commands while walking.
//
//   <world name="staircase">
//     <body thigh="0.425" stepLength="0.65" maxHeelRise="35"/>    every Body field (body_fields), degrees
//     <planner lookahead="3" search="paper">                      every PlannerSettings field (planner_fields)
//       <weights perStep="1" lengthDeviation="2" climb="3" drop="1.5"/>       (cost_weight_fields)
//     </planner>
//     <motion fps="60"/>                                          WalkOptions (walk_fields)
//     <terrain startX="0" startHeight="0" width="1.2">            features laid end to end (terrain.hpp)
//       <flat length="2"/> <stairs count="8" rise="0.17" tread="0.30"/> <step rise="-0.3"/>
//       <block length="0.1" height="0.15"/> <gap length="0.4"/> <profile points="0 0  1 0  1 0.2  2 0.2"/>
//     </terrain>
//     <path cornerRadius="2">                                     GroundPath (path.hpp), optional
//       <point x="0" y="0"/> <point x="4" y="0"/> <point x="4" y="4"/>
//     </path>
//     <route from="0.3" to="9.5"/>                                Route
//     <input at="4.0" speed="0.9"/>                               WalkInput, any number, `at` ascending
//   </world>
//
// Children come in that order; only <terrain> is required. Units: metres, seconds, degrees for angles. The
// settings elements' attributes, units, ranges and defaults are the rows of the field tables
// (stride/fields.hpp), which the reader, the writer, the engine's rules and the schema all use.
// Reading checks the file twice: against the schema (structure, types, no unknown elements or attributes, no
// NaN or infinity), then by the engine's own rules (Body::broken_rules, Terrain::from_features, validate() of the
// planner settings and the route, inputs in time order). Every message reads "FILE:LINE: element attribute:
// what is wrong", one line per problem.
//
// Defaults when absent: name = the file's stem; route.from = the terrain's start + 0.3 m, route.to = its end
// − 0.3 m (clamped inside the terrain).
//
// A path (<path>, optional): the walk follows it in the ground plane (x forward, y to the left, m) from its first
// point to its last, each inner corner rounded by an arc of cornerRadius. The terrain's features are laid end to
// end along it (PathTerrain, path_terrain.hpp): every x of the terrain and the route (startX, route from/to, an
// input's goal) is then an arc length along the path, 0 at its first point, and the terrain's width is the
// strip's. The route defaults to the whole path (from 0 to its length) and must stay on it. Refused, besides what
// GroundPath and PathTerrain refuse: a corner radius below min_corner_radius (plane_walk.hpp) for the longest
// step the walk may take. Without a path the walk is straight along x, as it always was.
//
// A height field (<terrain><heightField xDimension yDimension xSpacing ySpacing originX originY heights/>
// </terrain>): the whole terrain is a grid of heights over the ground plane (HeightGrid, height_field.hpp; X3D
// ElevationGrid's fields in the engine frame, x forward and y left, heights x fastest), alone in its terrain (no
// other feature, no startX or startHeight), and the world needs a path across it (two points make a straight
// walk). The walk is planned on the field's height under the path's centre line (field_profile,
// path_terrain.hpp) and its feet stand on the field itself; the terrain's width is the path's strip, which must
// lie on the grid. Refused, each naming the heightField's line and attribute: a dimension below 2, more than
// max_height_field_points grid points (before the heights are read: the dimensions are checked first, before
// the schema, so a 10^4 by 10^4 grid costs nothing), a height count that does not match the dimensions, a
// height that is not a finite number, a triangle steeper than max_standing_slope (35 degrees), a grid without a
// path or a path whose strip leaves it.
//
// Safety: the parser never loads external entities, DTDs or anything from the network, refuses any DOCTYPE
// (so no entity expansion), and refuses input over max_world_bytes.
//
// This module knows world files only; the scene (stride::x3d) is made from a Terrain and a Motion and knows
// nothing of them.

#include <optional>
#include <string>
#include <vector>

#include "stride/body.hpp"
#include "stride/height_field.hpp"
#include "stride/motion.hpp"
#include "stride/path_terrain.hpp"
#include "stride/planner.hpp"
#include "stride/result.hpp"
#include "stride/terrain.hpp"

namespace stride {

inline constexpr std::size_t max_world_bytes = 16u << 20;  // 16 MiB

// <path>: the walk's path in the ground plane, as the file gives it (checked by GroundPath::from_waypoints).
struct WorldPath {
  std::vector<glm::dvec2> points;  // waypoints, ground plane (x forward, y left), m
  double corner_radius = 0;        // m
};

// What a world file says, as plain data (not yet checked: see LoadedWorld).
struct World {
  std::string name;
  std::vector<TerrainFeature> features;  // in order along the walk
  double start_x = 0;                    // where the terrain starts, engine frame, m
  double start_height = 0;               // its height there, m
  double width = 1.2;                    // terrain width across the walk, for scenes only, m
  Body body;
  PlannerSettings planner;
  WalkOptions walk;
  std::optional<HeightGrid> height_field;  // the whole terrain when set (features then empty), engine frame
  std::optional<WorldPath> path;           // none: the walk goes straight along x
  Route route;                             // with a path: arc lengths along it, m
  std::vector<WalkInput> inputs;           // ordered by `at`
};

namespace world_detail {
struct Access;
}

// A world that passed every check, with the Terrain built from its features (the profile the walk is
// planned on, along x or along the path's arc length) and, when it has a path, that terrain laid along it.
// Only the readers and load_world make one, so there is no half-checked or half-built world: to change a
// field, copy world(), change it and load_world() the copy.
class LoadedWorld {
 public:
  const World& world() const { return world_; }
  const Terrain& terrain() const { return terrain_; }
  // The terrain laid along the world's path (over its height field when it has one, PathTerrain::field());
  // nothing when the world has no path.
  const std::optional<PathTerrain>& path_terrain() const { return path_terrain_; }

 private:
  friend struct world_detail::Access;
  LoadedWorld(World world, Terrain terrain, std::optional<PathTerrain> path_terrain)
      : world_(std::move(world)), terrain_(std::move(terrain)), path_terrain_(std::move(path_terrain)) {}
  World world_;
  Terrain terrain_;
  std::optional<PathTerrain> path_terrain_;
};

// Reads and checks a world file. Error kind invalid_argument (bad file or world; one line per problem, each
// "FILE:LINE: ...") or io (the file cannot be read; the message names the path).
Result<LoadedWorld> read_world_file(const std::string& path);
// The same for text in memory; `name_for_messages` stands for the file name in messages.
Result<LoadedWorld> read_world_string(const std::string& text, const std::string& name_for_messages);

// Checks a world built in memory (a generated one, or one changed after reading) by the engine's rules and
// builds its terrain. Messages have no lines and begin with the world's name ("world" when it has none).
Result<LoadedWorld> load_world(World world);

// Writes the world as a world file (a document read_world_string accepts and reads back to the same world).
// Body, planner and motion fields equal to their defaults are left out.
std::string write_world(const World& world);
// The same into a file, atomically (stride::files): on failure (kind io, naming the path) nothing is left at
// `path` and an existing file stays as it was.
Status write_world_file(const std::string& path, const World& world);

// The schema (worlds/world.xsd), built into the library.
const char* world_schema();
// `xsd` with its settings types (<body>, <planner> and its <weights>, <motion>) made anew from the field
// tables (stride/fields.hpp): the part between the markers "Generated from the field tables" and "End of
// the generated part" replaced; `xsd` itself when it has no markers. worlds/world.xsd is its own result
// (WorldSchema.SettingsComeFromTheFieldTables; tools/embed-world-schema.sh rewrites it).
std::string with_generated_settings_schema(const std::string& xsd);

}  // namespace stride
