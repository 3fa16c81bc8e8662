// The world reader: every field of the engine can be set and reads back as written; the built-in schema is
// worlds/world.xsd; bad files are refused with the file, the line and the field named; the parser loads
// nothing from outside the file.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "refusal_checks.hpp"
#include "stride/world/world.hpp"

namespace stride {
namespace {

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

const std::filesystem::path source_dir = STRIDE_SOURCE_DIR;

// A world that sets every field to something other than its default.
const char* every_field = R"(<?xml version="1.0"?>
<world name="every field">
  <body thigh="0.45" shank="0.44" ankleHeight="0.07" heelLength="0.05" toeLength="0.19" hipWidth="0.2"
        hipMin="-25" hipMax="95" kneeMin="0" kneeMax="125" ankleMin="-35" ankleMax="28" maxHeelRise="30"
        maxJointSpeed="200"
        stepLength="0.6" liftHeight="0.06" speed="1.1" clearance="0.03" edgeMargin="0.015"/>
  <planner search="optimal" lookahead="4" resolution="0.01" nodeBudget="12345" timeBudget="2.5"
           reuseFeasibility="false">
    <weights perStep="1.5" lengthDeviation="2.5" climb="3.5" drop="1.25"/>
  </planner>
  <motion fps="60"/>
  <terrain startX="-1" startHeight="0.5" width="2">
    <flat length="2"/>
    <stairs count="3" rise="0.17" tread="0.35"/>
    <flat length="1.2"/>
    <step rise="-0.3"/>
    <block length="0.1" height="0.15"/>
    <gap length="0.4"/>
    <profile points="0 0  1 0  1 0.2  2 0.2"/>
  </terrain>
  <route from="-0.6" to="5.5"/>
  <input at="1" speed="0.9"/>
  <input at="2.5" stepLength="0.55" liftHeight="0.04" goal="5"/>
</world>
)";

TEST(WorldSchema, BuiltInMatchesFile) {
  // tools/embed-world-schema.sh regenerates the built-in copy; this fails until it is rerun after an edit.
  EXPECT_EQ(std::string(world_schema()), read_text(source_dir / "worlds/world.xsd"));
}

TEST(WorldReader, ReadsEveryField) {
  auto result = read_world_string(every_field, "every.xml");
  ASSERT_TRUE(result.ok()) << result.error().message;
  const World& w = result->world();
  EXPECT_EQ(w.name, "every field");
  EXPECT_DOUBLE_EQ(w.body.geometry.thigh, 0.45);
  EXPECT_DOUBLE_EQ(w.body.geometry.shank, 0.44);
  EXPECT_DOUBLE_EQ(w.body.geometry.ankle_height, 0.07);
  EXPECT_DOUBLE_EQ(w.body.geometry.heel_length, 0.05);
  EXPECT_DOUBLE_EQ(w.body.geometry.toe_length, 0.19);
  EXPECT_DOUBLE_EQ(w.body.geometry.hip_width, 0.2);
  EXPECT_DOUBLE_EQ(w.body.limits.hip.min, -25 * degrees);
  EXPECT_DOUBLE_EQ(w.body.limits.hip.max, 95 * degrees);
  EXPECT_DOUBLE_EQ(w.body.limits.knee.min, 0);
  EXPECT_DOUBLE_EQ(w.body.limits.knee.max, 125 * degrees);
  EXPECT_DOUBLE_EQ(w.body.limits.ankle.min, -35 * degrees);
  EXPECT_DOUBLE_EQ(w.body.limits.ankle.max, 28 * degrees);
  EXPECT_DOUBLE_EQ(w.body.limits.max_heel_rise, 30 * degrees);
  EXPECT_DOUBLE_EQ(w.body.limits.max_joint_speed, 200 * degrees);
  EXPECT_DOUBLE_EQ(w.body.gait.step_length, 0.6);
  EXPECT_DOUBLE_EQ(w.body.gait.lift_height, 0.06);
  EXPECT_DOUBLE_EQ(w.body.gait.speed, 1.1);
  EXPECT_DOUBLE_EQ(w.body.gait.clearance, 0.03);
  EXPECT_DOUBLE_EQ(w.body.gait.edge_margin, 0.015);
  EXPECT_EQ(w.planner.search, Search::optimal);
  EXPECT_EQ(w.planner.lookahead, 4);
  EXPECT_DOUBLE_EQ(w.planner.resolution, 0.01);
  EXPECT_EQ(w.planner.node_budget, 12345u);
  EXPECT_DOUBLE_EQ(w.planner.time_budget, 2.5);
  EXPECT_FALSE(w.planner.reuse_feasibility);
  EXPECT_DOUBLE_EQ(w.planner.weights.per_step, 1.5);
  EXPECT_DOUBLE_EQ(w.planner.weights.length_deviation, 2.5);
  EXPECT_DOUBLE_EQ(w.planner.weights.climb, 3.5);
  EXPECT_DOUBLE_EQ(w.planner.weights.drop, 1.25);
  EXPECT_DOUBLE_EQ(w.walk.fps, 60);
  EXPECT_DOUBLE_EQ(w.start_x, -1);
  EXPECT_DOUBLE_EQ(w.start_height, 0.5);
  EXPECT_DOUBLE_EQ(w.width, 2);
  ASSERT_EQ(w.features.size(), 7u);
  EXPECT_EQ(w.features[1].kind(), TerrainFeature::Kind::stairs);
  EXPECT_EQ(w.features[1], TerrainFeature::stairs(3, 0.17, 0.35));
  EXPECT_EQ(w.features[3].kind(), TerrainFeature::Kind::step);
  EXPECT_EQ(w.features[3], TerrainFeature::step(-0.3));
  EXPECT_EQ(w.features[4].kind(), TerrainFeature::Kind::block);
  EXPECT_EQ(w.features[4], TerrainFeature::block(0.1, 0.15));
  EXPECT_EQ(w.features[5].kind(), TerrainFeature::Kind::gap);
  const auto* profile = w.features[6].as<TerrainFeature::Profile>();
  ASSERT_NE(profile, nullptr);
  ASSERT_EQ(profile->points.size(), 4u);
  EXPECT_DOUBLE_EQ(profile->points[2].x, 1);
  EXPECT_DOUBLE_EQ(profile->points[2].y, 0.2);
  EXPECT_DOUBLE_EQ(w.route.from, -0.6);
  EXPECT_DOUBLE_EQ(w.route.to, 5.5);
  ASSERT_EQ(w.inputs.size(), 2u);
  EXPECT_DOUBLE_EQ(*w.inputs[0].speed, 0.9);
  EXPECT_FALSE(w.inputs[0].step_length.has_value());
  EXPECT_DOUBLE_EQ(w.inputs[1].at, 2.5);
  EXPECT_DOUBLE_EQ(*w.inputs[1].step_length, 0.55);
  EXPECT_DOUBLE_EQ(*w.inputs[1].lift_height, 0.04);
  EXPECT_DOUBLE_EQ(*w.inputs[1].goal, 5);
  EXPECT_DOUBLE_EQ(result->terrain().start_x(), -1);
  EXPECT_NEAR(result->terrain().height_at(1.9), 0.5 + 3 * 0.17, 1e-12);  // on the top tread
}

TEST(WorldReader, DefaultsWhenAbsent) {
  auto w = read_world_string(R"(<world><terrain><flat length="4"/></terrain></world>)", "dir/plain.xml");
  ASSERT_TRUE(w.ok()) << w.error().message;
  EXPECT_EQ(w->world().name, "plain");  // the file's stem
  EXPECT_DOUBLE_EQ(w->world().route.from, 0.3);
  EXPECT_DOUBLE_EQ(w->world().route.to, 3.7);
  const Body body;
  EXPECT_EQ(w->world().body.gait.step_length, body.gait.step_length);
  EXPECT_EQ(w->world().planner.lookahead, PlannerSettings{}.lookahead);
  EXPECT_EQ(w->world().walk.fps, 60);
}

TEST(WorldReader, LookaheadAuto) {
  auto w = read_world_string(
      R"(<world><planner lookahead="auto"/><terrain><flat length="4"/></terrain></world>)", "auto.xml");
  ASSERT_TRUE(w.ok()) << w.error().message;
  EXPECT_EQ(w->world().planner.lookahead, 0);
}

// <motion gait="..."/>: human by default, paper when asked, written back only when not the default; any other
// name is refused (the schema's enumeration).
TEST(WorldReader, GaitReadWrittenAndChecked) {
  auto plain = read_world_string(R"(<world><terrain><flat length="4"/></terrain></world>)", "plain.xml");
  ASSERT_TRUE(plain.ok()) << plain.error().message;
  EXPECT_EQ(plain->world().walk.gait, Gait::human);
  EXPECT_EQ(write_world(plain->world()).find("gait"), std::string::npos);
  auto paper = read_world_string(
      R"(<world><motion gait="paper"/><terrain><flat length="4"/></terrain></world>)", "paper.xml");
  ASSERT_TRUE(paper.ok()) << paper.error().message;
  EXPECT_EQ(paper->world().walk.gait, Gait::paper);
  const std::string text = write_world(paper->world());
  EXPECT_NE(text.find("<motion gait=\"paper\"/>"), std::string::npos) << text;
  auto again = read_world_string(text, "again.xml");
  ASSERT_TRUE(again.ok()) << again.error().message;
  EXPECT_EQ(again->world().walk.gait, Gait::paper);
  auto bad = read_world_string(
      R"(<world><motion gait="robot"/><terrain><flat length="4"/></terrain></world>)", "bad.xml");
  EXPECT_FALSE(bad.ok());
}

TEST(WorldWriter, RoundTripsEveryField) {
  auto first = read_world_string(every_field, "every.xml");
  ASSERT_TRUE(first.ok()) << first.error().message;
  const std::string text = write_world(first->world());
  auto second = read_world_string(text, "written.xml");
  ASSERT_TRUE(second.ok()) << second.error().message << "\n" << text;
  EXPECT_EQ(write_world(second->world()), text);  // a fixed point
  const World &a = first->world(), &b = second->world();
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.body.geometry.thigh, b.body.geometry.thigh);
  EXPECT_NEAR(a.body.limits.hip.min, b.body.limits.hip.min, 1e-12);
  EXPECT_NEAR(a.body.limits.max_heel_rise, b.body.limits.max_heel_rise, 1e-12);
  EXPECT_NEAR(a.body.limits.max_joint_speed, b.body.limits.max_joint_speed, 1e-12);
  EXPECT_EQ(a.body.gait.edge_margin, b.body.gait.edge_margin);
  EXPECT_EQ(a.planner.search, b.planner.search);
  EXPECT_EQ(a.planner.node_budget, b.planner.node_budget);
  EXPECT_EQ(a.planner.reuse_feasibility, b.planner.reuse_feasibility);
  EXPECT_EQ(a.planner.weights.drop, b.planner.weights.drop);
  EXPECT_EQ(a.walk.fps, b.walk.fps);
  EXPECT_EQ(a.width, b.width);
  ASSERT_EQ(a.features.size(), b.features.size());
  for (std::size_t i = 0; i < a.features.size(); ++i) {
    EXPECT_EQ(a.features[i].kind(), b.features[i].kind());
    EXPECT_EQ(a.features[i], b.features[i]);
  }
  EXPECT_EQ(a.route.to, b.route.to);
  ASSERT_EQ(b.inputs.size(), 2u);
  EXPECT_EQ(*b.inputs[1].goal, 5);
  EXPECT_FALSE(b.inputs[1].speed.has_value());
}

TEST(WorldWriter, WritesOnlyWhatDiffersFromDefaults) {
  World world;
  world.name = "a <b> & \"c\"";
  world.features = {TerrainFeature::flat(3)};
  world.route = {0.3, 2.5};
  const std::string text = write_world(world);
  EXPECT_EQ(text.find("<body"), std::string::npos) << text;
  EXPECT_EQ(text.find("<planner"), std::string::npos) << text;
  auto back = read_world_string(text, "w.xml");
  ASSERT_TRUE(back.ok()) << back.error().message << "\n" << text;
  EXPECT_EQ(back->world().name, world.name);
}

// A ramp reads as its feature, lays one sloped segment, and is written back as it was read.
TEST(WorldReader, ARampReadsLaysOneSlopeAndIsWrittenBack) {
  auto w = read_world_string(
      R"(<world><terrain><flat length="2"/><ramp length="3" rise="-0.4"/><flat length="1"/></terrain></world>)",
      "ramp.xml");
  ASSERT_TRUE(w.ok()) << w.error().message;
  ASSERT_EQ(w->world().features.size(), 3u);
  EXPECT_EQ(w->world().features[1].kind(), TerrainFeature::Kind::ramp);
  EXPECT_EQ(w->world().features[1], TerrainFeature::ramp(3, -0.4));
  const std::optional<SupportLine> run = w->terrain().support_surface_at(3.5);
  ASSERT_TRUE(run);
  EXPECT_EQ(run->x0, 2.0);
  EXPECT_EQ(run->x1, 5.0);
  EXPECT_NEAR(run->z1, -0.4, 1e-12);
  const std::string text = write_world(w->world());
  EXPECT_NE(text.find("<ramp length=\"3\" rise=\"-0.4\"/>"), std::string::npos) << text;
  auto back = read_world_string(text, "ramp.xml");
  ASSERT_TRUE(back.ok()) << back.error().message << "\n" << text;
  EXPECT_EQ(back->world().features, w->world().features);
}

TEST(WorldReader, EveryShippedWorldReads) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(source_dir / "worlds")) {
    if (entry.path().extension() != ".xml") continue;
    ++count;
    auto w = read_world_file(entry.path().string());
    EXPECT_TRUE(w.ok()) << entry.path() << ": " << (w.ok() ? "" : w.error().message);
  }
  EXPECT_GE(count, 9);
}

struct BadWorld {
  const char* what;
  const char* text;
  int line;              // the line the first message must name
  const char* mentions;  // a word the message must contain (the field or element)
};

// Line 1 is "<world>", the body is on line 2, the terrain on 3, its first feature on 4.
const BadWorld bad_worlds[] = {
    {"not XML", "<world>\n<body thigh='0.4'>\n</world>\n", 3, "body"},
    {"unknown element", "<world>\n<terrain>\n<flat length='2'/>\n<slide length='1'/>\n</terrain>\n</world>",
     4, "slide"},
    {"unknown attribute",
     "<world>\n<body thigh='0.4' legs='3'/>\n<terrain><flat length='2'/></terrain>\n</world>", 2, "legs"},
    {"negative length", "<world>\n<terrain>\n<flat length='-2'/>\n</terrain>\n</world>", 3, "length"},
    {"NaN", "<world>\n<body thigh='NaN'/>\n<terrain><flat length='2'/></terrain>\n</world>", 2, "thigh"},
    {"missing rise",
     "<world>\n<terrain>\n<flat length='2'/>\n<stairs count='3' tread='0.3'/>\n</terrain>\n</world>", 4,
     "rise"},
    {"body rule", "<world>\n<body stepLength='1.9'/>\n<terrain><flat length='2'/></terrain>\n</world>", 2,
     "stepLength"},
    {"step length 0 (auto is the word)",
     "<world>\n<body stepLength='0'/>\n<terrain><flat length='2'/></terrain>\n</world>", 2, "stepLength"},
    {"angle rule", "<world>\n<body kneeMin='5'/>\n<terrain><flat length='2'/></terrain>\n</world>", 2,
     "kneeMin"},
    {"profile x decreases",
     "<world>\n<terrain>\n<flat length='2'/>\n<profile points='0 0  1 0  0.5 0.1'/>\n</terrain>\n</world>", 4,
     "profile"},
    {"route outside", "<world>\n<terrain><flat length='2'/></terrain>\n<route from='0.3' to='5'/>\n</world>",
     3, "to"},
    {"inputs out of order",
     "<world>\n<terrain><flat length='5'/></terrain>\n<input at='2'/>\n<input at='1'/>\n</world>", 4, "at"},
    {"bad input speed", "<world>\n<terrain><flat length='5'/></terrain>\n<input at='2' speed='9'/>\n</world>",
     3, "speed"},
    {"fps", "<world>\n<motion fps='5000'/>\n<terrain><flat length='2'/></terrain>\n</world>", 2, "fps"},
    {"doctype", "<?xml version='1.0'?>\n<!DOCTYPE world [ <!ENTITY a 'b'> ]>\n<world/>", 2, "DOCTYPE"},
    {"wrong order", "<world>\n<terrain><flat length='2'/></terrain>\n<body thigh='0.4'/>\n</world>", 3,
     "body"},
    {"no terrain", "<world>\n<body thigh='0.4'/>\n</world>", 1, "terrain"},
    {"ramp too steep",
     "<world>\n<terrain>\n<flat length='2'/>\n<ramp length='1' rise='1.2'/>\n</terrain>\n</world>", 4,
     "rise"},
    {"ramp without rise", "<world>\n<terrain>\n<flat length='2'/>\n<ramp length='1'/>\n</terrain>\n</world>",
     4, "rise"},
    {"ramp of no length",
     "<world>\n<terrain>\n<flat length='2'/>\n<ramp length='0' rise='0.1'/>\n</terrain>\n</world>", 4,
     "length"},
};

TEST(WorldReader, RefusesBadWorldsNamingLineAndField) {
  for (const BadWorld& bad : bad_worlds) expect_refused_on_line(bad.text, bad.line, bad.mentions, bad.what);
}

TEST(WorldReader, ReportsEveryProblemOnItsOwnLine) {
  auto w = read_world_string(
      "<world>\n<body thigh='x' shank='y'/>\n<terrain><flat length='z'/></terrain>\n</world>", "many.xml");
  ASSERT_FALSE(w.ok());
  const std::string& message = w.error().message;
  EXPECT_NE(message.find("many.xml:2:"), std::string::npos) << message;
  EXPECT_NE(message.find("many.xml:3:"), std::string::npos) << message;
  EXPECT_NE(message.find("shank"), std::string::npos) << message;
  EXPECT_NE(message.find("NaN and INF are not allowed"), std::string::npos) << message;
}

TEST(WorldReader, LoadsNothingFromOutside) {
  // An external entity pointing at a local file and at the network: refused before parsing.
  const std::string external =
      "<?xml version='1.0'?>\n<!DOCTYPE world SYSTEM 'http://127.0.0.1:9/world.dtd'>\n"
      "<world><terrain><flat length='2'/></terrain></world>";
  auto a = read_world_string(external, "ext.xml");
  ASSERT_FALSE(a.ok());
  EXPECT_NE(a.error().message.find("ext.xml:2:"), std::string::npos) << a.error().message;
  const std::string entity =
      "<?xml version='1.0'?>\n<!DOCTYPE world [<!ENTITY secret SYSTEM 'file:///etc/passwd'>]>\n"
      "<world name='&secret;'><terrain><flat length='2'/></terrain></world>";
  auto b = read_world_string(entity, "entity.xml");
  ASSERT_FALSE(b.ok());
  EXPECT_EQ(b.error().message.find("root:"), std::string::npos);
  // XInclude is never processed: the include element is just an unknown element.
  const std::string xinclude =
      "<world xmlns:xi='http://www.w3.org/2001/XInclude'>\n<xi:include href='/etc/passwd' parse='text'/>\n"
      "<terrain><flat length='2'/></terrain></world>";
  auto c = read_world_string(xinclude, "xi.xml");
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.error().message.find("xi.xml:2:"), std::string::npos) << c.error().message;
}

TEST(WorldReader, RefusesOversizedInput) {
  std::string text = "<world><terrain>";
  while (text.size() <= max_world_bytes)
    text += "<flat length='1'/><!-- padding padding padding padding -->\n";
  text += "</terrain></world>";
  auto w = read_world_string(text, "big.xml");
  ASSERT_FALSE(w.ok());
  EXPECT_NE(w.error().message.find("at most"), std::string::npos) << w.error().message;
}

TEST(WorldReader, MissingFileIsAnIoError) {
  auto w = read_world_file("/nonexistent/world.xml");
  ASSERT_FALSE(w.ok());
  EXPECT_EQ(w.error().kind, ErrorKind::io);
  EXPECT_NE(w.error().message.find("/nonexistent/world.xml"), std::string::npos);
}

TEST(WorldReader, OutOfRangeNumberIsNamed) {
  auto w = read_world_string("<world>\n<terrain><flat length='1e999'/></terrain>\n</world>", "huge.xml");
  ASSERT_FALSE(w.ok());
  EXPECT_NE(w.error().message.find("huge.xml:2:"), std::string::npos) << w.error().message;
  EXPECT_NE(w.error().message.find("length"), std::string::npos) << w.error().message;
}

TEST(LoadWorld, BuildsTheTerrain) {
  World world;
  world.name = "built";
  world.features = {TerrainFeature::flat(2), TerrainFeature::stairs(2, 0.1, 0.4), TerrainFeature::flat(2)};
  world.route = {0.3, 4.0};
  auto loaded = load_world(world);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  EXPECT_DOUBLE_EQ(loaded->terrain().end_x(), 4.8);
  EXPECT_EQ(loaded->world().features.size(), 3u);
  world.body.geometry.thigh = -1;
  auto refused = load_world(world);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("thigh"), std::string::npos);
  EXPECT_EQ(refused.error().message.rfind("built: body attribute 'thigh'", 0), 0u) << refused.error().message;
}

}  // namespace
// stepLength="auto" (the default): the step length follows the speed (body.hpp, preferred_step_length); a
// world without stepLength is auto, a written world leaves the default out and reads back the same, and a
// given length is written and read back as given.
TEST(WorldReader, StepLengthAutoFollowsTheSpeed) {
  for (const char* body : {R"(<body stepLength="auto" speed="1.5"/>)", R"(<body speed="1.5"/>)"}) {
    SCOPED_TRACE(body);
    auto w = read_world_string(
        std::string("<world>") + body + R"(<terrain><flat length="4"/></terrain></world>)", "auto.xml");
    ASSERT_TRUE(w.ok()) << w.error().message;
    EXPECT_EQ(w->world().body.gait.step_length, 0.0);
    EXPECT_GT(preferred_step_length(w->world().body), 0.65);
    const std::string written = write_world(w->world());
    EXPECT_EQ(written.find("stepLength"), std::string::npos) << written;
    auto again = read_world_string(written, "again.xml");
    ASSERT_TRUE(again.ok()) << again.error().message;
    EXPECT_EQ(again->world().body.gait.step_length, 0.0);
  }
  auto given = read_world_string(
      R"(<world><body stepLength="0.65"/><terrain><flat length="4"/></terrain></world>)", "given.xml");
  ASSERT_TRUE(given.ok()) << given.error().message;
  const std::string written = write_world(given->world());
  EXPECT_NE(written.find("stepLength=\"0.65\""), std::string::npos) << written;
}

}  // namespace stride
