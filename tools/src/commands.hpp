#pragma once
// The stride command: one file per subcommand (walk.cpp, plan.cpp, stairs.cpp, plot.cpp), each with an
// options struct, setup_x (declares the subcommand and its options on the app) and run_x (does the work,
// returns the exit code). main.cpp parses and dispatches. common.cpp has what the subcommands share.
//
// Exit codes: 0 done; 2 bad usage or bad world; 3 no feasible plan; 1 anything else (I/O).

#include <CLI/CLI.hpp>
#include <chrono>
#include <optional>
#include <string>

#include "stride/motion.hpp"
#include "stride/x3d/export.hpp"
#include "stride/x3d/world.hpp"

namespace stride::cli {

enum Exit : int { exit_ok = 0, exit_failure = 1, exit_usage = 2, exit_no_plan = 3 };

// Options every command that walks a world accepts; each overrides the world's value when given.
struct WorldOverrides {
  double fps = 30;
  std::string lookahead;  // "1".."6" or "auto"
  std::string search;     // "paper" or "optimal"
  double speed = 1.3;
  double step_length = 0.65;
  CLI::Option* fps_option = nullptr;
  CLI::Option* speed_option = nullptr;
  CLI::Option* step_length_option = nullptr;
};
void add_world_overrides(CLI::App* command, WorldOverrides& overrides);
void apply_overrides(const WorldOverrides& overrides, x3d::World& world);

// Scene options of walk (and stairs when it writes a scene).
struct SceneOptions {
  std::string format;  // empty: from the output's extension
  std::string x3d_version = "3.3";
  bool no_reduce = false;
  bool markers = false;
  bool pelvis_path = false;
  bool once = false;
  std::string title;
};
void add_scene_options(CLI::App* command, SceneOptions& options);

// Reads the world (printing the problems on failure); exit code in `exit_code` when it fails.
std::optional<x3d::World> load_world(const std::string& path, int& exit_code);

struct TimedWalk {
  Motion motion;
  double seconds = 0;  // planning and synthesis, wall clock
};
// Plans and synthesises the world's walk; prints the reason on failure: no plan (exit 3, naming the x where
// the walk is blocked), invalid settings (exit 2).
std::optional<TimedWalk> walk_world(const x3d::World& world, int& exit_code);

// Writes a scene of the walk to `path` (format from `options.format` or the extension); prints why on
// failure.
int write_scene(const std::string& path, const x3d::World& world, const Motion& motion,
                const SceneOptions& options);

// Writes `text` to `path` by way of a temporary file and a rename: on failure nothing is left at `path` and
// an existing file there stays as it was. Returns an empty string, or what went wrong.
std::string write_file_atomically(const std::string& path, const std::string& text);

// Steps of a walk: footholds after the two standing feet, the closing one not counted.
std::size_t step_count(const Motion& motion);

std::string format_seconds(double seconds);  // "12 ms", "1.4 s"

// One per subcommand: declares it on `app`; its callback runs it and stores its exit code in `exit_code`.
CLI::App* setup_walk(CLI::App& app, int& exit_code);
CLI::App* setup_plan(CLI::App& app, int& exit_code);
CLI::App* setup_stairs(CLI::App& app, int& exit_code);
CLI::App* setup_plot(CLI::App& app, int& exit_code);

}  // namespace stride::cli
