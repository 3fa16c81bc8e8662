// stride plan WORLD: the footsteps of the world's walk as a table (or JSON with --json).

#include <iostream>
#include <memory>
#include <sstream>

#include "commands.hpp"
#include "stride/files/number_text.hpp"

namespace stride::cli {

namespace {

struct PlanCommandOptions {
  std::string world;
  bool json = false;
  WorldOverrides overrides;
};

std::string table(const World& world, const TimedWalk& walked) {
  const Motion& motion = walked.motion;
  std::ostringstream out;
  out << world.name << ": " << step_count(motion) << " steps, " << motion.duration << " s, planned in "
      << format_seconds(walked.seconds) << " (" << to_string(world.planner.search) << " search, lookahead "
      << lookahead_text(world.planner) << ")\n";
  const auto column = [](std::size_t width, const std::string& text) {
    return std::string(text.size() < width ? width - text.size() : 0, ' ') + text;  // right-aligned
  };
  const auto left = [](std::size_t width, const std::string& text) {
    return text + std::string(text.size() < width ? width - text.size() : 0, ' ');
  };
  out << column(4, "#") << "  " << left(5, "foot") << "  " << column(8, "x [m]") << "  "
      << column(8, "height") << "  " << column(8, "step [m]") << "  " << column(7, "time [s]") << "  case\n";
  for (std::size_t i = 0; i < motion.footsteps.size(); ++i) {
    const Footstep& f = motion.footsteps[i];
    const char* kind = footstep_case(motion, i);
    out << column(4, std::to_string(i)) << "  " << left(5, to_string(f.foot)) << "  "
        << column(8, files::fixed(f.hold.x, 3)) << "  " << column(8, files::fixed(f.hold.height, 3)) << "  "
        << column(8, files::fixed(f.length, 3)) << "  " << column(8, files::fixed(f.time, 3)) << "  " << kind
        << '\n';
  }
  return out.str();
}

std::string json(const World& world, const TimedWalk& walked) {
  const Motion& motion = walked.motion;
  std::ostringstream out;
  out.precision(10);
  out << "{\n  \"world\": " << files::json_string(world.name) << ",\n  \"steps\": " << step_count(motion)
      << ",\n  \"duration\": " << motion.duration << ",\n  \"planning_seconds\": " << walked.seconds
      << ",\n  \"search\": \"" << to_string(world.planner.search) << "\",\n  \"lookahead\": "
      << (world.planner.lookahead == 0 ? files::json_string("auto") : lookahead_text(world.planner))
      << ",\n  \"route\": {\"from\": " << world.route.from << ", \"to\": " << world.route.to << "},\n"
      << "  \"footsteps\": [";
  for (std::size_t i = 0; i < motion.footsteps.size(); ++i) {
    const Footstep& f = motion.footsteps[i];
    const char* kind = footstep_case(motion, i);
    out << (i ? ",\n" : "\n") << "    {\"foot\": \"" << to_string(f.foot) << "\", \"x\": " << f.hold.x
        << ", \"height\": " << f.hold.height << ", \"length\": " << f.length << ", \"time\": " << f.time
        << ", \"case\": \"" << kind << "\"}";
  }
  out << "\n  ]\n}\n";
  return out.str();
}

int run_plan(const PlanCommandOptions& options) {
  int exit_code = exit_ok;
  auto walked = load_and_walk(options.world, options.overrides, exit_code);
  if (!walked) return exit_code;
  std::cout << (options.json ? json(walked->loaded.world(), walked->walked)
                             : table(walked->loaded.world(), walked->walked));
  std::cout.flush();
  return std::cout ? exit_ok : exit_failure;
}

}  // namespace

CLI::App* setup_plan(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<PlanCommandOptions>();
  CLI::App* command = app.add_subcommand("plan", "Print the footsteps of a world's walk as a table or JSON");
  add_world_argument(command, options->world);
  command->add_flag("--json", options->json,
                    "Print JSON for programs instead of the table: world, steps, duration, planning_seconds, "
                    "search, lookahead, route and the footsteps (foot, x, height, length, time, case)");
  add_world_overrides(command, options->overrides);
  command->footer(
      std::string(
          "Columns: the foot set down, its ankle x and surface height (m), the step length from the "
          "other foot (m),\n"
          "the time it lands (s), and the case: flat, up or down (start: the two standing feet; stop: "
          "the closing\n"
          "step). Writes no file.\n"
          "Example: stride plan worlds/trap.xml --lookahead 3\n") +
      exit_codes_help);
  command->callback([options, &exit_code] { exit_code = run_plan(*options); });
  return command;
}

}  // namespace stride::cli
