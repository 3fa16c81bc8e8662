// stride plot WORLD -o FILE.svg: the sagittal view of the walk, like the paper's figures 15-19: the terrain,
// the footsteps, a stick figure of the legs every k frames and the pelvis path. For a walk along a path (x is
// then the arc length) a top view beside it: the strip, the path, the footholds with their headings and the
// pelvis track. Hand-written SVG.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <ostream>
#include <sstream>
#include <vector>

#include "commands.hpp"
#include "stride/files/files.hpp"
#include "stride/files/number_text.hpp"
#include "stride/plane_walk.hpp"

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

// Engine (x, z) to SVG pixels: x to the right from x_min, z up from the top edge at z_max.
class Canvas {
 public:
  Canvas(double x_min, double z_max, double scale) : x_min_(x_min), z_max_(z_max), scale_(scale) {}
  double x(double engine_x) const { return (engine_x - x_min_) * scale_; }
  double y(double engine_z) const { return (z_max_ - engine_z) * scale_; }
  std::string point(glm::dvec2 p) const { return px(x(p.x)) + "," + px(y(p.y)); }
  // A pixel coordinate as SVG gets it: one decimal.
  static std::string px(double value) { return files::fixed(value, 1); }

 private:
  double x_min_, z_max_, scale_;
};

// What the drawing spans, engine frame, m.
struct Extent {
  double z_low = 1e9, z_high = -1e9;  // lowest and highest solid ground (z_high: or pelvis)
  double x_min = 0, x_max = 0;        // the terrain's ends with a margin
  double z_base = 0;                  // bottom of the drawn ground (gap pits are cut off here)
  double z_top = 0;                   // top of the picture, with room for the title
};

Extent extent_of(const Terrain& terrain, const Motion& motion) {
  Extent e;
  for (const TerrainSegment& s : terrain.segments()) {
    if (!s.solid) continue;
    e.z_low = std::min({e.z_low, s.z0, s.z1});
    e.z_high = std::max({e.z_high, s.z0, s.z1});
  }
  for (const Frame& f : motion.frames) e.z_high = std::max(e.z_high, f.pelvis.y);
  const double margin = 0.25;
  e.x_min = terrain.start_x() - margin;
  e.x_max = terrain.end_x() + margin;
  e.z_base = e.z_low - 0.3;
  e.z_top = e.z_high + 0.45;
  return e;
}

// The profile as a filled shape down to z_base; gaps are pits cut off at z_base.
void draw_terrain(std::ostream& out, const Canvas& c, const Terrain& terrain, const Extent& e) {
  using P = Canvas;
  out << "  <g id=\"terrain\">\n    <polygon fill=\"#d9d3c3\" stroke=\"#4a4a4a\" stroke-width=\"1.5\" "
         "points=\"";
  out << c.point({terrain.start_x(), e.z_base});
  for (const TerrainSegment& s : terrain.segments()) {
    out << ' ' << c.point({s.x0, std::max(s.z0, e.z_base)}) << ' '
        << c.point({s.x1, std::max(s.z1, e.z_base)});
  }
  out << ' ' << c.point({terrain.end_x(), e.z_base}) << "\"/>\n";
  for (const TerrainSegment& s : terrain.segments()) {
    if (s.solid) continue;
    out << "    <rect class=\"gap\" x=\"" << P::px(c.x(s.x0)) << "\" y=\"" << P::px(c.y(e.z_high + 0.1))
        << "\" width=\"" << P::px(c.x(s.x1) - c.x(s.x0)) << "\" height=\""
        << P::px(c.y(e.z_base) - c.y(e.z_high + 0.1)) << "\" fill=\"white\"/>\n";
  }
  out << "  </g>\n";
}

// A tick and label every metre.
void draw_axis(std::ostream& out, const Canvas& c, const Terrain& terrain, const Extent& e) {
  using P = Canvas;
  out << "  <g id=\"axis\" font-size=\"11\" fill=\"#333\">\n";
  for (double m = std::ceil(terrain.start_x()); m <= terrain.end_x() + 1e-9; m += 1.0) {
    out << "    <line x1=\"" << P::px(c.x(m)) << "\" y1=\"" << P::px(c.y(e.z_base)) << "\" x2=\""
        << P::px(c.x(m)) << "\" y2=\"" << P::px(c.y(e.z_base) + 5) << "\" stroke=\"#333\"/><text x=\""
        << P::px(c.x(m)) << "\" y=\"" << P::px(c.y(e.z_base) + 17) << "\" text-anchor=\"middle\">"
        << files::general(m) << " m</text>\n";
  }
  out << "  </g>\n";
}

// Stick figures every `every` frames (and the last), right leg behind in orange, left in blue.
void draw_figures(std::ostream& out, const Canvas& c, const Motion& motion, int every) {
  out << "  <g id=\"figures\" fill=\"none\" stroke-width=\"1.2\" stroke-linejoin=\"round\" "
         "opacity=\"0.55\">\n";
  for (std::size_t i = 0; i < motion.frames.size(); ++i) {
    if (i % static_cast<std::size_t>(every) != 0 && i + 1 != motion.frames.size()) continue;
    const Frame& frame = motion.frames[i];
    for (Foot foot : {Foot::right, Foot::left}) {
      const LegPoints p = frame_leg(motion.body, frame, foot);
      out << "    <polyline stroke=\"" << (foot == Foot::left ? "#1f5fbf" : "#d9822b") << "\" points=\""
          << c.point(p.hip) << ' ' << c.point(p.knee) << ' ' << c.point(p.ankle) << ' ' << c.point(p.heel)
          << ' ' << c.point(p.toe) << ' ' << c.point(p.ankle) << "\"/>\n";
    }
  }
  out << "  </g>\n";
}

// The sole of each foot set down, numbered.
void draw_footsteps(std::ostream& out, const Canvas& c, const Motion& motion) {
  using P = Canvas;
  const Body& body = motion.body;
  out << "  <g id=\"footsteps\" font-size=\"10\" text-anchor=\"middle\">\n";
  for (std::size_t i = 0; i < motion.footsteps.size(); ++i) {
    const Footstep& f = motion.footsteps[i];
    const char* colour = f.foot == Foot::left ? "#1f5fbf" : "#d9822b";
    const double z = f.hold.height + 0.012;
    out << "    <line class=\"foot " << to_string(f.foot) << "\" x1=\""
        << P::px(c.x(f.hold.x - body.geometry.heel_length)) << "\" y1=\"" << P::px(c.y(z)) << "\" x2=\""
        << P::px(c.x(f.hold.x + body.geometry.toe_length)) << "\" y2=\"" << P::px(c.y(z)) << "\" stroke=\""
        << colour << "\" stroke-width=\"5\" stroke-linecap=\"round\"/><text x=\"" << P::px(c.x(f.hold.x))
        << "\" y=\"" << P::px(c.y(z) + (f.foot == Foot::left ? 16 : 27)) << "\" fill=\"" << colour << "\">"
        << i << "</text>\n";
  }
  out << "  </g>\n";
}

// The pelvis path, the title and the legend.
void draw_pelvis_and_title(std::ostream& out, const Canvas& c, const World& world, const Motion& motion,
                           int every) {
  out << "  <polyline id=\"pelvis-path\" fill=\"none\" stroke=\"#c0182a\" stroke-width=\"2\" points=\"";
  for (std::size_t i = 0; i < motion.frames.size(); ++i)
    out << (i ? " " : "") << c.point(motion.frames[i].pelvis);
  out << "\"/>\n";
  out << "  <text x=\"10\" y=\"20\" font-size=\"15\">" << escape(world.name) << ": " << step_count(motion)
      << " steps, " << files::fixed(motion.duration, 2) << " s, " << to_string(world.planner.search)
      << " search, lookahead " << lookahead_text(world.planner) << "</text>\n";
  out << "  <text x=\"10\" y=\"38\" font-size=\"12\"><tspan fill=\"#c0182a\">pelvis path</tspan>  "
         "<tspan fill=\"#1f5fbf\">left leg / foot</tspan>  <tspan fill=\"#d9822b\">right leg / foot</tspan>  "
         "figure every "
      << every << " frames</text>\n";
}

// The top view of a walk along a path: the ground plane seen from above, x to the right and y (the walker's
// left at the start) up, at the sagittal view's scale.
class TopCanvas {
 public:
  TopCanvas(glm::dvec2 low, glm::dvec2 high, double scale, double left)
      : low_(low), high_(high), scale_(scale), left_(left) {}
  double x(glm::dvec2 p) const { return left_ + (p.x - low_.x) * scale_; }
  double y(glm::dvec2 p) const { return (high_.y - p.y) * scale_ + 50; }  // 50 px for the legend
  std::string point(glm::dvec2 p) const { return Canvas::px(x(p)) + "," + Canvas::px(y(p)); }
  double width() const { return (high_.x - low_.x) * scale_; }
  double height() const { return (high_.y - low_.y) * scale_ + 50; }

 private:
  glm::dvec2 low_, high_;
  double scale_, left_;
};

// Points along the path every 5 cm and at its ends, with the strip's straight run-on before and after
// (PathTerrain) over the terrain's arc lengths.
std::vector<glm::dvec2> strip_centre(const PathTerrain& laid) {
  const GroundPath& path = laid.path();
  const Terrain& terrain = laid.profile();
  std::vector<glm::dvec2> points;
  const auto along = [&](double s) {
    const double inside = std::clamp(s, 0.0, path.length());
    const PathPoint at = path.at(inside);
    return at.position + (s - inside) * glm::dvec2{std::cos(at.heading), std::sin(at.heading)};
  };
  const double from = terrain.start_x(), to = terrain.end_x();
  const int count = std::max(2, static_cast<int>(std::ceil((to - from) / 0.05)) + 1);
  for (int i = 0; i < count; ++i) points.push_back(along(from + (to - from) * i / (count - 1)));
  return points;
}

// Contour lines of a height field every `step` metres of height over the box [low, high] of the ground plane:
// each triangle of the field's cells (split from (i, j) to (i + 1, j + 1)) crossed by a level gives one
// segment, found by linear interpolation along its edges (exact: the surface is linear on each triangle).
std::vector<std::pair<glm::dvec2, glm::dvec2>> field_contours(const HeightField& field, glm::dvec2 low,
                                                              glm::dvec2 high, double step) {
  const HeightGrid& g = field.grid();
  const auto index_range = [](double lo, double hi, double origin, double spacing, std::size_t count) {
    const double first = std::floor((lo - origin) / spacing), last = std::ceil((hi - origin) / spacing);
    return std::pair{static_cast<std::size_t>(std::clamp(first, 0.0, double(count - 1))),
                     static_cast<std::size_t>(std::clamp(last, 0.0, double(count - 1)))};
  };
  const auto [i0, i1] = index_range(low.x, high.x, g.origin.x, g.x_spacing, g.x_count);
  const auto [j0, j1] = index_range(low.y, high.y, g.origin.y, g.y_spacing, g.y_count);
  const auto corner = [&](std::size_t i, std::size_t j) {
    return glm::dvec3{g.origin.x + g.x_spacing * double(i), g.origin.y + g.y_spacing * double(j),
                      g.heights[i + j * g.x_count]};
  };
  std::vector<std::pair<glm::dvec2, glm::dvec2>> segments;
  for (std::size_t j = j0; j < j1; ++j)
    for (std::size_t i = i0; i < i1; ++i)
      for (const auto& triangle : {std::array{corner(i, j), corner(i + 1, j), corner(i + 1, j + 1)},
                                   std::array{corner(i, j), corner(i + 1, j + 1), corner(i, j + 1)}}) {
        const double lo = std::min({triangle[0].z, triangle[1].z, triangle[2].z});
        const double hi = std::max({triangle[0].z, triangle[1].z, triangle[2].z});
        for (double level = std::ceil(lo / step) * step; level < hi; level += step) {
          std::vector<glm::dvec2> crossings;
          for (int e = 0; e < 3; ++e) {
            const glm::dvec3 a = triangle[e], b = triangle[(e + 1) % 3];
            if ((a.z < level) != (b.z < level)) {
              const double t = (level - a.z) / (b.z - a.z);
              crossings.push_back(glm::dvec2(a) + t * (glm::dvec2(b) - glm::dvec2(a)));
            }
          }
          if (crossings.size() == 2) segments.emplace_back(crossings[0], crossings[1]);
        }
      }
  return segments;
}

// Beside the sagittal view, for a walk along a path: the strip of terrain, the path, each foothold as a bar
// from heel to toe along its heading, numbered as in the sagittal view, and the pelvis track.
void draw_top_view(std::ostream& out, const LoadedWorld& loaded, const Motion& motion, double scale,
                   double left, double& width, double& height) {
  const PathTerrain& laid = *loaded.path_terrain();
  const std::vector<glm::dvec2> centre = strip_centre(laid);
  std::vector<glm::dvec2> pelvis;
  for (std::size_t k = 0; k < motion.frames.size(); ++k) {
    const glm::dvec3 p = pose_on_path(motion.body, motion, k, laid).pelvis;
    pelvis.emplace_back(p.x, p.y);
  }
  glm::dvec2 low{1e300}, high{-1e300};
  for (const glm::dvec2& p : centre) {
    low = glm::min(low, p - laid.half_width());
    high = glm::max(high, p + laid.half_width());
  }
  low -= 0.25;
  high += 0.25;
  const TopCanvas c(low, high, scale, left);
  width = c.width();
  height = c.height();
  const auto polyline = [&](const std::vector<glm::dvec2>& points) {
    std::string text;
    for (std::size_t i = 0; i < points.size(); ++i) text += (i ? " " : "") + c.point(points[i]);
    return text;
  };
  out << "  <g id=\"top-view\">\n";
  out << "    <text x=\"" << Canvas::px(left + 10) << "\" y=\"38\" font-size=\"12\">from above: the path "
      << "(dashed), footholds with their headings, the pelvis track"
      << (laid.field() ? "; the height field's contours every 10 cm" : "") << "</text>\n";
  out << "    <polyline id=\"strip\" fill=\"none\" stroke=\"#d9d3c3\" stroke-width=\""
      << Canvas::px(2 * laid.half_width() * scale) << "\" points=\"" << polyline(centre) << "\"/>\n";
  if (const HeightField* field = laid.field()) {
    // Over a height field: its contours every 10 cm under the strip and the path (drawn over them).
    std::string d;
    for (const auto& [a, b] : field_contours(*field, low, high, 0.1))
      d += "M" + c.point(a) + "L" + c.point(b);
    out << "    <path id=\"contours\" fill=\"none\" stroke=\"#6f8f55\" stroke-width=\"0.8\" d=\"" << d
        << "\"/>\n";
  }
  out << "    <polyline id=\"path\" fill=\"none\" stroke=\"#4a4a4a\" stroke-dasharray=\"6 4\" points=\""
      << polyline(centre) << "\"/>\n";
  const Body& body = motion.body;
  const std::vector<PlaneFoothold> holds = footholds_on_path(motion, laid.path());
  for (std::size_t i = 0; i < holds.size(); ++i) {
    const PlaneFoothold& h = holds[i];
    const glm::dvec2 ankle{h.ankle.x, h.ankle.y}, along{std::cos(h.heading), std::sin(h.heading)};
    const char* colour = h.foot == Foot::left ? "#1f5fbf" : "#d9822b";
    out << "    <polyline class=\"foot " << to_string(h.foot) << "\" stroke=\"" << colour
        << "\" stroke-width=\"5\" stroke-linecap=\"round\" points=\""
        << polyline({ankle - body.geometry.heel_length * along, ankle + body.geometry.toe_length * along})
        << "\"/><text font-size=\"10\" text-anchor=\"middle\" fill=\"" << colour << "\" x=\""
        << Canvas::px(c.x(ankle)) << "\" y=\"" << Canvas::px(c.y(ankle) - 6) << "\">" << i << "</text>\n";
  }
  out << "    <polyline id=\"pelvis-track\" fill=\"none\" stroke=\"#c0182a\" stroke-width=\"2\" points=\""
      << polyline(pelvis) << "\"/>\n";
  out << "  </g>\n";
}

std::string svg(const LoadedWorld& loaded, const Motion& motion, const PlotCommandOptions& options) {
  const Terrain& terrain = loaded.terrain();
  const Extent e = extent_of(terrain, motion);
  const Canvas c(e.x_min, e.z_top, options.scale);
  const double side_width = (e.x_max - e.x_min) * options.scale;
  double top_width = 0, top_height = 0;
  std::ostringstream top;
  if (loaded.path_terrain())
    draw_top_view(top, loaded, motion, options.scale, side_width + 20, top_width, top_height);
  const double side_height = (e.z_top - e.z_base + 0.15) * options.scale;
  const std::string width = files::fixed(side_width + (top_width > 0 ? top_width + 20 : 0), 0);
  const std::string height = files::fixed(std::max(side_height, top_height), 0);
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" viewBox=\"0 0 " << width << ' ' << height << "\" font-family=\"sans-serif\">\n";
  out << "  <title>" << escape(loaded.world().name) << " (stride plot)</title>\n";
  out << "  <rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  draw_terrain(out, c, terrain, e);
  draw_axis(out, c, terrain, e);
  const int every =
      options.every > 0 ? options.every : std::max(1, static_cast<int>(std::lround(motion.fps / 5)));
  draw_figures(out, c, motion, every);
  draw_footsteps(out, c, motion);
  draw_pelvis_and_title(out, c, loaded.world(), motion, every);
  out << top.str();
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
    return report(status.error());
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
