// What the subcommands share: world loading, overrides, walking with timing, atomic writes, messages.

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>

#include "commands.hpp"
#include "stride/planner.hpp"

namespace stride::cli {

void add_world_overrides(CLI::App* command, WorldOverrides& overrides) {
  overrides.fps_option =
      command->add_option("--fps", overrides.fps, "Frames per second of the motion (1..1000)")
          ->check(CLI::Range(1.0, 1000.0))
          ->group("World overrides");
  command->add_option("--lookahead", overrides.lookahead, "Steps the planner looks ahead: 1..6 or auto")
      ->check(CLI::IsMember({"1", "2", "3", "4", "5", "6", "auto"}))
      ->group("World overrides");
  command
      ->add_option(
          "--search", overrides.search,
          "Planner: paper (the paper's depth-first look-ahead) or optimal (least cost over the route)")
      ->check(CLI::IsMember({"paper", "optimal"}))
      ->group("World overrides");
  overrides.speed_option =
      command->add_option("--speed", overrides.speed, "Preferred walking speed, m/s (0.1..5)")
          ->check(CLI::Range(0.1, 5.0))
          ->group("World overrides");
  overrides.step_length_option =
      command->add_option("--step-length", overrides.step_length, "Preferred step length, m")
          ->check(CLI::Range(0.1, 3.0))
          ->group("World overrides");
}

void apply_overrides(const WorldOverrides& overrides, x3d::World& world) {
  if (overrides.fps_option && overrides.fps_option->count() > 0) world.walk.fps = overrides.fps;
  if (!overrides.lookahead.empty()) {
    world.planner.lookahead = overrides.lookahead == "auto" ? 0 : std::stoi(overrides.lookahead);
  }
  if (!overrides.search.empty()) {
    world.planner.search = overrides.search == "optimal" ? Search::optimal : Search::paper;
  }
  if (overrides.speed_option && overrides.speed_option->count() > 0) world.body.speed = overrides.speed;
  if (overrides.step_length_option && overrides.step_length_option->count() > 0) {
    world.body.step_length = overrides.step_length;
  }
}

void add_scene_options(CLI::App* command, SceneOptions& options) {
  command
      ->add_option("--format", options.format,
                   "Scene format; default from the output's extension (.x3d, .wrl, .html, .xite.html)")
      ->check(CLI::IsMember({"x3d", "vrml", "x3dom-html", "xite-html"}))
      ->group("Scene");
  command
      ->add_option("--x3d", options.x3d_version, "X3D version: 3.3 (default) or 4.0 (HAnim 2.0 joint names)")
      ->check(CLI::IsMember({"3.3", "4.0"}))
      ->group("Scene");
  command->add_flag("--no-reduce", options.no_reduce, "Keep every frame's key (no key reduction)")
      ->group("Scene");
  command->add_flag("--markers", options.markers, "Mark each foothold with a disc")->group("Scene");
  command->add_flag("--pelvis-path", options.pelvis_path, "Draw the pelvis path as a line")->group("Scene");
  command->add_flag("--once", options.once, "Play the walk once (default: loop)")->group("Scene");
  command->add_option("--title", options.title, "Scene title (default: the world's name)")->group("Scene");
}

std::optional<x3d::World> load_world(const std::string& path, int& exit_code) {
  auto world = x3d::read_world_file(path);
  if (!world) {
    std::cerr << "stride: " << world.error().message << '\n';
    exit_code = world.error().field == "io" ? exit_failure : exit_usage;
    return std::nullopt;
  }
  return std::move(world).value();
}

std::optional<TimedWalk> walk_world(const x3d::World& world, int& exit_code) {
  // Overrides may have changed settings the reader checked: check again (no lines: they came from options).
  x3d::World checked = world;
  if (auto status = x3d::check_world(checked); !status) {
    std::cerr << "stride: with the options given, the world is not valid:\n"
              << status.error().message << '\n';
    exit_code = exit_usage;
    return std::nullopt;
  }
  const auto start = std::chrono::steady_clock::now();
  auto motion = walk_route(*checked.terrain, checked.body, checked.planner, checked.route, checked.inputs,
                           checked.walk);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!motion) {
    const Error& e = motion.error();
    std::string message = "stride: " + world.name + ": ";
    if (e.kind == ErrorKind::invalid_argument) {
      exit_code = exit_usage;
      message += e.message;
    } else {
      exit_code = exit_no_plan;
      message += "no feasible plan: " + e.message;
      if (std::isfinite(e.x) && e.message.find("x = ") == std::string::npos) {
        char where[64];
        std::snprintf(where, sizeof where, " (blocked at x = %.3f m)", e.x);
        message += where;
      }
    }
    std::cerr << message << '\n';
    return std::nullopt;
  }
  return TimedWalk{std::move(motion).value(), seconds};
}

int write_scene(const std::string& path, const x3d::World& world, const Motion& motion,
                const SceneOptions& options) {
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
  exporter.x3d_version = options.x3d_version;
  exporter.reduce_keys = !options.no_reduce;
  exporter.markers = options.markers;
  exporter.pelvis_path = options.pelvis_path;
  exporter.loop = !options.once;
  exporter.title = options.title.empty() ? world.name : options.title;
  // Bad scene options (e.g. a --title with a control character) are bad usage, not an I/O failure.
  if (auto status = x3d::validate(exporter); !status) {
    std::cerr << "stride: scene option " << status.error().field << ": " << status.error().message << '\n';
    return exit_usage;
  }
  const Terrain& terrain = *world.terrain;
  if (auto status = x3d::write_scene_file(path, terrain, motion, *format, exporter); !status) {
    std::cerr << "stride: " << status.error().message << '\n';
    return exit_failure;
  }
  return exit_ok;
}

std::string write_file_atomically(const std::string& path, const std::string& text) {
  if (path.empty()) return "the output path is empty";
  const std::string temporary = path + ".tmp-stride-" + std::to_string(::getpid());
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) return path + ": cannot create " + temporary + " (" + std::strerror(errno) + ")";
    out << text;
    out.flush();
    out.close();
    if (out.fail()) {
      std::remove(temporary.c_str());
      return path + ": cannot write " + temporary;
    }
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(temporary.c_str());
    return path + ": cannot rename " + temporary + " to it (" + reason + ")";
  }
  return {};
}

std::size_t step_count(const Motion& motion) {
  return motion.footsteps.size() >= 3 ? motion.footsteps.size() - 3 : 0;
}

std::string format_seconds(double seconds) {
  char text[64];
  if (seconds < 1.0) {
    std::snprintf(text, sizeof text, "%.1f ms", seconds * 1000.0);
  } else {
    std::snprintf(text, sizeof text, "%.2f s", seconds);
  }
  return text;
}

}  // namespace stride::cli
