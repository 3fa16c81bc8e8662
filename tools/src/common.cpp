// What the subcommands share: world loading, overrides, walking with timing, atomic writes, messages.

#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <span>
#include <variant>

#include "commands.hpp"
#include "stride/fields.hpp"
#include "stride/files/number_text.hpp"
#include "stride/planner.hpp"
#include "stride/x3d/export_fields.hpp"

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

namespace {

// A number as the command line gives it ("1.25", "1e3", "nan"), or nothing when it is not one.
std::optional<double> parse_number(const std::string& text) {
  double value = 0;
  const char* end = text.data() + text.size();
  auto [stop, error] = std::from_chars(text.data(), end, value);
  if (error != std::errc() || stop != end) return std::nullopt;
  return value;
}

// The row's value for `text` (file units, as the command line takes them), in engine units, or why not.
template <class S>
std::variant<double, std::string> value_of(const Field<S>& row, const std::string& text) {
  if (row.kind == FieldKind::choice) {
    if (auto value = choice_value(row, text)) return *value;
    return "'" + text + "' is not one of " + choices_text(row.choices);
  }
  if (row.zero_name && text == row.zero_name) return 0.0;
  const auto number = parse_number(text);
  const Range range = file_range(row);
  const double value = number ? from_file_units(row.unit, *number) : std::nan("");
  const bool whole = row.kind != FieldKind::integer || std::floor(value) == value;
  if (number && std::isfinite(value) && whole && range.contains(value)) return value;
  if (!number) return "'" + text + "' is not a number";
  const std::string word = row.zero_name ? std::string(" or ") + row.zero_name : "";
  return what_is_wrong(row.kind, row.unit, row.choices, value, range, true) + word;
}

// "--speed": the row's doc, unit and range (its constant bounds: the rule is checked with the world), and
// the default.
template <class S>
std::string help_text(const Field<S>& row, const std::string& defaults) {
  std::string text = row.doc;
  text[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(text[0])));
  const double value = row.member.get(S{});
  std::string default_text;
  if (row.kind == FieldKind::choice) {
    default_text = choice_name(row, value);
  } else {
    text += "; " + range_doc(row);
    default_text = row.zero_name && value == 0 ? std::string(row.zero_name)
                                               : number_text(to_file_units(row.unit, value));
  }
  return text + " (default: " + defaults + default_text + ")";
}

// "NUMBER", "INT", "{paper,optimal}" in --help.
template <class S>
std::string type_name(const Field<S>& row) {
  if (row.kind == FieldKind::number) return "NUMBER";
  if (row.kind != FieldKind::choice) return "INT";
  return "{" + choices_text(row.choices, ",") + "}";
}

// Declares `option` for the field `name` of a table whose struct is `part` of a World.
template <class S>
void add_field_option(CLI::App* command, WorldOverrides& overrides, const std::string& option,
                      std::span<const Field<S>> table, const char* name, S World::*part,
                      const std::string& group, const std::string& defaults) {
  const Field<S>* row = find_field(table, name);
  WorldOverrides::Given& given = overrides.options.emplace_back();
  const CLI::Validator check(
      [row](std::string& text) {
        const auto value = value_of(*row, text);
        return std::holds_alternative<double>(value) ? std::string() : std::get<std::string>(value);
      },
      "", "");
  given.option = command->add_option(option, given.text, help_text(*row, defaults))
                     ->check(check)
                     ->type_name(type_name(*row))
                     ->group(group);
  given.apply = [row, part](const std::string& text, World& world) {
    if (auto value = value_of(*row, text); std::holds_alternative<double>(value))
      row->member.set(world.*part, std::get<double>(value));
  };
}

}  // namespace

void add_world_overrides(CLI::App* command, WorldOverrides& overrides, const std::string& group,
                         const std::string& defaults) {
  const auto add = [&](auto part, const auto& table, const char* name, const std::string& option) {
    using S = std::remove_cvref_t<decltype(std::declval<World>().*part)>;
    add_field_option<S>(command, overrides, option, table, name, part, group, defaults);
  };
  add(&World::walk, walk_fields, "fps", "--fps");
  add(&World::planner, planner_fields, "lookahead", "--lookahead");
  add(&World::planner, planner_fields, "search", "--search");
  add(&World::walk, walk_fields, "gait", "--gait");
  add(&World::body, body_fields, "speed", "--speed");
  add(&World::body, body_fields, "step_length", "--step-length");
}

void apply_overrides(const WorldOverrides& overrides, World& world) {
  for (const WorldOverrides::Given& given : overrides.options) {
    if (given.option->count() > 0) given.apply(given.text, world);
  }
}

void add_scene_options(CLI::App* command, SceneOptions& options) {
  const x3d::SceneOptions exporter;
  const auto& version = *find_field<x3d::SceneOptions>(x3d::scene_option_fields, "x3d_version");
  options.x3d_version = choice_name(version, version.member.get(exporter));
  command
      ->add_option("--format", options.format,
                   "Scene format (default: from the output's extension: .x3d, .wrl, .html for X3DOM, "
                   ".xite.html for X_ITE)")
      ->check(CLI::IsMember({"x3d", "vrml", "x3dom-html", "xite-html"}))
      ->group("Scene");
  command->add_option("--x3d", options.x3d_version, help_text(version, ""))
      ->check(CLI::IsMember(std::vector<std::string>(version.choices.begin(), version.choices.end())))
      ->capture_default_str()
      ->group("Scene");
  const auto& figure = *find_field<x3d::SceneOptions>(x3d::scene_option_fields, "figure");
  options.figure = choice_name(figure, figure.member.get(exporter));
  command->add_option("--figure", options.figure, help_text(figure, ""))
      ->check(CLI::IsMember(std::vector<std::string>(figure.choices.begin(), figure.choices.end())))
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
  const auto& runtime = *find_field<x3d::PageOptions>(x3d::page_option_fields, "web_runtime");
  options.web_runtime = choice_name(runtime, runtime.member.get(x3d::PageOptions{}));
  command->add_option("--web-runtime", options.web_runtime, help_text(runtime, ""))
      ->check(CLI::IsMember(std::vector<std::string>(runtime.choices.begin(), runtime.choices.end())))
      ->capture_default_str()
      ->group("Scene");
  command
      ->add_option("--web-dir", options.web_dir,
                   "Folder tools/setup-web.sh installed the web players into (it holds node_modules), for "
                   "--web-runtime local and embed (default: $STRIDE_WEB_DIR, else web/ beside the folder of "
                   "the stride binary, as build/web for build/tools/stride)")
      ->group("Scene");
  command
      ->add_option("--url", options.url,
                   "Address the scene is published at, for the X3D identifier meta (ending in '/': a folder, "
                   "the file's name is appended)")
      ->group("Scene");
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
  // On a path the steps are held to the turning limit where it turns (turning_step_limits).
  Route route = world.route;
  if (loaded.path_terrain()) route.step_limits = turning_step_limits(loaded.path_terrain()->path());
  const auto start = std::chrono::steady_clock::now();
  auto motion = walk_route(loaded.terrain(), world.body, world.planner, route, world.inputs, world.walk);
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

// Where the web players are: --web-dir, else $STRIDE_WEB_DIR, else web/ beside the binary's folder (build/web
// for build/tools/stride, where tools/setup-web.sh puts them by default).
std::string web_player_dir(const std::string& given) {
  if (!given.empty()) return given;
  if (const char* dir = std::getenv("STRIDE_WEB_DIR"); dir && *dir) return dir;
  std::error_code error;
  const std::filesystem::path binary = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) return "build/web";
  return (binary.parent_path().parent_path() / "web").string();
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
  // --x3d accepts only the row's choices.
  const auto& version = *find_field<x3d::SceneOptions>(x3d::scene_option_fields, "x3d_version");
  version.member.set(exporter, choice_value(version, options.x3d_version).value_or(0));
  const auto& figure = *find_field<x3d::SceneOptions>(x3d::scene_option_fields, "figure");
  figure.member.set(exporter, choice_value(figure, options.figure).value_or(0));
  exporter.reduce_keys = !options.no_reduce;
  exporter.markers = options.markers;
  exporter.pelvis_path = options.pelvis_path;
  exporter.loop = !options.once;
  exporter.title = options.title.empty() ? world.name : options.title;
  exporter.url = options.url;
  exporter.terrain_width_m = world.width;
  const auto& runtime = *find_field<x3d::PageOptions>(x3d::page_option_fields, "web_runtime");
  runtime.member.set(exporter, choice_value(runtime, options.web_runtime).value_or(0));
  const bool page = *format == x3d::Format::x3dom_html || *format == x3d::Format::xite_html;
  if (page && exporter.web_runtime != x3d::WebRuntime::cdn) {
    const std::string dir = web_player_dir(options.web_dir);
    auto files = x3d::read_web_runtime(*format == x3d::Format::xite_html,
                                       (std::filesystem::path(dir) / "node_modules").string());
    if (!files) {
      std::cerr << "stride: --web-runtime " << options.web_runtime << " needs the "
                << (*format == x3d::Format::xite_html ? "X_ITE" : "X3DOM")
                << " player from npm: " << files.error().message
                << "\n  run tools/setup-web.sh (it installs into " << dir
                << "), or give --web-dir or STRIDE_WEB_DIR\n";
      return exit_no_web_player;
    }
    exporter.runtime_files = std::make_shared<const x3d::WebRuntimeFiles>(std::move(*files));
  }
  // Bad scene options (e.g. a --title with a control character) are bad usage, not an I/O failure.
  if (auto status = x3d::validate(exporter); !status) {
    std::cerr << "stride: scene option " << status.error().field << ": " << status.error().message << '\n';
    return exit_usage;
  }
  // A world with a path: the walk laid onto it, the terrain drawn along it.
  const auto& laid = loaded.path_terrain();
  const stride::Status written =
      laid ? x3d::write_scene_file(path, *laid, motion, *format, exporter)
           : x3d::write_scene_file(path, loaded.terrain(), motion, *format, exporter);
  if (!written) return report(written.error());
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
