// stride plot WORLD -o FILE.svg: the sagittal view of the walk, like the paper's figures 15-19: the terrain,
// the footsteps, a stick figure of the legs every k frames and the pelvis path. Hand-written SVG.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

#include "commands.hpp"
#include "stride/files/files.hpp"

namespace stride::cli {

namespace {

struct PlotCommandOptions {
  std::string world;
  std::string output;
  int every = 0;       // frames between stick figures; 0: about five per second
  double scale = 150;  // pixels per metre
  WorldOverrides overrides;
};

std::string escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '&')
      out += "&amp;";
    else if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '"')
      out += "&quot;";
    else if (static_cast<unsigned char>(c) >= 0x20)
      out += c;
  }
  return out;
}

class Canvas {
 public:
  Canvas(double x_min, double z_max, double scale) : x_min_(x_min), z_max_(z_max), scale_(scale) {}
  double x(double engine_x) const { return (engine_x - x_min_) * scale_; }
  double y(double engine_z) const { return (z_max_ - engine_z) * scale_; }
  std::string point(glm::dvec2 p) const {
    char text[64];
    std::snprintf(text, sizeof text, "%.1f,%.1f", x(p.x), y(p.y));
    return text;
  }

 private:
  double x_min_, z_max_, scale_;
};

std::string svg(const LoadedWorld& loaded, const Motion& motion, const PlotCommandOptions& options) {
  const World& world = loaded.world();
  const Terrain& terrain = loaded.terrain();
  const Body& body = motion.body;
  double z_low = 1e9, z_high = -1e9;
  for (const TerrainSegment& s : terrain.segments()) {
    if (!s.solid) continue;
    z_low = std::min({z_low, s.z0, s.z1});
    z_high = std::max({z_high, s.z0, s.z1});
  }
  for (const Frame& f : motion.frames) z_high = std::max(z_high, f.pelvis.y);
  const double margin = 0.25;
  const double x_min = terrain.start_x() - margin, x_max = terrain.end_x() + margin;
  const double z_base = z_low - 0.3;   // bottom of the drawn ground (gap pits are cut off here)
  const double z_top = z_high + 0.45;  // room for the title
  const Canvas c(x_min, z_top, options.scale);
  const double width = (x_max - x_min) * options.scale, height = (z_top - z_base + 0.15) * options.scale;

  std::ostringstream out;
  char text[256];
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  std::snprintf(
      text, sizeof text,
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" viewBox=\"0 0 %.0f %.0f\" "
      "font-family=\"sans-serif\">\n",
      width, height, width, height);
  out << text;
  out << "  <title>" << escape(world.name) << " (stride plot)</title>\n";
  out << "  <rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";

  // Terrain: the profile as a filled shape down to z_base; gaps are pits cut off at z_base.
  out << "  <g id=\"terrain\">\n    <polygon fill=\"#d9d3c3\" stroke=\"#4a4a4a\" stroke-width=\"1.5\" "
         "points=\"";
  out << c.point({terrain.start_x(), z_base});
  for (const TerrainSegment& s : terrain.segments()) {
    out << ' ' << c.point({s.x0, std::max(s.z0, z_base)}) << ' ' << c.point({s.x1, std::max(s.z1, z_base)});
  }
  out << ' ' << c.point({terrain.end_x(), z_base}) << "\"/>\n";
  for (const TerrainSegment& s : terrain.segments()) {
    if (s.solid) continue;
    std::snprintf(
        text, sizeof text,
        "    <rect class=\"gap\" x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"white\"/>\n",
        c.x(s.x0), c.y(z_high + 0.1), c.x(s.x1) - c.x(s.x0), c.y(z_base) - c.y(z_high + 0.1));
    out << text;
  }
  out << "  </g>\n";

  // Axis: a tick and label every metre.
  out << "  <g id=\"axis\" font-size=\"11\" fill=\"#333\">\n";
  for (double m = std::ceil(terrain.start_x()); m <= terrain.end_x() + 1e-9; m += 1.0) {
    std::snprintf(text, sizeof text,
                  "    <line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#333\"/>"
                  "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\">%g m</text>\n",
                  c.x(m), c.y(z_base), c.x(m), c.y(z_base) + 5, c.x(m), c.y(z_base) + 17, m);
    out << text;
  }
  out << "  </g>\n";

  // Stick figures every k frames (and the last), right leg behind in orange, left in blue.
  const int every =
      options.every > 0 ? options.every : std::max(1, static_cast<int>(std::lround(motion.fps / 5)));
  out << "  <g id=\"figures\" fill=\"none\" stroke-width=\"1.2\" stroke-linejoin=\"round\" "
         "opacity=\"0.55\">\n";
  for (std::size_t i = 0; i < motion.frames.size(); ++i) {
    if (i % static_cast<std::size_t>(every) != 0 && i + 1 != motion.frames.size()) continue;
    const Frame& frame = motion.frames[i];
    for (Foot foot : {Foot::right, Foot::left}) {
      const LegPoints p = frame_leg(body, frame, foot);
      out << "    <polyline stroke=\"" << (foot == Foot::left ? "#1f5fbf" : "#d9822b") << "\" points=\""
          << c.point(p.hip) << ' ' << c.point(p.knee) << ' ' << c.point(p.ankle) << ' ' << c.point(p.heel)
          << ' ' << c.point(p.toe) << ' ' << c.point(p.ankle) << "\"/>\n";
    }
  }
  out << "  </g>\n";

  // Footsteps: the sole of each foot set down, numbered.
  out << "  <g id=\"footsteps\" font-size=\"10\" text-anchor=\"middle\">\n";
  for (std::size_t i = 0; i < motion.footsteps.size(); ++i) {
    const Footstep& f = motion.footsteps[i];
    const char* colour = f.foot == Foot::left ? "#1f5fbf" : "#d9822b";
    const double z = f.hold.height + 0.012;
    std::snprintf(
        text, sizeof text,
        "    <line class=\"foot %s\" x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"%s\" "
        "stroke-width=\"5\" stroke-linecap=\"round\"/><text x=\"%.1f\" y=\"%.1f\" fill=\"%s\">%zu</text>\n",
        to_string(f.foot), c.x(f.hold.x - body.heel_length), c.y(z), c.x(f.hold.x + body.toe_length), c.y(z),
        colour, c.x(f.hold.x), c.y(z) + (f.foot == Foot::left ? 16 : 27), colour, i);
    out << text;
  }
  out << "  </g>\n";

  // Pelvis path.
  out << "  <polyline id=\"pelvis-path\" fill=\"none\" stroke=\"#c0182a\" stroke-width=\"2\" points=\"";
  for (std::size_t i = 0; i < motion.frames.size(); ++i)
    out << (i ? " " : "") << c.point(motion.frames[i].pelvis);
  out << "\"/>\n";

  // Title and legend.
  std::snprintf(
      text, sizeof text,
      "  <text x=\"10\" y=\"20\" font-size=\"15\">%s: %zu steps, %.2f s, %s search, lookahead %s</text>\n",
      escape(world.name).c_str(), step_count(motion), motion.duration, to_string(world.planner.search),
      lookahead_text(world.planner).c_str());
  out << text;
  out << "  <text x=\"10\" y=\"38\" font-size=\"12\"><tspan fill=\"#c0182a\">pelvis path</tspan>  "
         "<tspan fill=\"#1f5fbf\">left leg / foot</tspan>  <tspan fill=\"#d9822b\">right leg / foot</tspan>  "
         "figure every "
      << every << " frames</text>\n";
  out << "</svg>\n";
  return out.str();
}

int run_plot(const PlotCommandOptions& options) {
  if (!ends_with(options.output, ".svg")) {
    std::cerr << "stride plot: " << options.output << ": plot writes SVG; use a .svg name\n";
    return exit_usage;
  }
  int exit_code = exit_ok;
  auto walked = load_and_walk(options.world, options.overrides, exit_code);
  if (!walked) return exit_code;
  const Motion& motion = walked->walked.motion;
  if (auto status = files::write_file_atomically(options.output, svg(walked->loaded, motion, options));
      !status) {
    std::cerr << "stride: " << status.error().message << '\n';
    return exit_failure;
  }
  std::printf("%s: %zu steps, %.2f s, planned in %s -> %s\n", walked->loaded.world().name.c_str(),
              step_count(motion), motion.duration, format_seconds(walked->walked.seconds).c_str(),
              options.output.c_str());
  return exit_ok;
}

}  // namespace

CLI::App* setup_plot(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<PlotCommandOptions>();
  CLI::App* command = app.add_subcommand(
      "plot", "Draw the walk's sagittal view as SVG: terrain, footsteps, stick figures and the pelvis path");
  add_world_argument(command, options->world);
  command->add_option("-o,--output", options->output, "SVG file to write (the name must end in .svg)")
      ->required();
  command
      ->add_option("--every", options->every,
                   "Frames between stick figures of the legs (default: about five a second, fps / 5)")
      ->check(CLI::Range(1, 100000));
  command->add_option("--scale", options->scale, "Pixels per metre")
      ->check(CLI::Range(10.0, 2000.0))
      ->capture_default_str();
  add_world_overrides(command, options->overrides);
  command->footer(std::string("Prints one line: steps, duration and the planning time.\n"
                              "Example: stride plot worlds/trap.xml --lookahead 3 -o trap.svg\n") +
                  exit_codes_help);
  command->callback([options, &exit_code] { exit_code = run_plot(*options); });
  return command;
}

}  // namespace stride::cli
