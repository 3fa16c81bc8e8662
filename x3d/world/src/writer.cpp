// write_world: a World back to world-file text (used by `stride stairs`), and the shortest round-trip number
// format shared with the reader's messages.

#include <charconv>
#include <cmath>
#include <ostream>
#include <sstream>

#include "internal.hpp"
#include "stride/fields.hpp"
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
  bool empty() const { return text_.empty(); }
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

// A whole number as files write it: "2000000", not "2e+06".
std::string integer_text(double value) {
  if (std::abs(value) < 9e18) return std::to_string(static_cast<long long>(value));
  return format_number(value);
}

// A row's value as its attribute's text, in the file's units (fields.hpp).
template <class S>
std::string field_text(const Field<S>& row, double value) {
  switch (row.kind) {
    case FieldKind::number:
      if (row.zero_name && value == 0) return row.zero_name;
      return row.unit == Unit::radian || row.unit == Unit::radian_per_second ? format_degrees(value)
                                                                             : format_number(value);
    case FieldKind::integer:
      return row.zero_name && value == 0 ? std::string(row.zero_name) : integer_text(value);
    case FieldKind::choice: {
      const char* name = choice_name(row, value);
      return name ? name : integer_text(value);
    }
    case FieldKind::flag:
      return value != 0 ? "true" : "false";
    case FieldKind::text:
      break;
  }
  return "";
}

// The fields of a settings table that differ from their defaults, in the table's order.
template <class S>
Attributes changed_fields(std::span<const Field<S>> table, const S& settings) {
  const S defaults{};
  Attributes attributes;
  for (const Field<S>& row : table) {
    if (row.kind == FieldKind::text) {
      if (row.member.text(settings) != row.member.text(defaults))
        attributes.add(row.attribute, escape(row.member.text(settings)));
    } else if (const double value = row.member.get(settings); value != row.member.get(defaults)) {
      attributes.add(row.attribute, field_text(row, value));
    }
  }
  return attributes;
}

// <planner> (and its <weights>) with the fields that differ from the defaults; nothing when none does.
void write_planner(std::ostream& out, const PlannerSettings& settings) {
  const Attributes planner = changed_fields<PlannerSettings>(planner_fields, settings);
  const Attributes weights = changed_fields<CostWeights>(cost_weight_fields, settings.weights);
  if (!weights.empty()) {
    out << "  <planner" << planner.text() << ">\n    <weights" << weights.text() << "/>\n  </planner>\n";
  } else if (!planner.empty()) {
    out << "  <planner" << planner.text() << "/>\n";
  }
}

// Each terrain feature kind as its element, on one line.
std::string element(const TerrainFeature::Flat& f) {
  return "<flat length=\"" + format_number(f.length) + "\"/>";
}
std::string element(const TerrainFeature::Step& f) {
  return "<step rise=\"" + format_number(f.rise) + "\"/>";
}
std::string element(const TerrainFeature::Stairs& f) {
  return "<stairs count=\"" + std::to_string(f.count) + "\" rise=\"" + format_number(f.rise) + "\" tread=\"" +
         format_number(f.tread) + "\"/>";
}
std::string element(const TerrainFeature::Block& f) {
  return "<block length=\"" + format_number(f.length) + "\" height=\"" + format_number(f.height) + "\"/>";
}
std::string element(const TerrainFeature::Gap& f) {
  return "<gap length=\"" + format_number(f.length) + "\"/>";
}
std::string element(const TerrainFeature::Profile& f) {
  std::string text = "<profile points=\"";
  for (std::size_t i = 0; i < f.points.size(); ++i) {
    text += (i ? "  " : "") + format_number(f.points[i].x) + ' ' + format_number(f.points[i].y);
  }
  return text + "\"/>";
}

std::string element(const TerrainFeature::Ramp& f) {
  return "<ramp length=\"" + format_number(f.length) + "\" rise=\"" + format_number(f.rise) + "\"/>";
}

// <heightField> with its heights one grid row (fixed y) to a line.
void write_height_field(std::ostream& out, const HeightGrid& grid) {
  out << "    <heightField xDimension=\"" << grid.x_count << "\" yDimension=\"" << grid.y_count
      << "\" xSpacing=\"" << format_number(grid.x_spacing) << "\" ySpacing=\""
      << format_number(grid.y_spacing) << "\" originX=\"" << format_number(grid.origin.x) << "\" originY=\""
      << format_number(grid.origin.y) << "\"\n        heights=\"";
  for (std::size_t k = 0; k < grid.heights.size(); ++k) {
    if (k > 0) out << (grid.x_count > 0 && k % grid.x_count == 0 ? "\n                 " : " ");
    out << format_number(grid.heights[k]);
  }
  out << "\"/>\n";
}

void write_path(std::ostream& out, const WorldPath& path) {
  Attributes attributes;
  attributes.number_if("cornerRadius", path.corner_radius, 0.0);
  out << "  <path" << attributes.text() << ">\n";
  for (const glm::dvec2& p : path.points)
    out << "    <point x=\"" << format_number(p.x) << "\" y=\"" << format_number(p.y) << "\"/>\n";
  out << "  </path>\n";
}

}  // namespace

std::string write_world(const World& world) {
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out << "<world name=\"" << escape(world.name) << "\">\n";

  if (const Attributes body = changed_fields<Body>(body_fields, world.body); !body.empty())
    out << "  <body" << body.text() << "/>\n";
  write_planner(out, world.planner);
  if (const Attributes motion = changed_fields<WalkOptions>(walk_fields, world.walk); !motion.empty())
    out << "  <motion" << motion.text() << "/>\n";

  Attributes terrain;
  terrain.number_if("startX", world.start_x, 0.0);
  terrain.number_if("startHeight", world.start_height, 0.0);
  terrain.number_if("width", world.width, World{}.width);
  out << "  <terrain" << terrain.text() << ">\n";
  for (const TerrainFeature& f : world.features) {
    out << "    " << std::visit([](const auto& kind) { return element(kind); }, f.shape) << '\n';
  }
  if (world.height_field) write_height_field(out, *world.height_field);
  out << "  </terrain>\n";
  if (world.path) write_path(out, *world.path);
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
