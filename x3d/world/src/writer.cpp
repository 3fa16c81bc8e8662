// write_world: a World back to world-file text (used by `stride stairs`), and the shortest round-trip number
// format shared with the reader's messages.

#include <charconv>
#include <cmath>
#include <ostream>
#include <sstream>

#include "internal.hpp"
#include "stride/files/files.hpp"
#include "stride/files/number_text.hpp"
#include "stride/world/world.hpp"

namespace stride {

namespace world_detail {

std::string format_number(double value) {
  char text[64];
  auto [end, error] = std::to_chars(text, text + sizeof text, value);
  if (error != std::errc()) return "0";
  return std::string(text, end);
}

}  // namespace world_detail

namespace {

using world_detail::format_number;

// Degrees for the file: 12 significant digits, so 35 * degrees / degrees reads "35", not
// "35.000000000000007".
std::string format_degrees(double radians) { return files::general(radians / degrees, 12); }

std::string escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        if (static_cast<unsigned char>(c) >= 0x20) out += c;
    }
  }
  return out;
}

class Attributes {
 public:
  void add(const char* name, const std::string& value) {
    text_ += std::string(" ") + name + "=\"" + value + "\"";
  }
  void number(const char* name, double value) { add(name, format_number(value)); }
  void number_if(const char* name, double value, double default_value) {
    if (value != default_value) number(name, value);
  }
  void degrees_if(const char* name, double value, double default_value) {
    if (value != default_value) add(name, format_degrees(value));
  }
  bool empty() const { return text_.empty(); }
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

// <planner> (and its <weights>) with the fields that differ from the defaults; nothing when none does.
void write_planner(std::ostream& out, const PlannerSettings& planner_settings) {
  const PlannerSettings p = planner_settings, pd{};
  Attributes planner;
  if (p.search != pd.search) planner.add("search", to_string(p.search));
  if (p.lookahead != pd.lookahead)
    planner.add("lookahead", p.lookahead == 0 ? "auto" : std::to_string(p.lookahead));
  planner.number_if("resolution", p.resolution, pd.resolution);
  if (p.node_budget != pd.node_budget) planner.add("nodeBudget", std::to_string(p.node_budget));
  planner.number_if("timeBudget", p.time_budget, pd.time_budget);
  if (p.reuse_feasibility != pd.reuse_feasibility)
    planner.add("reuseFeasibility", p.reuse_feasibility ? "true" : "false");
  Attributes weights;
  weights.number_if("perStep", p.weights.per_step, pd.weights.per_step);
  weights.number_if("lengthDeviation", p.weights.length_deviation, pd.weights.length_deviation);
  weights.number_if("climb", p.weights.climb, pd.weights.climb);
  weights.number_if("drop", p.weights.drop, pd.weights.drop);
  if (!weights.empty()) {
    out << "  <planner" << planner.text() << ">\n    <weights" << weights.text() << "/>\n  </planner>\n";
  } else if (!planner.empty()) {
    out << "  <planner" << planner.text() << "/>\n";
  }
}

// One terrain feature as its element, on one line.
void write_feature(std::ostream& out, const TerrainFeature& f) {
  switch (f.kind) {
    case TerrainFeature::Kind::flat:
      out << "<flat length=\"" << format_number(f.length) << "\"/>";
      break;
    case TerrainFeature::Kind::step:
      out << "<step rise=\"" << format_number(f.rise) << "\"/>";
      break;
    case TerrainFeature::Kind::stairs:
      out << "<stairs count=\"" << f.count << "\" rise=\"" << format_number(f.rise) << "\" tread=\""
          << format_number(f.tread) << "\"/>";
      break;
    case TerrainFeature::Kind::block:
      out << "<block length=\"" << format_number(f.length) << "\" height=\"" << format_number(f.height)
          << "\"/>";
      break;
    case TerrainFeature::Kind::gap:
      out << "<gap length=\"" << format_number(f.length) << "\"/>";
      break;
    case TerrainFeature::Kind::profile: {
      out << "<profile points=\"";
      for (std::size_t i = 0; i < f.points.size(); ++i) {
        out << (i ? "  " : "") << format_number(f.points[i].x) << ' ' << format_number(f.points[i].y);
      }
      out << "\"/>";
      break;
    }
  }
}

}  // namespace

std::string write_world(const World& world) {
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out << "<world name=\"" << escape(world.name) << "\">\n";

  const Body b = world.body, d{};
  Attributes body;
  body.number_if("thigh", b.geometry.thigh, d.geometry.thigh);
  body.number_if("shank", b.geometry.shank, d.geometry.shank);
  body.number_if("ankleHeight", b.geometry.ankle_height, d.geometry.ankle_height);
  body.number_if("heelLength", b.geometry.heel_length, d.geometry.heel_length);
  body.number_if("toeLength", b.geometry.toe_length, d.geometry.toe_length);
  body.number_if("hipWidth", b.geometry.hip_width, d.geometry.hip_width);
  body.degrees_if("hipMin", b.limits.hip.min, d.limits.hip.min);
  body.degrees_if("hipMax", b.limits.hip.max, d.limits.hip.max);
  body.degrees_if("kneeMin", b.limits.knee.min, d.limits.knee.min);
  body.degrees_if("kneeMax", b.limits.knee.max, d.limits.knee.max);
  body.degrees_if("ankleMin", b.limits.ankle.min, d.limits.ankle.min);
  body.degrees_if("ankleMax", b.limits.ankle.max, d.limits.ankle.max);
  body.degrees_if("maxHeelRise", b.limits.max_heel_rise, d.limits.max_heel_rise);
  body.degrees_if("maxJointSpeed", b.limits.max_joint_speed, d.limits.max_joint_speed);
  body.number_if("stepLength", b.gait.step_length, d.gait.step_length);
  body.number_if("liftHeight", b.gait.lift_height, d.gait.lift_height);
  body.number_if("speed", b.gait.speed, d.gait.speed);
  body.number_if("clearance", b.gait.clearance, d.gait.clearance);
  body.number_if("edgeMargin", b.gait.edge_margin, d.gait.edge_margin);
  if (!body.empty()) out << "  <body" << body.text() << "/>\n";

  write_planner(out, world.planner);

  if (world.walk.fps != WalkOptions{}.fps)
    out << "  <motion fps=\"" << format_number(world.walk.fps) << "\"/>\n";

  Attributes terrain;
  terrain.number_if("startX", world.start_x, 0.0);
  terrain.number_if("startHeight", world.start_height, 0.0);
  terrain.number_if("width", world.width, World{}.width);
  out << "  <terrain" << terrain.text() << ">\n";
  for (const TerrainFeature& f : world.features) {
    out << "    ";
    write_feature(out, f);
    out << '\n';
  }
  out << "  </terrain>\n";
  out << "  <route from=\"" << format_number(world.route.from) << "\" to=\"" << format_number(world.route.to)
      << "\"/>\n";
  for (const WalkInput& input : world.inputs) {
    Attributes a;
    a.number("at", input.at);
    if (input.speed) a.number("speed", *input.speed);
    if (input.step_length) a.number("stepLength", *input.step_length);
    if (input.lift_height) a.number("liftHeight", *input.lift_height);
    if (input.goal) a.number("goal", *input.goal);
    out << "  <input" << a.text() << "/>\n";
  }
  out << "</world>\n";
  return out.str();
}

Status write_world_file(const std::string& path, const World& world) {
  return files::write_file_atomically(path, write_world(world));
}

}  // namespace stride
