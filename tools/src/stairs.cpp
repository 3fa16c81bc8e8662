// stride stairs -o FILE: generates a staircase world; writes it as a world file (.xml) or walks it and writes
// the scene straight away (any scene extension).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/common.hpp>
#include <iostream>
#include <memory>
#include <numbers>

#include "commands.hpp"
#include "stride/files/files.hpp"
#include "stride/files/number_text.hpp"
#include "stride/plane_walk.hpp"

namespace stride::cli {

namespace {

struct StairsCommandOptions {
  std::string output;
  std::string name;
  int count = 6;
  double rise = 0.15;
  double tread = 0.30;
  double landing = 1.2;
  double lead = 1.5;
  double width = 1.2;
  int flights = 1;
  int turn = 0;  // degrees to the left on each landing: 0 (straight), 90 (L-shaped), 180 (U-shaped)
  bool flights_given = false;
  bool up = false, down = false, up_down = false;
  WorldOverrides overrides;
  SceneOptions scene;
};

// A landing the path turns on: where it starts along the terrain (arc length) and how long it is, m.
struct TurningLanding {
  double start = 0, length = 0;
};

// How long a landing must be to hold a turn of `corners` quarter turns of `radius`, half the width before and
// after it, and 0.1 m to spare at each end, m.
double turning_landing_length(int corners, double radius, double width) {
  return corners * 0.5 * std::numbers::pi * radius + width + 0.2;
}

// The path of a staircase that turns left by `corners` quarter turns on each turning landing, from (0, 0)
// along +x to arc length `end`: each turn centred on its landing, as 90 degree corners of `radius` (a U turn
// is two, with no straight piece between them). Each waypoint is a corner's point: `virtual_s` is the arc
// length the current leg would have at its waypoint if the corner were sharp.
std::vector<glm::dvec2> turning_path(const std::vector<TurningLanding>& landings, int corners, double radius,
                                     double end) {
  const double quarter = 0.5 * std::numbers::pi * radius;
  std::vector<glm::dvec2> points{{0, 0}};
  glm::dvec2 direction{1, 0};
  double virtual_s = 0;
  for (const TurningLanding& landing : landings) {
    const double turn_start = landing.start + 0.5 * (landing.length - corners * quarter);
    for (int j = 0; j < corners; ++j) {
      const double arc_start = turn_start + j * quarter;
      points.push_back(points.back() + (arc_start + radius - virtual_s) * direction);
      direction = {-direction.y, direction.x};  // a quarter turn to the left
      virtual_s = arc_start + quarter - radius;
    }
  }
  points.push_back(points.back() + (end - virtual_s) * direction);
  return points;
}

// Lead-in flat, the flights (landings between them), for up-down a landing at the top and the flights down,
// then a flat run-out; the route from 0.3 m in to 0.5 m before the end. With a turn, every landing turns the
// path left (as quarter turns of the smallest radius the walk's steps can follow, rounded up to 5 cm) and is
// made long enough for it; the terrain then starts 0.3 m behind the walker, who stands at the path's first
// point, and the route is the whole path.
World staircase(const StairsCommandOptions& o) {
  World world;
  const char* mode = o.up_down ? "up-down" : o.down ? "down" : "up";
  if (!o.name.empty()) {
    world.name = o.name;
  } else {
    const std::string turn = o.turn != 0 ? "-turn" + std::to_string(o.turn) : "";
    world.name = std::string("stairs-") + mode + turn + "-" + std::to_string(o.flights) + "x" +
                 std::to_string(o.count) + "-rise" + files::general(o.rise, 3) + "-tread" +
                 files::general(o.tread, 3);
  }
  world.width = o.width;
  apply_overrides(o.overrides, world);
  const int corners = o.turn / 90;
  const double radius =
      std::ceil(min_corner_radius(preferred_step_length(body_for_gait(world.body, world.walk.gait))) * 20) /
      20;
  const double landing =
      corners > 0
          ? std::max(o.landing, std::ceil(turning_landing_length(corners, radius, o.width) * 100) / 100)
          : o.landing;
  if (corners > 0) world.start_x = -0.3;
  double x = world.start_x;  // where the next feature starts
  std::vector<TurningLanding> turning;
  const auto add = [&](TerrainFeature feature, bool is_landing) {
    const double before = x;
    world.features.push_back(std::move(feature));
    if (auto terrain = Terrain::from_features(world.features, world.start_x)) x = terrain->end_x();
    if (is_landing) turning.push_back({before, x - before});
  };
  add(TerrainFeature::flat(o.lead), false);
  auto flights = [&](double rise) {
    for (int f = 0; f < o.flights; ++f) {
      if (f > 0) add(TerrainFeature::flat(landing), true);
      add(TerrainFeature::stairs(o.count, rise, o.tread), false);
    }
  };
  if (o.up_down) {
    flights(o.rise);
    add(TerrainFeature::flat(landing), true);
    flights(-o.rise);
  } else {
    flights(o.down ? -o.rise : o.rise);
  }
  add(TerrainFeature::flat(o.lead), false);
  const double end = std::round((x - 0.5) * 1000) / 1000;
  if (corners == 0) {
    world.route = {0.3, end};
    return world;
  }
  world.path = WorldPath{turning_path(turning, corners, radius, end), radius};
  // Waypoints to the millimetre, as a person would write them (the landings have 0.1 m to spare).
  for (glm::dvec2& p : world.path->points) p = glm::round(p * 1000.0) / 1000.0;
  world.route.from = 0;
  // The whole path, its length rounded down to the millimetre (a route must not pass the path's end).
  if (auto path = GroundPath::from_waypoints(world.path->points, radius))
    world.route.to = std::floor(path->length() * 1000) / 1000;
  return world;
}

int run_stairs(const StairsCommandOptions& given) {
  StairsCommandOptions options = given;
  // A turn needs a landing: two flights unless --flights says how many.
  if (options.turn != 0 && !options.flights_given) options.flights = 2;
  if (options.turn != 0 && options.flights < 2 && !options.up_down) {
    std::cerr << "stride: --turn " << options.turn
              << " turns on a landing between flights: give --flights 2 or more (or --up-down)\n";
    return exit_usage;
  }
  auto loaded = load_world(staircase(options));
  if (!loaded) {
    return report(loaded.error());
  }
  const World& world = loaded->world();
  if (ends_with(options.output, ".xml")) {
    // Through the reader once, so a world the reader would refuse is never written.
    const std::string text = write_world(world);
    if (auto back = read_world_string(text, options.output); !back) {
      std::cerr << "stride: internal error, the generated world does not read back:\n"
                << back.error().message << '\n';
      return exit_failure;
    }
    if (auto status = files::write_file_atomically(options.output, text); !status) {
      return report(status.error());
    }
    std::printf("%s: %zu terrain features, route %.2f -> %.2f m -> %s\n", world.name.c_str(),
                world.features.size(), world.route.from, world.route.to, options.output.c_str());
    return exit_ok;
  }
  if (options.scene.format.empty() && !x3d::format_from_path(options.output)) {
    std::cerr
        << "stride: " << options.output
        << ": unknown output type; use .xml for a world file, or .x3d, .wrl, .html, .xite.html for a scene\n";
    return exit_usage;
  }
  int exit_code = exit_ok;
  auto walked = walk_world(*loaded, exit_code);
  if (!walked) return exit_code;
  if (int code = write_scene(options.output, *loaded, walked->motion, options.scene); code != exit_ok)
    return code;
  std::printf("%s: %zu steps, %.2f s of walking, planned in %s -> %s\n", world.name.c_str(),
              step_count(walked->motion), walked->motion.duration, format_seconds(walked->seconds).c_str(),
              options.output.c_str());
  return exit_ok;
}

}  // namespace

CLI::App* setup_stairs(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<StairsCommandOptions>();
  CLI::App* command = app.add_subcommand(
      "stairs",
      "Generate a staircase world: write it as a world file (.xml) or walk it straight into a scene");
  command
      ->add_option("-o,--output", options->output,
                   "World file (.xml) or scene (.x3d, .wrl, .html, .xite.html)")
      ->required();
  command->add_option("--count", options->count, "Risers per flight")
      ->check(CLI::Range(1, 200))
      ->capture_default_str();
  command->add_option("--rise", options->rise, "Height of each riser, m")
      ->check(CLI::Range(0.01, 0.5))
      ->capture_default_str();
  command->add_option("--tread", options->tread, "Depth of each tread, m")
      ->check(CLI::Range(0.05, 5.0))
      ->capture_default_str();
  command
      ->add_option("--landing", options->landing, "Length of the landing between flights and at the top, m")
      ->check(CLI::Range(0.05, 50.0))
      ->capture_default_str();
  command->add_option("--lead", options->lead, "Level ground before the first and after the last flight, m")
      ->check(CLI::Range(0.8, 50.0))
      ->capture_default_str();
  command
      ->add_option("--width", options->width,
                   "Width of the stairs across the walk, m (the terrain's width in the scene)")
      ->check(CLI::Range(0.2, 20.0))
      ->capture_default_str();
  CLI::Option* flights = command
                             ->add_option("--flights", options->flights,
                                          "Flights (each way for --up-down), landings between them")
                             ->check(CLI::Range(1, 20))
                             ->capture_default_str();
  command
      ->add_option("--turn", options->turn,
                   "Turn left by this many degrees on every landing: 90 makes an L-shaped staircase, 180 a "
                   "U-shaped one (the world gets a path whose corners have the smallest radius the walk's "
                   "steps can follow, rounded up to 5 cm; each landing is made long enough to hold its turn; "
                   "--flights defaults to 2)")
      ->check(CLI::IsMember({0, 90, 180}))
      ->capture_default_str();
  auto* up = command->add_flag("--up", options->up, "Stairs going up (the default)");
  auto* down = command->add_flag("--down", options->down, "Stairs going down");
  auto* up_down = command->add_flag("--up-down", options->up_down, "Up, a landing, and down again");
  up->excludes(down)->excludes(up_down);
  down->excludes(up_down);
  command->add_option("--name", options->name,
                      "World name (default from the parameters, e.g. stairs-up-1x6-rise0.15-tread0.3)");
  add_world_overrides(command, options->overrides, "Body, planner and motion (written into the world)", "");
  add_scene_options(command, options->scene);
  command->footer(
      std::string(
          "The world: --lead m of level ground, the flights, --lead m again; the route from 0.3 m in to "
          "0.5 m\n"
          "before the end. A .xml output is that world file; any scene extension walks it and writes "
          "the scene.\n"
          "Examples:\n"
          "  stride stairs --up-down --count 8 --rise 0.17 --tread 0.30 -o worlds/my-stairs.xml\n"
          "  stride stairs --down --flights 2 -o stairs-down.x3d\n"
          "  stride stairs --turn 90 -o l-staircase.xml      (a flight, a landing turning left, a flight)\n"
          "  stride stairs --turn 180 -o u-stairs.x3d        (the second flight beside the first)\n") +
      exit_codes_help);
  command->callback([options, flights, &exit_code] {
    options->flights_given = flights->count() > 0;
    exit_code = run_stairs(*options);
  });
  return command;
}

}  // namespace stride::cli
