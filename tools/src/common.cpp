// What the subcommands share: world loading, overrides, walking with timing, atomic writes, messages.

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>

#include "commands.hpp"
#include "stride/files/number_text.hpp"
#include "stride/planner.hpp"

namespace stride::cli {

namespace {

// "1.25": a default for --help.
std::string number_text(double value) { return files::general(value); }

}  // namespace

int exit_code_for(const Error& error) {
  switch (error.kind) {
    case ErrorKind::io:
      return exit_failure;
    case ErrorKind::invalid_argument:
      return exit_usage;
    case ErrorKind::unreachable:
    case ErrorKind::infeasible:
    case ErrorKind::no_plan:
      return exit_no_plan;
  }
  return exit_failure;
}

int report(const Error& error) {
  std::cerr << "stride: " << error.message << '\n';
  return exit_code_for(error);
}

void add_world_overrides(CLI::App* command, WorldOverrides& overrides, const std::string& group,
                         const std::string& defaults) {
  const Body body;
  const PlannerSettings planner;
  overrides.fps_option = command
                             ->add_option("--fps", overrides.fps,
                                          "Frames per second of the motion, 1..1000 (default: " + defaults +
                                              number_text(WalkOptions{}.fps) + ")")
                             ->check(CLI::Range(1.0, 1000.0))
                             ->group(group);
  command
      ->add_option("--lookahead", overrides.lookahead,
                   "Steps the planner looks ahead: 1..6, or auto (chosen before each step from the terrain "
                   "ahead) (default: " +
                       defaults + lookahead_text(planner) + ")")
      ->check(CLI::IsMember({"1", "2", "3", "4", "5", "6", "auto"}))
      ->group(group);
  command
      ->add_option("--search", overrides.search,
                   "Planner: paper (the paper's depth-first look-ahead) or optimal (least cost over the "
                   "whole route); default: " +
                       defaults + std::string(to_string(planner.search)))
      ->check(CLI::IsMember({"paper", "optimal"}))
      ->group(group);
  command
      ->add_option(
          "--gait", overrides.gait,
          "Gait: human (the determinants of gait: pelvis rotation, list and sideways shift, a normal "
          "step width) or paper (the paper's keyframes, to reproduce its figures); default: " +
              defaults + to_string(WalkOptions{}.gait))
      ->check(CLI::IsMember({"human", "paper"}))
      ->group(group);
  overrides.speed_option =
      command
          ->add_option("--speed", overrides.speed,
                       "Preferred walking speed on level ground, m/s, 0.1..5 (default: " + defaults +
                           number_text(body.gait.speed) + ")")
          ->check(CLI::Range(0.1, 5.0))
          ->group(group);
  overrides.step_length_option =
      command
          ->add_option("--step-length", overrides.step_length,
                       "Preferred step length on level ground, m, 0.1..3 (default: " + defaults +
                           number_text(body.gait.step_length) + ")")
          ->check(CLI::Range(0.1, 3.0))
          ->group(group);
}

void apply_overrides(const WorldOverrides& overrides, World& world) {
  if (overrides.fps_option && overrides.fps_option->count() > 0) world.walk.fps = overrides.fps;
  if (!overrides.lookahead.empty()) {
    world.planner.lookahead = overrides.lookahead == "auto" ? 0 : std::stoi(overrides.lookahead);
  }
  if (!overrides.gait.empty()) world.walk.gait = gait_from_string(overrides.gait).value_or(Gait::human);
  if (!overrides.search.empty()) {
    world.planner.search = overrides.search == "optimal" ? Search::optimal : Search::paper;
  }
  if (overrides.speed_option && overrides.speed_option->count() > 0) world.body.gait.speed = overrides.speed;
  if (overrides.step_length_option && overrides.step_length_option->count() > 0) {
    world.body.gait.step_length = overrides.step_length;
  }
}

void add_scene_options(CLI::App* command, SceneOptions& options) {
  const x3d::ExportOptions exporter;
  command
      ->add_option("--format", options.format,
                   "Scene format (default: from the output's extension: .x3d, .wrl, .html for X3DOM, "
                   ".xite.html for X_ITE)")
      ->check(CLI::IsMember({"x3d", "vrml", "x3dom-html", "xite-html"}))
      ->group("Scene");
  command
      ->add_option("--x3d", options.x3d_version,
                   "X3D version: 3.3 (ISO 19774 joint names, l_ankle) or 4.0 (HAnim 2.0 names, l_talocrural)")
      ->check(CLI::IsMember({"3.3", "4.0"}))
      ->capture_default_str()
      ->group("Scene");
  command
      ->add_flag(
          "--no-reduce", options.no_reduce,
          "Keep every frame's key (default: drop the keys a browser's interpolation reproduces within " +
              number_text(exporter.joint_tolerance_deg) + " degrees per joint and " +
              number_text(exporter.foot_tolerance_m * 1000) + " mm at the feet)")
      ->group("Scene");
  command->add_flag("--markers", options.markers, "Mark each foothold with a disc")->group("Scene");
  command->add_flag("--pelvis-path", options.pelvis_path, "Draw the pelvis path as a line")->group("Scene");
  command->add_flag("--once", options.once, "Play the walk once when the scene opens (default: loop)")
      ->group("Scene");
  command->add_option("--title", options.title, "Scene title (default: the world's name)")->group("Scene");
}

void add_world_argument(CLI::App* command, std::string& world) {
  command->add_option("world", world, "World file (XML, schema worlds/world.xsd), e.g. worlds/default.xml")
      ->required();
}

std::optional<LoadedWorld> open_world(const std::string& path, int& exit_code) {
  auto loaded = read_world_file(path);
  if (!loaded) {
    exit_code = report(loaded.error());
    return std::nullopt;
  }
  return std::move(loaded).value();
}

std::optional<TimedWalk> walk_world(const LoadedWorld& loaded, int& exit_code) {
  const World& world = loaded.world();
  const auto start = std::chrono::steady_clock::now();
  auto motion =
      walk_route(loaded.terrain(), world.body, world.planner, world.route, world.inputs, world.walk);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!motion) {
    const Error& e = motion.error();
    std::string message = "stride: " + world.name + ": ";
    exit_code = exit_code_for(e);
    if (exit_code != exit_no_plan) {
      message += e.message;
    } else {
      message += "no feasible plan: " + e.message;
      if (std::isfinite(e.x) && e.message.find("x = ") == std::string::npos) {
        message += " (blocked at x = " + files::fixed(e.x, 3) + " m)";
      }
    }
    std::cerr << message << '\n';
    return std::nullopt;
  }
  return TimedWalk{std::move(motion).value(), seconds};
}

std::optional<WalkedWorld> load_and_walk(const std::string& path, const WorldOverrides& overrides,
                                         int& exit_code) {
  auto read = open_world(path, exit_code);
  if (!read) return std::nullopt;
  // Overrides may change settings the reader checked: check again (no lines: they came from options).
  World world = read->world();
  apply_overrides(overrides, world);
  auto loaded = load_world(std::move(world));
  if (!loaded) {
    std::cerr << "stride: with the options given, the world is not valid:\n"
              << loaded.error().message << '\n';
    exit_code = exit_usage;
    return std::nullopt;
  }
  auto walked = walk_world(*loaded, exit_code);
  if (!walked) return std::nullopt;
  return WalkedWorld{std::move(loaded).value(), std::move(*walked)};
}

int write_scene(const std::string& path, const LoadedWorld& loaded, const Motion& motion,
                const SceneOptions& options) {
  const World& world = loaded.world();
  std::optional<x3d::Format> format;
  if (!options.format.empty()) {
    if (options.format == "x3d") format = x3d::Format::x3d;
    if (options.format == "vrml") format = x3d::Format::vrml;
    if (options.format == "x3dom-html") format = x3d::Format::x3dom_html;
    if (options.format == "xite-html") format = x3d::Format::xite_html;
  } else {
    format = x3d::format_from_path(path);
  }
  if (!format) {
    std::cerr << "stride: " << path
              << ": unknown scene format; use .x3d, .wrl, .html (X3DOM) or .xite.html (X_ITE), or --format\n";
    return exit_usage;
  }
  x3d::ExportOptions exporter;
  // --x3d accepts only the versions x3d_version_from_string knows.
  exporter.x3d_version = x3d::x3d_version_from_string(options.x3d_version).value_or(x3d::X3dVersion::v3_3);
  exporter.reduce_keys = !options.no_reduce;
  exporter.markers = options.markers;
  exporter.pelvis_path = options.pelvis_path;
  exporter.loop = !options.once;
  exporter.title = options.title.empty() ? world.name : options.title;
  exporter.terrain_width_m = world.width;
  // Bad scene options (e.g. a --title with a control character) are bad usage, not an I/O failure.
  if (auto status = x3d::validate(exporter); !status) {
    std::cerr << "stride: scene option " << status.error().field << ": " << status.error().message << '\n';
    return exit_usage;
  }
  if (auto status = x3d::write_scene_file(path, loaded.terrain(), motion, *format, exporter); !status) {
    return report(status.error());
  }
  return exit_ok;
}

std::size_t step_count(const Motion& motion) {
  return motion.footsteps.size() >= 3 ? motion.footsteps.size() - 3 : 0;
}

bool ends_with(const std::string& text, const std::string& suffix) {
  if (text.size() < suffix.size()) return false;
  const std::size_t start = text.size() - suffix.size();
  for (std::size_t i = 0; i < suffix.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(text[start + i])) !=
        std::tolower(static_cast<unsigned char>(suffix[i])))
      return false;
  }
  return true;
}

std::string format_seconds(double seconds) {
  return seconds < 1.0 ? files::fixed(seconds * 1000.0, 1) + " ms" : files::fixed(seconds, 2) + " s";
}

std::string lookahead_text(const PlannerSettings& planner) {
  return planner.lookahead == 0 ? std::string("auto") : std::to_string(planner.lookahead);
}

const char* footstep_case(const Motion& motion, std::size_t i) {
  if (i < 2) return "start";
  if (i + 1 == motion.footsteps.size()) return "stop";
  return to_string(motion.footsteps[i].kind);
}

}  // namespace stride::cli
