// stride walk WORLD -o OUT: plans and synthesises the world's walk and writes it as a scene.

#include <iostream>
#include <memory>

#include "commands.hpp"

namespace stride::cli {

namespace {

struct WalkCommandOptions {
  std::string world;
  std::string output;
  WorldOverrides overrides;
  SceneOptions scene;
  bool quiet = false;
};

int run_walk(const WalkCommandOptions& options) {
  int exit_code = exit_ok;
  auto world = load_world(options.world, exit_code);
  if (!world) return exit_code;
  apply_overrides(options.overrides, *world);
  auto walked = walk_world(*world, exit_code);
  if (!walked) return exit_code;
  if (int code = write_scene(options.output, *world, walked->motion, options.scene); code != exit_ok)
    return code;
  if (!options.quiet) {
    const Motion& motion = walked->motion;
    const double end_x = motion.footsteps.empty() ? 0.0 : motion.footsteps.back().hold.x;
    std::printf("%s: %zu steps, %.2f s of walking to x = %.2f m, planned in %s -> %s\n", world->name.c_str(),
                step_count(motion), motion.duration, end_x, format_seconds(walked->seconds).c_str(),
                options.output.c_str());
  }
  return exit_ok;
}

}  // namespace

CLI::App* setup_walk(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<WalkCommandOptions>();
  CLI::App* command = app.add_subcommand(
      "walk",
      "Plan and synthesise a world's walk and write it as a scene (X3D, VRML97, X3DOM or X_ITE page)");
  command->add_option("world", options->world, "World file (worlds/*.xml)")->required();
  command
      ->add_option("-o,--output", options->output,
                   "Scene file: .x3d, .wrl, .html (X3DOM), .xite.html (X_ITE)")
      ->required();
  command->add_flag("-q,--quiet", options->quiet, "Print nothing when it works");
  add_world_overrides(command, options->overrides);
  add_scene_options(command, options->scene);
  command->footer(
      "Example: stride walk worlds/staircase.xml -o staircase.x3d --lookahead 3 --markers\n"
      "Prints one line: steps, duration and planning time. Exit codes: 0 done, 2 bad usage or world,\n"
      "3 no feasible plan (names the x where the walk is blocked), 1 I/O.");
  command->callback([options, &exit_code] { exit_code = run_walk(*options); });
  return command;
}

}  // namespace stride::cli
