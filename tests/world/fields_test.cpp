// The field tables (stride/fields.hpp) in world files: the schema's settings types are made from them; every
// row's range holds through the reader, a value just inside each end accepted and one just outside refused
// with the file, the line and the attribute named; every row is written and read back.
#include "stride/fields.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <span>
#include <sstream>

#include "stride/world/world.hpp"

namespace stride {
namespace {

const std::filesystem::path source_dir = STRIDE_SOURCE_DIR;

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(WorldSchema, SettingsComeFromTheFieldTables) {
  // tools/embed-world-schema.sh rewrites worlds/world.xsd's settings types from the tables; this fails until
  // it is rerun after a row changes.
  const std::string xsd = read_text(source_dir / "worlds/world.xsd");
  ASSERT_NE(xsd.find("Generated from the field tables"), std::string::npos);
  ASSERT_NE(xsd.find("End of the generated part"), std::string::npos);
  EXPECT_EQ(with_generated_settings_schema(xsd), xsd);
  const auto declared = [&](const char* attribute) {
    return xsd.find(std::string("<xs:attribute name=\"") + attribute + "\"") != std::string::npos;
  };
  for (const auto& row : body_fields) EXPECT_TRUE(declared(row.attribute)) << row.attribute;
  for (const auto& row : planner_fields) EXPECT_TRUE(declared(row.attribute)) << row.attribute;
  for (const auto& row : cost_weight_fields) EXPECT_TRUE(declared(row.attribute)) << row.attribute;
  for (const auto& row : walk_fields) EXPECT_TRUE(declared(row.attribute)) << row.attribute;
}

// A world with one settings element holding one attribute, on line 2 (weights: line 3, inside <planner>).
std::string world_with(const std::string& element, const std::string& attribute, const std::string& value) {
  const std::string setting = attribute + "=\"" + value + "\"";
  const std::string settings = element == "weights" ? "<planner>\n<weights " + setting + "/></planner>"
                                                    : "<" + element + " " + setting + "/>";
  return "<world>\n" + settings +
         "\n<terrain><flat length=\"10\"/></terrain><route from=\"2\" to=\"8\"/></world>";
}

// A value's text with enough digits that "just inside" and "just outside" stay apart.
std::string text_of(double value) {
  char text[40];
  std::snprintf(text, sizeof text, "%.15g", value);
  return text;
}

// Reads a world whose `element` sets `row` to `value` (file units): accepted, or refused naming file, line
// and attribute.
template <class S>
void expect_read(const std::string& element, const Field<S>& row, const std::string& value, bool accepted) {
  const int line = element == "weights" ? 3 : 2;
  auto read = read_world_string(world_with(element, row.attribute, value), "edges.xml");
  const std::string label = element + " " + row.attribute + "=\"" + value + "\"";
  if (accepted) {
    EXPECT_TRUE(read.ok()) << label << ": " << read.error().message;
    return;
  }
  ASSERT_FALSE(read.ok()) << label << " was accepted";
  const std::string& message = read.error().message;
  EXPECT_EQ(message.rfind("edges.xml:" + std::to_string(line) + ":", 0), 0u) << label << ": " << message;
  EXPECT_NE(message.find("'" + std::string(row.attribute) + "'"), std::string::npos)
      << label << ": " << message;
}

// Just inside and just outside each finite end of each number or whole-number row's range, given the
// defaults of the other fields (so a range that depends on them, step_length <= 1.6 leg length, is tested at
// its default bound).
template <class S>
void expect_ranges_hold(const std::string& element, std::span<const Field<S>> table) {
  for (const Field<S>& row : table) {
    if (row.kind != FieldKind::number && row.kind != FieldKind::integer) continue;
    const Range range = effective_range(row, S{});
    const bool whole = row.kind == FieldKind::integer;
    const auto check_end = [&](Bound bound, double outward) {
      if (!std::isfinite(bound.value)) return;
      const double end = to_file_units(row.unit, bound.value);
      const double step = whole ? 1 : 1e-6 * std::max(1.0, std::abs(end));
      // A closed end itself is inside; by a hair inward, so that an end converted to degrees and back (or
      // computed from other fields) is not lost to rounding. A range of one value: that value.
      const double hair =
          whole || range.min.value == range.max.value ? 0 : 1e-12 * std::max(1.0, std::abs(end));
      const double inside = bound.closed ? end - outward * hair : end - outward * step;
      const double outside = bound.closed ? end + outward * step : end;
      double inside_engine = from_file_units(row.unit, inside);
      if (row.zero_name && inside_engine == 0) inside_engine = 1;  // 0 is written as its word
      expect_read(element, row,
                  whole ? std::to_string(static_cast<long long>(inside_engine)) : text_of(inside), true);
      expect_read(element, row, whole ? std::to_string(static_cast<long long>(outside)) : text_of(outside),
                  false);
    };
    check_end(range.min, -1);
    check_end(range.max, +1);
  }
}

TEST(WorldFields, EveryRangeHoldsAtBothEndsThroughTheReader) {
  expect_ranges_hold<Body>("body", body_fields);
  expect_ranges_hold<PlannerSettings>("planner", planner_fields);
  expect_ranges_hold<CostWeights>("weights", cost_weight_fields);
  expect_ranges_hold<WalkOptions>("motion", walk_fields);
}

TEST(WorldFields, ChoicesAndFlagsAreReadByName) {
  for (const char* name : search_names) expect_read("planner", planner_fields[0], name, true);
  expect_read("planner", planner_fields[0], "greedy", false);
  for (const char* name : gait_names) expect_read("motion", walk_fields[1], name, true);
  expect_read("motion", walk_fields[1], "robot", false);
  const Field<PlannerSettings>& reuse = *find_field<PlannerSettings>(planner_fields, "reuse_feasibility");
  expect_read("planner", reuse, "false", true);
  expect_read("planner", reuse, "maybe", false);
  expect_read("planner", *find_field<PlannerSettings>(planner_fields, "lookahead"), "auto", true);
}

TEST(WorldFields, AngleMessagesAreInDegrees) {
  auto read = read_world_string(world_with("body", "kneeMax", "180"), "knee.xml");
  ASSERT_FALSE(read.ok());
  EXPECT_EQ(read.error().message,
            "knee.xml:2: body attribute 'kneeMax': is 180 deg; it must be in (0, 170] deg");
  auto step = read_world_string(world_with("body", "stepLength", "1.4"), "step.xml");
  ASSERT_FALSE(step.ok());
  EXPECT_EQ(
      step.error().message,
      "step.xml:2: body attribute 'stepLength': is 1.4 m; it must be in [0.1, 1.3536] m, the upper bound "
      "being 1.6 leg length");
}

// Each row set to a value other than its default (inside its range) is written and read back.
template <class S>
void expect_round_trip(std::span<const Field<S>> table, S World::*part) {
  for (const Field<S>& row : table) {
    World world;
    world.features = {TerrainFeature::flat(10)};
    world.route = {2, 8};
    const S defaults{};
    double value = row.member.get(defaults);
    if (row.kind == FieldKind::choice || row.kind == FieldKind::flag) {
      value = value == 0 ? 1 : 0;
    } else {
      const Range range = effective_range(row, defaults);
      const double toward = std::isfinite(range.max.value) ? range.max.value : value + 1;
      value = row.kind == FieldKind::integer ? std::floor((value + toward) / 2 + 0.5) : (value + toward) / 2;
      if (value == row.member.get(defaults)) value = range.min.value;
    }
    if (value == row.member.get(defaults))
      continue;  // a range of one value (knee_min): nothing else to write
    row.member.set(world.*part, value);
    auto loaded = load_world(world);
    ASSERT_TRUE(loaded.ok()) << row.name << ": " << loaded.error().message;
    const std::string text = write_world(world);
    EXPECT_NE(text.find(std::string(row.attribute) + "=\""), std::string::npos) << row.name << "\n" << text;
    auto back = read_world_string(text, "back.xml");
    ASSERT_TRUE(back.ok()) << row.name << ": " << back.error().message;
    EXPECT_NEAR(row.member.get(back->world().*part), value, 1e-12) << row.name;
  }
}

TEST(WorldFields, EveryRowIsWrittenAndReadBack) {
  expect_round_trip<Body>(body_fields, &World::body);
  expect_round_trip<PlannerSettings>(planner_fields, &World::planner);
  expect_round_trip<WalkOptions>(walk_fields, &World::walk);
  for (const auto& row : cost_weight_fields) {
    World world;
    world.features = {TerrainFeature::flat(10)};
    world.route = {2, 8};
    row.member.set(world.planner.weights, row.member.get(CostWeights{}) + 0.5);
    auto back = read_world_string(write_world(world), "back.xml");
    ASSERT_TRUE(back.ok()) << row.name << ": " << back.error().message;
    EXPECT_EQ(back->world().planner.weights, world.planner.weights) << row.name;
  }
}

}  // namespace
}  // namespace stride
