// The world reader: XML text -> World. Order of checks: size, DOCTYPE (refused), well-formedness (libxml2, no
// network, no entity substitution, no DTD loading), the schema (worlds/world.xsd, built in), the values
// (finite numbers), then the engine's rules (engine_rules.cpp).

#include <libxml/parser.h>
#include <libxml/tree.h>
#include <libxml/xmlerror.h>
#include <libxml/xmlschemas.h>
#include <libxml/xmlversion.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <memory>
#include <mutex>
#include <string_view>

#include "internal.hpp"
#include "stride/fields.hpp"
#include "stride/files/files.hpp"
#include "stride/world/world.hpp"

namespace stride {

namespace world_detail {
std::string where(const std::string& file, int line) {
  return line > 0 ? file + ":" + std::to_string(line) + ": " : file + ": ";
}
std::string attribute_problem(const std::string& element, const std::string& attribute,
                              const std::string& what) {
  return element + " attribute '" + attribute + "': " + what;
}
}  // namespace world_detail

namespace {

using world_detail::where;
using world_detail::world_error;

// Collects libxml2's errors as "FILE:LINE: message" (libxml2 would otherwise print them to stderr).
struct ErrorCollector {
  std::string file;
  std::vector<std::string> problems;
};

// libxml2's schema messages quote our long number pattern; say what it means instead.
std::string tidy_message(std::string message) {
  while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) message.pop_back();
  const std::string facet = "[facet 'pattern'] The value '";
  if (auto at = message.find(facet); at != std::string::npos) {
    const auto value_start = at + facet.size();
    const auto value_end = message.find('\'', value_start);
    if (value_end != std::string::npos) {
      const std::string value = message.substr(value_start, value_end - value_start);
      const bool points = message.find("'points'") != std::string::npos;
      message = message.substr(0, at) + "'" + value + "' is not " +
                (points ? "a list of at least two \"x h\" pairs of numbers"
                        : "a number (write digits, e.g. 0.25; NaN and INF are not allowed)");
    }
  }
  // "'x' is not a valid value of the atomic type 'positive'." -> what our types mean.
  const std::pair<const char*, const char*> types[] = {
      {"'number'", "a number (write digits, e.g. 0.25; NaN and INF are not allowed)"},
      {"'positive'", "a number greater than 0 (NaN and INF are not allowed)"},
      {"'nonNegative'", "a number of at least 0 (NaN and INF are not allowed)"},
      {"'points'", "a list of at least two \"x h\" pairs of numbers"}};
  const std::string atomic = "is not a valid value of the atomic type ";
  if (auto at = message.find(atomic); at != std::string::npos) {
    for (const auto& [type, meaning] : types) {
      if (message.compare(at + atomic.size(), std::strlen(type), type) == 0) {
        message = message.substr(0, at) + "is not " + meaning;
        break;
      }
    }
  }
  return message;
}

// libxml2 2.12 made the structured error const.
#if LIBXML_VERSION >= 21200
using ErrorArgument = const xmlError*;
#else
using ErrorArgument = xmlError*;
#endif

void collect_error(void* user_data, ErrorArgument error) {
  auto* collector = static_cast<ErrorCollector*>(user_data);
  if (error == nullptr || error->level == XML_ERR_WARNING) return;
  if (collector->problems.size() >= 50) {
    if (collector->problems.size() == 50)
      collector->problems.push_back(collector->file + ": (more errors left out)");
    return;
  }
  std::string message = error->message ? tidy_message(error->message) : std::string("unknown XML error");
  collector->problems.push_back(where(collector->file, error->line) + message);
}

// Installs the collector for libxml2's errors for as long as it lives (libxml2 keeps the handler per thread).
class ScopedErrorHandler {
 public:
  explicit ScopedErrorHandler(ErrorCollector* collector) {
    xmlSetStructuredErrorFunc(collector, collect_error);
  }
  ~ScopedErrorHandler() { xmlSetStructuredErrorFunc(nullptr, nullptr); }
  ScopedErrorHandler(const ScopedErrorHandler&) = delete;
  ScopedErrorHandler& operator=(const ScopedErrorHandler&) = delete;
};

struct DocDeleter {
  void operator()(xmlDoc* doc) const { xmlFreeDoc(doc); }
};
struct ParserDeleter {
  void operator()(xmlParserCtxt* ctxt) const { xmlFreeParserCtxt(ctxt); }
};
struct ValidDeleter {
  void operator()(xmlSchemaValidCtxt* ctxt) const { xmlSchemaFreeValidCtxt(ctxt); }
};

// The built-in schema, parsed once. Null (and the reason in `schema_problem`) if it does not parse.
xmlSchema* world_schema_model(std::string& schema_problem) {
  static std::once_flag once;
  static xmlSchema* schema = nullptr;
  static std::string problem;
  std::call_once(once, [] {
    xmlInitParser();
    ErrorCollector collector{"world.xsd (built in)", {}};
    ScopedErrorHandler handler(&collector);
    const char* text = world_schema();
    xmlSchemaParserCtxt* parser = xmlSchemaNewMemParserCtxt(text, static_cast<int>(std::strlen(text)));
    if (parser != nullptr) {
      xmlSchemaSetParserStructuredErrors(parser, collect_error, &collector);
      schema = xmlSchemaParse(parser);
      xmlSchemaFreeParserCtxt(parser);
    }
    if (schema == nullptr) {
      problem =
          collector.problems.empty() ? "the built-in world schema does not parse" : collector.problems[0];
    }
  });
  schema_problem = problem;
  return schema;
}

int line_of(const xmlNode* node) { return node ? static_cast<int>(xmlGetLineNo(node)) : 0; }

std::string element_name(const xmlNode* node) { return reinterpret_cast<const char*>(node->name); }

std::optional<std::string> attribute(const xmlNode* node, const char* name) {
  xmlChar* value = xmlGetNoNsProp(node, reinterpret_cast<const xmlChar*>(name));
  if (value == nullptr) return std::nullopt;
  std::string text(reinterpret_cast<const char*>(value));
  xmlFree(value);
  return text;
}

std::string_view trim(std::string_view text) {
  const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  while (!text.empty() && space(text.front())) text.remove_prefix(1);
  while (!text.empty() && space(text.back())) text.remove_suffix(1);
  return text;
}

// Reads the values of one element, reporting each bad value with the element's line.
class ElementReader {
 public:
  ElementReader(const xmlNode* node, const std::string& file, std::vector<std::string>& problems)
      : node_(node), file_(file), problems_(problems) {}

  int line() const { return line_of(node_); }

  // Sets `out` from the attribute when present; the schema has checked its form already.
  void number(const char* name, double& out) {
    if (auto text = attribute(node_, name)) {
      if (auto value = parse_number(name, *text)) out = *value;
    }
  }
  void optional_number(const char* name, std::optional<double>& out) {
    if (auto text = attribute(node_, name)) {
      if (auto value = parse_number(name, *text)) out = *value;
    }
  }
  bool integer(const char* name, long long& out, long long lo, long long hi) {
    auto text = attribute(node_, name);
    if (!text) return false;
    const std::string_view digits = trim(*text);
    long long value = 0;
    auto [end, error] = std::from_chars(digits.data() + (digits.starts_with('+') ? 1 : 0),
                                        digits.data() + digits.size(), value);
    if (error != std::errc() || end != digits.data() + digits.size() || value < lo || value > hi) {
      fail(name, "'" + *text + "' is not a whole number in [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "]");
      return false;
    }
    out = value;
    return true;
  }
  std::optional<std::vector<glm::dvec2>> points(const char* name) {
    auto text = attribute(node_, name);
    if (!text) return std::nullopt;
    std::vector<double> values;
    std::string_view rest = *text;
    while (true) {
      while (!rest.empty() && (rest.front() == ',' || trim(rest.substr(0, 1)).empty())) rest.remove_prefix(1);
      if (rest.empty()) break;
      std::size_t length = 0;
      while (length < rest.size() && rest[length] != ',' && !trim(rest.substr(length, 1)).empty()) ++length;
      auto value = parse_number(name, std::string(rest.substr(0, length)));
      if (!value) return std::nullopt;
      values.push_back(*value);
      rest.remove_prefix(length);
    }
    if (values.size() % 2 != 0) {
      fail(name, "has " + std::to_string(values.size()) + " numbers; it needs \"x h\" pairs (an even count)");
      return std::nullopt;
    }
    std::vector<glm::dvec2> result;
    for (std::size_t i = 0; i + 1 < values.size(); i += 2) result.emplace_back(values[i], values[i + 1]);
    return result;
  }
  void fail(const char* name, const std::string& what) {
    problems_.push_back(where(file_, line()) +
                        world_detail::attribute_problem(element_name(node_), name, what));
  }
  std::optional<std::string> text(const char* name) const { return attribute(node_, name); }

  std::optional<double> parse_number(const char* name, const std::string& text) {
    std::string_view digits = trim(text);
    if (digits.starts_with('+')) digits.remove_prefix(1);
    double value = 0;
    auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (error == std::errc::result_out_of_range) {
      fail(name, "'" + text + "' is out of range");
      return std::nullopt;
    }
    if (error != std::errc() || end != digits.data() + digits.size() || !std::isfinite(value)) {
      fail(name, "'" + text + "' is not a finite number");
      return std::nullopt;
    }
    return value;
  }

 private:
  const xmlNode* node_;
  const std::string& file_;
  std::vector<std::string>& problems_;
};

std::string stem_of(const std::string& path) {
  std::string name = path.substr(path.find_last_of('/') + 1);
  if (auto dot = name.rfind('.'); dot != std::string::npos && dot > 0) name.resize(dot);
  return name;
}

// The line of the first "<!DOCTYPE" or "<!ENTITY", or 0.
int doctype_line(const std::string& text) {
  for (const char* marker : {"<!DOCTYPE", "<!ENTITY"}) {
    if (auto at = text.find(marker); at != std::string::npos) {
      return 1 +
             static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
    }
  }
  return 0;
}

// A whole number of a row's range as files write it (0 is the row's zero_name, when it has one).
void read_integer(ElementReader& r, const char* name, double min, double max, double& out) {
  const auto limit = [](double v) { return static_cast<long long>(std::clamp(v, -9.2e18, 9.2e18)); };
  long long value = 0;
  if (r.integer(name, value, limit(std::ceil(min)), limit(std::floor(max)))) out = static_cast<double>(value);
}

// One field of a settings table from its attribute, when present, in the file's units (fields.hpp). The
// schema has checked the attribute's form; the engine's rules check its range afterwards.
template <class S>
void read_field(ElementReader& r, const Field<S>& row, S& settings) {
  const auto text = r.text(row.attribute);
  if (!text) return;
  const std::string_view value = trim(*text);
  double number = row.member.get ? row.member.get(settings) : 0;
  switch (row.kind) {
    case FieldKind::number:
      if (row.zero_name && value == row.zero_name) {
        number = 0;
      } else if (auto v = r.parse_number(row.attribute, *text)) {
        number = from_file_units(row.unit, *v);
        // 0 is the word's value: the number 0 is refused as out of range (the engine would take it as the
        // word).
        if (row.zero_name && number == 0) {
          r.fail(row.attribute, what_is_wrong(row.kind, row.unit, row.choices, 0, file_range(row), true) +
                                    " or " + row.zero_name);
          return;
        }
      }
      break;
    case FieldKind::integer:
      if (row.zero_name && value == row.zero_name) {
        number = 0;
      } else {
        const Range range = file_range(row);
        read_integer(r, row.attribute, range.min.value, range.max.value, number);
      }
      break;
    case FieldKind::choice:
      number = choice_value(row, value).value_or(number);
      break;
    case FieldKind::flag:
      number = value == "true" || value == "1";
      break;
    case FieldKind::text:
      row.member.set_text(settings, *text);
      return;
  }
  row.member.set(settings, number);
}

template <class S>
void read_fields(ElementReader& r, std::span<const Field<S>> table, S& settings) {
  for (const Field<S>& row : table) read_field(r, row, settings);
}

// One terrain feature, made by TerrainFeature's own constructors (Terrain::from_features checks the values).
std::optional<TerrainFeature> read_feature(ElementReader& r, const xmlNode* node) {
  const std::string kind = element_name(node);
  double length = 0, rise = 0, tread = 0, height = 0;
  if (kind == "flat") {
    r.number("length", length);
    return TerrainFeature::flat(length);
  }
  if (kind == "step") {
    r.number("rise", rise);
    return TerrainFeature::step(rise);
  }
  if (kind == "stairs") {
    long long count = 0;
    r.integer("count", count, 1, 10000);
    r.number("rise", rise);
    r.number("tread", tread);
    return TerrainFeature::stairs(static_cast<int>(count), rise, tread);
  }
  if (kind == "block") {
    r.number("length", length);
    r.number("height", height);
    return TerrainFeature::block(length, height);
  }
  if (kind == "gap") {
    r.number("length", length);
    return TerrainFeature::gap(length);
  }
  if (kind == "ramp") {
    r.number("length", length);
    r.number("rise", rise);
    return TerrainFeature::ramp(length, rise);
  }
  if (kind == "profile") {
    auto points = r.points("points");
    if (!points) return std::nullopt;
    return TerrainFeature::profile(std::move(*points));
  }
  return std::nullopt;  // the schema allows no other
}

// The separators of a list of numbers: white space and commas.
bool list_separator(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == ','; }

// The numbers of a list, one string_view each (no copy).
std::vector<std::string_view> list_items(std::string_view text) {
  std::vector<std::string_view> items;
  std::size_t k = 0;
  while (k < text.size()) {
    while (k < text.size() && list_separator(text[k])) ++k;
    const std::size_t begin = k;
    while (k < text.size() && !list_separator(text[k])) ++k;
    if (k > begin) items.push_back(text.substr(begin, k - begin));
  }
  return items;
}

// Whether "xDimension by yDimension" grid points are more than the engine takes (max_height_field_points),
// checked by division so no product overflows.
bool too_many_grid_points(unsigned long long x, unsigned long long y) {
  return x != 0 && y != 0 && x > max_height_field_points / y;
}

std::string too_many_grid_points_message(unsigned long long x, unsigned long long y) {
  return std::to_string(x) + " by " + std::to_string(y) + " grid points are more than the " +
         std::to_string(max_height_field_points) + " allowed";
}

// <heightField>: dimensions and their product first, then the count of heights, and only then the heights
// themselves, so a hostile grid allocates nothing before it is known to fit.
std::optional<HeightGrid> read_height_field(ElementReader& r) {
  HeightGrid grid;
  long long x_count = 0, y_count = 0;
  const long long most = static_cast<long long>(max_height_field_points);
  if (!r.integer("xDimension", x_count, 2, most) || !r.integer("yDimension", y_count, 2, most))
    return std::nullopt;
  const auto x = static_cast<unsigned long long>(x_count), y = static_cast<unsigned long long>(y_count);
  if (too_many_grid_points(x, y)) {
    r.fail("xDimension", too_many_grid_points_message(x, y));
    return std::nullopt;
  }
  grid.x_count = static_cast<std::size_t>(x);
  grid.y_count = static_cast<std::size_t>(y);
  r.number("xSpacing", grid.x_spacing);
  r.number("ySpacing", grid.y_spacing);
  r.number("originX", grid.origin.x);
  r.number("originY", grid.origin.y);
  const std::string text = r.text("heights").value_or("");
  const std::vector<std::string_view> items = list_items(text);
  const std::size_t needed = grid.x_count * grid.y_count;
  if (items.size() != needed) {
    r.fail("heights", "has " + std::to_string(items.size()) + " heights where " + std::to_string(x) + " by " +
                          std::to_string(y) + " grid points need " + std::to_string(needed));
    return std::nullopt;
  }
  grid.heights.reserve(needed);
  for (std::size_t k = 0; k < items.size(); ++k) {
    std::string_view digits = items[k];
    if (digits.starts_with('+')) digits.remove_prefix(1);
    double value = 0;
    auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (error != std::errc() || end != digits.data() + digits.size() || !std::isfinite(value)) {
      r.fail("heights", "height " + std::to_string(k + 1) + " ('" + std::string(items[k].substr(0, 40)) +
                            "') is not a finite number");
      return std::nullopt;
    }
    grid.heights.push_back(value);
  }
  return grid;
}

// <path cornerRadius="..."> and its <point x y> children, each point's line in `lines`.
WorldPath read_path(ElementReader& r, const xmlNode* node, const std::string& file,
                    std::vector<std::string>& problems, world_detail::WorldLines& lines) {
  WorldPath path;
  r.number("cornerRadius", path.corner_radius);
  for (const xmlNode* child = node->children; child != nullptr; child = child->next) {
    if (child->type != XML_ELEMENT_NODE) continue;
    ElementReader p(child, file, problems);
    glm::dvec2 point{0.0};
    p.number("x", point.x);
    p.number("y", point.y);
    path.points.push_back(point);
    lines.path_points.push_back(p.line());
  }
  return path;
}

// The route's defaults: the whole path when there is one (from its first point to its last), else 0.3 m in
// from the terrain's ends (a quarter of a shorter terrain). Nothing is set where the path or terrain is bad:
// the engine's rules report that.
void set_route_defaults(World& world, const Result<Terrain>& terrain, bool has_from, bool has_to) {
  double lo = 0, hi = 0;
  if (world.path) {
    const auto path = world_detail::build_path(world);
    if (!*path) return;
    hi = (*path)->length();
  } else {
    if (!terrain) return;
    const double margin = std::min(0.3, (terrain->end_x() - terrain->start_x()) / 4);
    lo = terrain->start_x() + margin;
    hi = terrain->end_x() - margin;
  }
  if (!has_from) world.route.from = lo;
  if (!has_to) world.route.to = hi;
}

Result<LoadedWorld> convert(const xmlNode* root, const std::string& file) {
  std::vector<std::string> problems;
  World world;
  world_detail::WorldLines lines;
  lines.file = file;
  lines.world = line_of(root);
  world.name = attribute(root, "name").value_or(stem_of(file));
  bool has_route_from = false, has_route_to = false;
  for (const xmlNode* node = root->children; node != nullptr; node = node->next) {
    if (node->type != XML_ELEMENT_NODE) continue;
    const std::string name = element_name(node);
    ElementReader r(node, file, problems);
    if (name == "body") {
      lines.body = r.line();
      read_fields<Body>(r, body_fields, world.body);
    } else if (name == "planner") {
      lines.planner = r.line();
      read_fields<PlannerSettings>(r, planner_fields, world.planner);
      for (const xmlNode* child = node->children; child != nullptr; child = child->next) {
        if (child->type != XML_ELEMENT_NODE) continue;
        ElementReader w(child, file, problems);
        lines.weights = w.line();
        read_fields<CostWeights>(w, cost_weight_fields, world.planner.weights);
      }
    } else if (name == "motion") {
      lines.motion = r.line();
      read_fields<WalkOptions>(r, walk_fields, world.walk);
    } else if (name == "terrain") {
      lines.terrain = r.line();
      r.number("startX", world.start_x);
      r.number("startHeight", world.start_height);
      r.number("width", world.width);
      std::size_t elements = 0;
      for (const xmlNode* child = node->children; child != nullptr; child = child->next) {
        if (child->type != XML_ELEMENT_NODE) continue;
        ++elements;
        ElementReader f(child, file, problems);
        if (element_name(child) == "heightField") {
          if (lines.height_field == 0) lines.height_field = f.line();
          world.height_field = read_height_field(f);
        } else if (auto feature = read_feature(f, child)) {
          world.features.push_back(std::move(*feature));
          lines.features.push_back(f.line());
        }
      }
      // A height field is the whole terrain: it places itself, and features would need a place on it.
      if (lines.height_field && elements > 1)
        problems.push_back(where(file, lines.height_field) +
                           "heightField: a height field is the whole terrain; the terrain has " +
                           std::to_string(elements - 1) + " other element(s) beside it");
      for (const char* placed : {"startX", "startHeight"})
        if (lines.height_field && attribute(node, placed))
          r.fail(placed, "has no meaning with a heightField (the grid's origin places it)");
    } else if (name == "path") {
      lines.path = r.line();
      world.path = read_path(r, node, file, problems, lines);
    } else if (name == "route") {
      lines.route = r.line();
      has_route_from = attribute(node, "from").has_value();
      has_route_to = attribute(node, "to").has_value();
      r.number("from", world.route.from);
      r.number("to", world.route.to);
    } else if (name == "input") {
      WalkInput input;
      r.number("at", input.at);
      r.optional_number("speed", input.speed);
      r.optional_number("stepLength", input.step_length);
      r.optional_number("liftHeight", input.lift_height);
      r.optional_number("goal", input.goal);
      world.inputs.push_back(input);
      lines.inputs.push_back(r.line());
    }
  }
  if (!problems.empty()) return world_error(problems);
  // Route defaults need the terrain's extent: build it before the checks, which take it as built.
  auto terrain = world.height_field
                     ? Result<Terrain>(Error::invalid_argument("terrain", "a height field"))
                     : Terrain::from_features(world.features, world.start_x, world.start_height);
  set_route_defaults(world, terrain, has_route_from, has_route_to);
  return world_detail::check_engine_rules(std::move(world), std::move(terrain), lines);
}

// A <heightField> in `terrain` with more grid points than the engine takes, refused before the schema and
// before its heights are looked at: "FILE:LINE: heightField attribute 'xDimension': ...". Dimensions that
// are not whole numbers are left to the schema.
std::optional<std::string> oversized_height_field(const xmlNode* terrain, const std::string& file) {
  for (const xmlNode* child = terrain->children; child != nullptr; child = child->next) {
    if (child->type != XML_ELEMENT_NODE || element_name(child) != "heightField") continue;
    unsigned long long counts[2] = {0, 0};
    for (int k = 0; k < 2; ++k) {
      const std::string text = attribute(child, k == 0 ? "xDimension" : "yDimension").value_or("");
      const std::string_view digits = trim(text);
      auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), counts[k]);
      if (error != std::errc() || end != digits.data() + digits.size()) counts[k] = 0;
    }
    if (too_many_grid_points(counts[0], counts[1]))
      return where(file, line_of(child)) +
             world_detail::attribute_problem("heightField", "xDimension",
                                             too_many_grid_points_message(counts[0], counts[1]));
  }
  return std::nullopt;
}

}  // namespace

Result<LoadedWorld> read_world_string(const std::string& text, const std::string& name_for_messages) {
  const std::string& file = name_for_messages;
  if (text.size() > max_world_bytes) {
    return world_error({where(file, 0) + "the file is " + std::to_string(text.size()) +
                        " bytes; world files " + "may be at most " + std::to_string(max_world_bytes) +
                        " bytes"});
  }
  if (int line = doctype_line(text)) {
    return world_error(
        {where(file, line) + "DOCTYPE and ENTITY declarations are not allowed in world files"});
  }
  std::string schema_problem;
  xmlSchema* schema = world_schema_model(schema_problem);
  if (schema == nullptr) return world_error({schema_problem}, "schema");

  ErrorCollector collector{file, {}};
  ScopedErrorHandler handler(&collector);
  std::unique_ptr<xmlParserCtxt, ParserDeleter> parser(xmlNewParserCtxt());
  if (!parser) return world_error({where(file, 0) + "out of memory"});
  // No XML_PARSE_NOENT (entities are not substituted), no XML_PARSE_DTDLOAD / DTDATTR / DTDVALID (no DTD is
  // loaded), XML_PARSE_NONET (nothing from the network); no XInclude processing is ever run.
  const int options = XML_PARSE_NONET | XML_PARSE_BIG_LINES | XML_PARSE_NOCDATA;
  std::unique_ptr<xmlDoc, DocDeleter> doc(xmlCtxtReadMemory(
      parser.get(), text.data(), static_cast<int>(text.size()), file.c_str(), nullptr, options));
  if (!doc || !collector.problems.empty()) {
    if (collector.problems.empty())
      collector.problems.push_back(where(file, 0) + "not a well-formed XML document");
    return world_error(collector.problems);
  }
  if (doc->intSubset != nullptr || doc->extSubset != nullptr) {
    return world_error({where(file, 1) + "DOCTYPE declarations are not allowed in world files"});
  }
  // More terrain features than the engine takes (max_terrain_features) are refused before the schema, whose
  // maxOccurs would only say "This element is not expected" (and take seconds over a million of them).
  // The same for a path's points (max_path_points).
  if (const xmlNode* top = xmlDocGetRootElement(doc.get())) {
    for (const xmlNode* node = top->children; node != nullptr; node = node->next) {
      if (node->type != XML_ELEMENT_NODE) continue;
      const std::string name = element_name(node);
      const bool terrain = name == "terrain";
      if (!terrain && name != "path") continue;
      std::size_t children = 0;
      for (const xmlNode* child = node->children; child != nullptr; child = child->next) {
        children += child->type == XML_ELEMENT_NODE;
      }
      if (terrain)
        if (auto oversized = oversized_height_field(node, file)) return world_error({*oversized});
      const std::size_t most = terrain ? max_terrain_features : max_path_points;
      if (children > most) {
        return world_error({where(file, line_of(node)) + name + " has " + std::to_string(children) +
                            (terrain ? " features" : " points") + "; at most " + std::to_string(most) +
                            " are allowed"});
      }
    }
  }
  std::unique_ptr<xmlSchemaValidCtxt, ValidDeleter> validator(xmlSchemaNewValidCtxt(schema));
  if (!validator) return world_error({where(file, 0) + "out of memory"});
  xmlSchemaSetValidStructuredErrors(validator.get(), collect_error, &collector);
  const int valid = xmlSchemaValidateDoc(validator.get(), doc.get());
  if (valid != 0 || !collector.problems.empty()) {
    if (collector.problems.empty()) collector.problems.push_back(where(file, 0) + "does not match world.xsd");
    return world_error(collector.problems);
  }
  const xmlNode* root = xmlDocGetRootElement(doc.get());
  if (root == nullptr) return world_error({where(file, 0) + "the document is empty"});
  return convert(root, file);
}

Result<LoadedWorld> read_world_file(const std::string& path) {
  auto text = files::read_file(path, max_world_bytes, "world file");
  if (!text) return text.error();
  return read_world_string(*text, path);
}

}  // namespace stride
