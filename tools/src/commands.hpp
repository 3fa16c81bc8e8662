#pragma once
// The stride command: one file per subcommand (walk.cpp, plan.cpp, stairs.cpp, plot.cpp), each with an
// options struct, setup_x (declares the subcommand and its options on the app) and run_x (does the work,
// returns the exit code). main.cpp parses and dispatches. common.cpp has what the subcommands share.
//
// Exit codes: 0 done; 2 bad usage or bad world; 3 no feasible plan; 1 anything else (I/O).

#include <CLI/CLI.hpp>
#include <chrono>
#include <functional>
#include <list>
#include <optional>
#include <string>

#include "stride/motion.hpp"
#include "stride/world/world.hpp"
#include "stride/x3d/export.hpp"

namespace stride::cli {

enum Exit : int { exit_ok = 0, exit_failure = 1, exit_usage = 2, exit_no_plan = 3, exit_no_web_player = 4 };

// The one place an error becomes an exit code: the file system failed (io) 1; the user's file, options or
// world (invalid_argument) 2; no way on (no_plan, infeasible, unreachable) 3.
int exit_code_for(const Error& error);
// Prints "stride: MESSAGE" to stderr and returns exit_code_for(error).
int report(const Error& error);

// Options every command that walks a world accepts (--fps, --lookahead, --search, --gait, --speed,
// --step-length); each overrides the world's value when given. Each is a row of a field table
// (stride/fields.hpp), which gives its help (doc, unit, range, default), its check and how it is set.
struct WorldOverrides {
  struct Given {
    std::string text;  // as on the command line, in the file's units (degrees for angles)
    CLI::Option* option = nullptr;
    std::function<void(const std::string& text, World& world)> apply;  // sets the row's field
  };
  std::list<Given> options;  // a list: CLI11 keeps a reference to each text
};
// `group` heads the options in --help; `defaults` says where a value left out comes from, before the
// engine's default ("the world's, else ").
void add_world_overrides(CLI::App* command, WorldOverrides& overrides,
                         const std::string& group = "World overrides (each replaces the world file's value)",
                         const std::string& defaults = "the world's, else ");
void apply_overrides(const WorldOverrides& overrides, World& world);

// Scene options of walk (and stairs when it writes a scene).
struct SceneOptions {
  std::string format;       // empty: from the output's extension
  std::string x3d_version;  // one of x3d::scene_option_fields' choices (add_scene_options sets the default)
  std::string figure;       // auto | skin | segments | skeleton (add_scene_options sets the default)
  bool no_reduce = false;
  bool markers = false;
  bool pelvis_path = false;
  bool once = false;
  std::string title;
  std::string url;          // X3D identifier meta
  std::string web_runtime;  // cdn | local | embed (add_scene_options sets the default)
  std::string web_dir;      // where tools/setup-web.sh installed the players (holds node_modules)
};
void add_scene_options(CLI::App* command, SceneOptions& options);

// The world file argument of walk, plan and plot.
void add_world_argument(CLI::App* command, std::string& world);

// The exit codes, for the end of each command's --help.
inline constexpr const char* exit_codes_help =
    "Exit codes: 0 done; 2 bad usage or bad world (the message names FILE:LINE and the field);\n"
    "3 no feasible plan (the message names the x where the walk is blocked); 1 anything else (I/O);\n"
    "4 --web-runtime local or embed and the web player's npm package not found (tools/setup-web.sh).\n"
    "A failed command never leaves a partial output file; an existing one stays as it was.";

// Reads and checks the world file (printing the problems on failure); exit code in `exit_code` when it fails.
std::optional<LoadedWorld> open_world(const std::string& path, int& exit_code);

struct TimedWalk {
  Motion motion;
  double seconds = 0;  // planning and synthesis, wall clock
};
// Plans and synthesises the world's walk; prints the reason on failure: no plan (exit 3, naming the x where
// the walk is blocked), invalid settings (exit 2).
std::optional<TimedWalk> walk_world(const LoadedWorld& loaded, int& exit_code);

// A world read from its file with the overrides applied (and checked again with them), and its walk.
struct WalkedWorld {
  LoadedWorld loaded;
  TimedWalk walked;
};
// open_world, apply_overrides (then load_world, which checks the changed world) and walk_world in turn;
// nothing (and the exit code in `exit_code`) when one fails, having printed why.
std::optional<WalkedWorld> load_and_walk(const std::string& path, const WorldOverrides& overrides,
                                         int& exit_code);

// Writes a scene of the walk to `path` (format from `options.format` or the extension); prints why on
// failure.
int write_scene(const std::string& path, const LoadedWorld& loaded, const Motion& motion,
                const SceneOptions& options);

// Steps of a walk: footholds after the two standing feet, the closing one not counted.
std::size_t step_count(const Motion& motion);

// True when `text` ends with `suffix`, letter case aside (".SVG" ends with ".svg").
bool ends_with(const std::string& text, const std::string& suffix);

std::string format_seconds(double seconds);  // "12 ms", "1.4 s"

// The planner's look-ahead as the user writes it: "auto" or "1".."6".
std::string lookahead_text(const PlannerSettings& planner);

// Footstep i's case in tables: "start" (the two standing feet), "stop" (the closing step), else its kind
// (flat, up, down).
const char* footstep_case(const Motion& motion, std::size_t i);

// One per subcommand: declares it on `app`; its callback runs it and stores its exit code in `exit_code`.
CLI::App* setup_walk(CLI::App& app, int& exit_code);
CLI::App* setup_plan(CLI::App& app, int& exit_code);
CLI::App* setup_stairs(CLI::App& app, int& exit_code);
CLI::App* setup_plot(CLI::App& app, int& exit_code);

}  // namespace stride::cli
