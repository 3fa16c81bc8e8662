// stride stairs -o FILE: generates a staircase world; writes it as a world file (.xml) or walks it and writes
// the scene straight away (any scene extension).

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "stride/files/files.hpp"
#include "stride/files/number_text.hpp"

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
  bool up = false, down = false, up_down = false;
  WorldOverrides overrides;
  SceneOptions scene;
};

// Lead-in flat, the flights (landings between them), for up-down a landing at the top and the flights down,
// then a flat run-out; the route from 0.3 m in to 0.5 m before the end.
World staircase(const StairsCommandOptions& o) {
  World world;
  const char* mode = o.up_down ? "up-down" : o.down ? "down" : "up";
  if (!o.name.empty()) {
    world.name = o.name;
  } else {
    world.name = std::string("stairs-") + mode + "-" + std::to_string(o.flights) + "x" +
                 std::to_string(o.count) + "-rise" + files::general(o.rise, 3) + "-tread" +
                 files::general(o.tread, 3);
  }
  world.width = o.width;
  world.features.push_back(TerrainFeature::flat(o.lead));
  auto flights = [&](double rise) {
    for (int f = 0; f < o.flights; ++f) {
      if (f > 0) world.features.push_back(TerrainFeature::flat(o.landing));
      world.features.push_back(TerrainFeature::stairs(o.count, rise, o.tread));
    }
  };
  if (o.up_down) {
    flights(o.rise);
    world.features.push_back(TerrainFeature::flat(o.landing));
    flights(-o.rise);
  } else {
    flights(o.down ? -o.rise : o.rise);
  }
  world.features.push_back(TerrainFeature::flat(o.lead));
  world.route.from = 0.3;
  if (auto terrain = Terrain::from_features(world.features))
    world.route.to = std::round((terrain->end_x() - 0.5) * 1000) / 1000;
  apply_overrides(o.overrides, world);
  return world;
}

int run_stairs(const StairsCommandOptions& options) {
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
  command
      ->add_option("--flights", options->flights, "Flights (each way for --up-down), landings between them")
      ->check(CLI::Range(1, 20))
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
          "  stride stairs --down --flights 2 -o stairs-down.x3d\n") +
      exit_codes_help);
  command->callback([options, &exit_code] { exit_code = run_stairs(*options); });
  return command;
}

}  // namespace stride::cli
