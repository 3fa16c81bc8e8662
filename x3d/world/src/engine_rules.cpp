// The engine's rules applied to a world read from a file, each broken rule reported with the file, the line
// of the element it concerns and the world-file name of the field; and load_world for worlds built in memory.

#include <algorithm>
#include <cmath>
#include <optional>

#include "internal.hpp"
#include "stride/fields.hpp"
#include "stride/files/number_text.hpp"
#include "stride/plane_walk.hpp"
#include "stride/step.hpp"
#include "stride/world/world.hpp"

namespace stride {

namespace world_detail {

namespace {

// Each broken row of a settings table (fields.hpp) as "FILE:LINE: element attribute 'name': what is wrong",
// in the file's units (degrees for angles).
template <class S>
void add_broken_fields(std::span<const Field<S>> table, const S& settings, const std::string& at,
                       const char* element, std::vector<std::string>& problems) {
  for (const BrokenField<S>& broken : check_fields(table, settings)) {
    problems.push_back(at + attribute_problem(element, broken.row->attribute, what_is_wrong(broken, true)));
  }
}

// "route.from" -> "from".
std::string route_attribute(const std::string& engine_field) {
  return engine_field.substr(engine_field.rfind('.') + 1);
}

// The problems of one check, each already "FILE:LINE: ...".
using Problems = std::vector<std::string>;

// The line of the element a message is about, or the <world> line when that element is absent.
int line_or_world(int line, const WorldLines& lines) { return line ? line : lines.world; }

// The terrain's problem, on the line of the feature it names ("terrain feature 3 ...") when there is one.
std::string terrain_problem(const Error& e, const WorldLines& lines) {
  int line = lines.terrain;
  const std::string marker = "terrain feature ";
  if (e.field.starts_with(marker)) {
    const std::size_t index = static_cast<std::size_t>(std::atoi(e.field.c_str() + marker.size()));
    if (index >= 1 && index <= lines.features.size()) line = lines.features[index - 1];
  }
  return where(lines.file, line) + e.message;
}

// A message of GroundPath or PathTerrain on the line of what it names: "path point N" on that <point>'s line,
// "path: halfWidth" as the terrain's width (the strip's width is the terrain's), "terrain feature N" on the
// feature's line, anything else on the <path> line.
std::string path_problem(const Error& e, const WorldLines& lines) {
  const std::string point = "path point ";
  if (e.field.starts_with(point)) {
    const std::size_t index = static_cast<std::size_t>(std::atoi(e.field.c_str() + point.size()));
    const int line =
        index >= 1 && index <= lines.path_points.size() ? lines.path_points[index - 1] : lines.path;
    return where(lines.file, line_or_world(line, lines)) + e.field + ": " + e.message;
  }
  if (e.field == "path: cornerRadius")
    return where(lines.file, line_or_world(lines.path, lines)) +
           attribute_problem("path", "cornerRadius", e.message);
  if (e.field == "path: halfWidth")
    return where(lines.file, line_or_world(lines.terrain, lines)) +
           attribute_problem("terrain", "width", "half of it " + e.message);
  if (e.field.starts_with("terrain feature ")) {
    Error named = e;
    named.message = e.field + " " + e.message;
    return terrain_problem(named, lines);
  }
  return where(lines.file, line_or_world(lines.path, lines)) + "path: " + e.message;
}

// Whether the path turns anywhere (an arc, or two straight pieces meeting at an angle).
bool turns(const GroundPath& path) {
  const auto pieces = path.pieces();
  for (const PathPiece& piece : pieces)
    if (piece.curvature != 0 || piece.start_heading != pieces.front().start_heading) return true;
  return false;
}

// The longest preferred step the walk may take: the body's, or one an input sets (a step length, or a speed
// when the step length follows it). The corner rule is about the steps the walk prefers; the planner keeps
// level steps near them.
double longest_preferred_step(const World& world) {
  Body body = body_for_gait(world.body, world.walk.gait);
  double longest = preferred_step_length(body);
  for (const WalkInput& input : world.inputs) {
    if (input.speed) body.gait.speed = *input.speed;
    if (input.step_length) body.gait.step_length = *input.step_length;
    body = body_for_gait(body, world.walk.gait);
    longest = std::max(longest, preferred_step_length(body));
  }
  return longest;
}

// A path that turns needs corners a walk can follow within its turning limit (plane_walk.hpp).
void check_corner_radius(const World& world, const GroundPath& path, const WorldLines& lines,
                         Problems& problems) {
  using files::general;
  const double step = longest_preferred_step(world), least = min_corner_radius(step);
  // A body the rules refuse has no step length to speak of: its own problem is reported.
  if (!std::isfinite(least) || !turns(path) || path.corner_radius() >= least) return;
  problems.push_back(where(lines.file, line_or_world(lines.path, lines)) +
                     attribute_problem("path", "cornerRadius",
                                       "is " + general(path.corner_radius()) + " m; a walk with " +
                                           files::fixed(step, 2) + " m steps turns its feet at most " +
                                           general(max_turn_per_step / degrees) +
                                           " degrees a stride, so its corners need a radius of at least " +
                                           files::fixed(std::ceil(least * 100) / 100, 2) + " m"));
}

// The world's terrain laid along its path, or nothing (and the problem) when the path or the laying fails.
// Nothing is laid when the terrain did not build (its own problem is reported).
std::optional<PathTerrain> lay_path(const World& world, const Terrain* terrain, const WorldLines& lines,
                                    Problems& problems) {
  const auto path = build_path(world);
  if (!path) return std::nullopt;
  if (!*path) {
    problems.push_back(path_problem(path->error(), lines));
    return std::nullopt;
  }
  check_corner_radius(world, **path, lines, problems);
  if (!terrain) return std::nullopt;
  auto laid = PathTerrain::lay(**path, *terrain, world.width / 2);
  if (!laid) {
    problems.push_back(path_problem(laid.error(), lines));
    return std::nullopt;
  }
  return std::move(laid).value();
}

// A HeightField message ("height field: xCount" ...) on the heightField's line, naming the world-file
// attribute.
std::string field_problem(const Error& e, const WorldLines& lines) {
  const std::pair<const char*, const char*> names[] = {{"xCount", "xDimension"}, {"yCount", "yDimension"},
                                                       {"xSpacing", "xSpacing"}, {"ySpacing", "ySpacing"},
                                                       {"origin", "originX"},    {"heights", "heights"}};
  const std::string prefix = "height field: ";
  std::string attribute = "heights";
  for (const auto& [engine, file] : names)
    if (e.field == prefix + engine) attribute = file;
  return where(lines.file, line_or_world(lines.height_field, lines)) +
         attribute_problem("heightField", attribute, e.message);
}

// The world's path across its height field, or nothing (and the problems) when the field, the path or the
// strip on the grid fails.
std::optional<PathTerrain> lay_over_field(const World& world, const WorldLines& lines, Problems& problems) {
  auto field = HeightField::from_grid(*world.height_field);
  if (!field) problems.push_back(field_problem(field.error(), lines));
  const auto path = build_path(world);
  if (!path) {
    problems.push_back(
        where(lines.file, line_or_world(lines.height_field, lines)) +
        "heightField: a height field needs a <path> across it (two points make a straight walk)");
    return std::nullopt;
  }
  if (!*path) {
    problems.push_back(path_problem(path->error(), lines));
    return std::nullopt;
  }
  check_corner_radius(world, **path, lines, problems);
  if (!field) return std::nullopt;
  auto laid = PathTerrain::over_field(**path, std::move(field).value(), world.width / 2);
  if (!laid) {
    problems.push_back(path_problem(laid.error(), lines));
    return std::nullopt;
  }
  return std::move(laid).value();
}

void check_settings(const World& world, const WorldLines& lines, Problems& problems) {
  if (!std::isfinite(world.width) || world.width <= 0 || world.width > 100) {
    problems.push_back(where(lines.file, lines.terrain) +
                       attribute_problem("terrain", "width", "must be in (0, 100] m"));
  }
  const std::string planner_at = where(lines.file, line_or_world(lines.planner, lines));
  add_broken_fields<PlannerSettings>(planner_fields, world.planner, planner_at, "planner", problems);
  const std::string weights_at = lines.weights ? where(lines.file, lines.weights) : planner_at;
  add_broken_fields<CostWeights>(cost_weight_fields, world.planner.weights, weights_at, "weights", problems);
  add_broken_fields<WalkOptions>(walk_fields, world.walk,
                                 where(lines.file, line_or_world(lines.motion, lines)), "motion", problems);
}

// Valid by the planner's rules, inside the terrain, and the start standable (that last only when nothing
// else is wrong: it needs a valid body). `terrain` is null when the terrain did not build.
void check_route(const World& world, const Terrain* terrain, const PathTerrain* laid, const WorldLines& lines,
                 Problems& problems) {
  using files::general;
  const std::string at = where(lines.file, line_or_world(lines.route, lines));
  // With a path the route is arc lengths along it, and stays on it (0 to its length).
  const auto beyond_path = [&](double s) { return laid && (s < 0 || s > laid->path().length()); };
  const std::string path_range =
      laid ? "(it runs from 0 to " + general(laid->path().length()) + " m along the path)" : "";
  const Route& route = world.route;
  if (auto status = validate(route); !status) {
    problems.push_back(
        at + attribute_problem("route", route_attribute(status.error().field), status.error().message));
  } else if (!terrain && lines.route == 0) {
    // The terrain did not build, so the route's defaults could not be set: nothing more to say about it.
  } else if (route.to <= route.from) {
    problems.push_back(at + attribute_problem("route", "to",
                                              general(route.to) + " must be ahead of 'from' (" +
                                                  general(route.from) + "): walks go forward, +x"));
  } else if (beyond_path(route.from) || beyond_path(route.to)) {
    const bool from = beyond_path(route.from);
    problems.push_back(
        at + attribute_problem("route", from ? "from" : "to",
                               general(from ? route.from : route.to) + " is off the path " + path_range));
  } else if (terrain) {
    const std::string range = "[" + general(terrain->start_x()) + ", " + general(terrain->end_x()) + "]";
    const auto outside = [&](double x) { return x < terrain->start_x() || x > terrain->end_x(); };
    if (outside(route.from)) {
      problems.push_back(
          at + attribute_problem("route", "from", general(route.from) + " is outside the terrain " + range));
    } else if (outside(route.to)) {
      problems.push_back(
          at + attribute_problem("route", "to", general(route.to) + " is outside the terrain " + range));
    } else if (problems.empty() && !foothold_at(*terrain, world.body, route.from)) {
      problems.push_back(at + attribute_problem("route", "from",
                                                "the feet cannot stand at x = " + general(route.from) +
                                                    " (the sole, with the edge margin, is not wholly on one "
                                                    "level surface)"));
    }
  }
}

// In time order, and each leaves a valid body.
void check_inputs(const World& world, const Terrain* terrain, const PathTerrain* laid,
                  const WorldLines& lines, Problems& problems) {
  Body body = world.body;
  for (std::size_t i = 0; i < world.inputs.size(); ++i) {
    const WalkInput& input = world.inputs[i];
    const std::string at = where(lines.file, i < lines.inputs.size() ? lines.inputs[i] : lines.world);
    if (!std::isfinite(input.at) || input.at < 0) {
      problems.push_back(at + attribute_problem("input", "at", "must be a time >= 0 s"));
    } else if (i > 0 && input.at < world.inputs[i - 1].at) {
      problems.push_back(at + attribute_problem("input", "at",
                                                "inputs must be in time order (this one is earlier than the "
                                                "one before it)"));
    }
    if (input.speed) body.gait.speed = *input.speed;
    if (input.step_length) body.gait.step_length = *input.step_length;
    if (input.lift_height) body.gait.lift_height = *input.lift_height;
    add_broken_fields<Body>(body_fields, body, at, "input", problems);
    if (input.goal) {
      if (auto status = validate(Route{world.route.from, *input.goal}); !status) {
        problems.push_back(at + attribute_problem("input", "goal", status.error().message));
      } else if (terrain && (*input.goal < terrain->start_x() || *input.goal > terrain->end_x())) {
        problems.push_back(at + attribute_problem("input", "goal", "outside the terrain"));
      } else if (laid && (*input.goal < 0 || *input.goal > laid->path().length())) {
        problems.push_back(at + attribute_problem("input", "goal", "off the path (an arc length along it)"));
      }
    }
  }
}

}  // namespace

std::optional<Result<GroundPath>> build_path(const World& world) {
  if (!world.path) return std::nullopt;
  return GroundPath::from_waypoints(world.path->points, world.path->corner_radius);
}

Error world_error(const std::vector<std::string>& problems, std::string field) {
  std::string message;
  for (std::size_t i = 0; i < problems.size(); ++i) {
    if (i) message += '\n';
    message += problems[i];
  }
  return Error::invalid_argument(std::move(field), std::move(message));
}

Result<LoadedWorld> check_engine_rules(World world, Result<Terrain> terrain, const WorldLines& lines) {
  Problems problems;
  add_broken_fields<Body>(body_fields, world.body, where(lines.file, line_or_world(lines.body, lines)),
                          "body", problems);
  const bool over_field = world.height_field.has_value();
  if (!terrain && !over_field) problems.push_back(terrain_problem(terrain.error(), lines));
  if (over_field && !world.features.empty())
    problems.push_back(where(lines.file, line_or_world(lines.height_field, lines)) +
                       "heightField: a height field is the whole terrain; the world has " +
                       std::to_string(world.features.size()) + " terrain feature(s) beside it");
  check_settings(world, lines, problems);
  // Over a height field the terrain the walk is planned on is the field's profile under the path.
  std::optional<PathTerrain> laid = over_field
                                        ? lay_over_field(world, lines, problems)
                                        : lay_path(world, terrain ? &*terrain : nullptr, lines, problems);
  if (over_field) terrain = laid ? Result<Terrain>(laid->profile()) : terrain;
  const Terrain* built = terrain ? &*terrain : nullptr;
  // A path that failed to build or lay leaves the route unchecked against it: the path's problem is said.
  const bool path_failed = (world.path || over_field) && !laid;
  if (!path_failed) check_route(world, built, laid ? &*laid : nullptr, lines, problems);
  check_inputs(world, built, laid ? &*laid : nullptr, lines, problems);
  if (!problems.empty()) return world_error(problems);
  return Access::make(std::move(world), std::move(terrain).value(), std::move(laid));
}

}  // namespace world_detail

Result<LoadedWorld> load_world(World world) {
  world_detail::WorldLines lines;
  lines.file = world.name.empty() ? std::string("world") : world.name;
  auto terrain = world.height_field
                     ? Result<Terrain>(Error::invalid_argument("terrain", "a height field"))
                     : Terrain::from_features(world.features, world.start_x, world.start_height);
  return world_detail::check_engine_rules(std::move(world), std::move(terrain), lines);
}

}  // namespace stride
