// End to end: the built `stride` binary (STRIDE_BINARY) run on the shipped worlds, generated staircases, the
// trap and malformed worlds, in fresh temporary directories. Checks exit codes, messages, that no partial
// output is ever left, and the written files with the real programs (xmllint + the X3D schema, tovrmlx3d,
// convert).
#include <gtest/gtest.h>
#include <libxml/parser.h>
#include <libxml/tree.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>
#include <vector>

#include "../x3d/xml_support.hpp"
#include "cli_support.hpp"
#include "stride/plane_walk.hpp"
#include "stride/world/world.hpp"

namespace {

namespace fs = std::filesystem;
using stride::cli_testing::files_in;
using stride::cli_testing::have_program;
using stride::cli_testing::quote;
using stride::cli_testing::read_all;

const fs::path source_dir = STRIDE_SOURCE_DIR;
const fs::path shared_dir = STRIDE_SHARED_DIR;
const fs::path worlds_dir = source_dir / "worlds";
const fs::path bad_worlds_dir = source_dir / "tests/cli/bad_worlds";

// A fresh, empty directory for one test.
fs::path fresh_dir(const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string test = std::string(info->test_suite_name()) + "-" + info->name();
  for (char& c : test) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '-';
  }
  const fs::path dir =
      fs::temp_directory_path() / ("stride-cli-" + std::to_string(::getpid())) / (test + "-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

struct Outcome {
  int code = -1;
  std::string out, err;
};

// Runs `stride ARGS` (already quoted) with stdout and stderr captured in `dir`.
Outcome stride(const std::string& args, const fs::path& dir) {
  const fs::path out = dir / ".stdout", err = dir / ".stderr";
  const std::string command =
      quote(STRIDE_BINARY) + " " + args + " > " + quote(out.string()) + " 2> " + quote(err.string());
  const int status = std::system(command.c_str());
  Outcome run;
  run.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.out = read_all(out);
  run.err = read_all(err);
  fs::remove(out);
  fs::remove(err);
  return run;
}

// The last foothold's x in `stride plan --json` output.
double last_foothold_x(const std::string& json) {
  static const std::regex x_field("\"x\": (-?[0-9.eE+-]+)");
  double last = std::nan("");
  for (auto it = std::sregex_iterator(json.begin(), json.end(), x_field); it != std::sregex_iterator();
       ++it) {
    last = std::stod((*it)[1]);
  }
  return last;
}

double route_to(const fs::path& world) {
  auto w = stride::read_world_file(world.string());
  return w.ok() ? w->world().route.to : std::nan("");
}

// The planner's goal tolerance: the last foothold is at or beyond `to` (planner.hpp); allow one grid step
// short.
constexpr double goal_tolerance = 0.05;

// `stride plan --json EXTRA WORLD` exits 0 and its last foothold reaches the world's goal.
void expect_plan_reaches_goal(const fs::path& world, const std::string& extra, const fs::path& dir) {
  Outcome run = stride("plan --json " + extra + quote(world.string()), dir);
  ASSERT_EQ(run.code, 0) << extra << run.err;
  EXPECT_GE(last_foothold_x(run.out), route_to(world) - goal_tolerance) << run.out;
}

// xmllint with the X3D 3.3 schema: the same check the exporter's tests make. Returns false (and says why)
// when the schema or xmllint is missing, so the caller can skip only if no check at all could run.
bool check_x3d_schema(const fs::path& file) {
  const fs::path schema = shared_dir / "x3d-schema/x3d-3.3.xsd";
  if (!fs::exists(schema)) {
    std::cout << "note: no X3D schema at " << schema << " (../shared/x3d-schema): schema check not run\n";
    return false;
  }
  if (!have_program("xmllint")) {
    std::cout << "note: xmllint not installed (Debian package libxml2-utils): schema check not run\n";
    return false;
  }
  const fs::path log = file.string() + ".xmllint.txt";
  const std::string command = "xmllint --noout --nonet --schema " + quote(schema.string()) + " " +
                              quote(file.string()) + " > " + quote(log.string()) + " 2>&1";
  EXPECT_EQ(std::system(command.c_str()), 0) << read_all(log);
  fs::remove(log);
  return true;
}

// tovrmlx3d exits 0 even on errors: its stderr must have no Warning or Error. False when it is not installed.
bool check_tovrmlx3d(const fs::path& file) {
  if (!have_program("tovrmlx3d")) {
    std::cout << "note: tovrmlx3d not installed (Debian package view3dscene): check not run\n";
    return false;
  }
  const fs::path err = file.string() + ".tovrmlx3d.txt";
  const std::string command =
      "tovrmlx3d " + quote(file.string()) + " --encoding=xml > /dev/null 2> " + quote(err.string());
  EXPECT_EQ(std::system(command.c_str()), 0);
  const std::string messages = read_all(err);
  EXPECT_EQ(messages.find("Warning"), std::string::npos) << file << ":\n" << messages;
  EXPECT_EQ(messages.find("Error"), std::string::npos) << file << ":\n" << messages;
  fs::remove(err);
  return true;
}

// ---------------------------------------------------------------------------------------------------------------
// Usage, help, version.

TEST(Usage, HelpAndVersion) {
  const fs::path dir = fresh_dir("help");
  Outcome help = stride("--help", dir);
  EXPECT_EQ(help.code, 0);
  for (const char* word : {"walk", "plan", "stairs", "plot", "Exit codes"}) {
    EXPECT_NE(help.out.find(word), std::string::npos) << word << "\n" << help.out;
  }
  for (const char* command : {"walk", "plan", "stairs", "plot"}) {
    Outcome sub = stride(std::string(command) + " --help", dir);
    EXPECT_EQ(sub.code, 0) << command;
    EXPECT_NE(sub.out.find("Example"), std::string::npos) << command << "\n" << sub.out;
  }
  Outcome walk_help = stride("walk --help", dir);
  for (const char* option :
       {"--fps", "--lookahead", "--search", "--speed", "--x3d", "--no-reduce", "--markers"}) {
    EXPECT_NE(walk_help.out.find(option), std::string::npos) << option;
  }
  Outcome stairs_help = stride("stairs --help", dir);
  for (const char* option :
       {"--count", "--rise", "--tread", "--landing", "--width", "--up", "--down", "--up-down", "--flights"}) {
    EXPECT_NE(stairs_help.out.find(option), std::string::npos) << option;
  }
  // Every command's help lists the exit codes and says what an option left out means.
  for (const char* command : {"walk", "plan", "stairs", "plot"}) {
    Outcome sub = stride(std::string(command) + " --help", dir);
    EXPECT_NE(sub.out.find("Exit codes: 0 done; 2 bad usage"), std::string::npos) << command << "\n"
                                                                                  << sub.out;
    EXPECT_NE(sub.out.find("default"), std::string::npos) << command << "\n" << sub.out;
  }
  EXPECT_NE(walk_help.out.find("else 60)"), std::string::npos) << "the default fps\n" << walk_help.out;
  Outcome version = stride("--version", dir);
  EXPECT_EQ(version.code, 0);
  EXPECT_EQ(version.out.rfind("stride ", 0), 0u) << version.out;
}

TEST(Usage, BadUsageExitsTwo) {
  const fs::path dir = fresh_dir("usage");
  const std::string world = quote((worlds_dir / "flat.xml").string());
  const std::string out = quote((dir / "out.x3d").string());
  for (const std::string& args :
       {std::string(""), std::string("fly"), "walk " + world,
        "walk " + world + " -o " + out + " --lookahead 7",
        "walk " + world + " -o " + out + " --search greedy", "walk " + world + " -o " + out + " --fps 0",
        "walk " + world + " -o " + out + " --x3d 3.0",
        "walk " + world + " -o " + quote((dir / "out.obj").string()), "plan " + world + " --bogus",
        "stairs -o " + out + " --up --down", "stairs -o " + out + " --rise 2"}) {
    Outcome run = stride(args, dir);
    EXPECT_EQ(run.code, 2) << "stride " << args << "\n" << run.err;
    EXPECT_FALSE(run.err.empty()) << "stride " << args;
  }
  EXPECT_TRUE(files_in(dir).empty());
}

TEST(Usage, UnknownSubcommandIsNamedWithTheValidOnes) {
  const fs::path dir = fresh_dir("unknown");
  Outcome run = stride("fly", dir);
  EXPECT_EQ(run.code, 2);
  EXPECT_NE(run.err.find("unknown subcommand 'fly'"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("walk, plan, stairs, plot"), std::string::npos) << run.err;
  EXPECT_TRUE(run.out.empty()) << run.out;
  // No subcommand at all: says one is needed and lists them too.
  Outcome none = stride("", dir);
  EXPECT_EQ(none.code, 2);
  EXPECT_NE(none.err.find("subcommand"), std::string::npos) << none.err;
  EXPECT_NE(none.err.find("walk, plan, stairs, plot"), std::string::npos) << none.err;
  // A known subcommand's usage error names the subcommand's help.
  Outcome missing = stride("plan", dir);
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("stride plan --help"), std::string::npos) << missing.err;
  EXPECT_TRUE(files_in(dir).empty());
}

TEST(Usage, PlotRefusesANameThatIsNotSvg) {
  const fs::path dir = fresh_dir("plot-png");
  const std::string world = quote((worlds_dir / "flat.xml").string());
  Outcome run = stride("plot " + world + " -o " + quote((dir / "p.png").string()), dir);
  EXPECT_EQ(run.code, 2);
  EXPECT_NE(run.err.find("plot writes SVG; use a .svg name"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("p.png"), std::string::npos) << run.err;
  EXPECT_TRUE(files_in(dir).empty());
  // The extension's letter case does not matter.
  Outcome upper = stride("plot " + world + " -o " + quote((dir / "P.SVG").string()), dir);
  EXPECT_EQ(upper.code, 0) << upper.err;
  EXPECT_EQ(files_in(dir), std::vector<std::string>{"P.SVG"});
}

TEST(Usage, MissingWorldFileIsAnIoError) {
  const fs::path dir = fresh_dir("missing");
  Outcome run =
      stride("walk " + quote((dir / "nope.xml").string()) + " -o " + quote((dir / "o.x3d").string()), dir);
  EXPECT_EQ(run.code, 1) << run.err;
  EXPECT_NE(run.err.find("nope.xml"), std::string::npos) << run.err;
}

TEST(Usage, UnwritableOutputIsAnIoErrorAndLeavesNothing) {
  const fs::path dir = fresh_dir("unwritable");
  Outcome run = stride("walk " + quote((worlds_dir / "flat.xml").string()) + " -o " +
                           quote((dir / "no-such-dir" / "o.x3d").string()),
                       dir);
  EXPECT_EQ(run.code, 1) << run.err;
  EXPECT_TRUE(files_in(dir).empty());
}

// ---------------------------------------------------------------------------------------------------------------
// Every shipped world walks to its goal; its scenes pass the exporter's checks.

class ShippedWorld : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedWorld, WalksToItsGoal) {
  const fs::path world = worlds_dir / (GetParam() + ".xml");
  const fs::path dir = fresh_dir("plan");
  expect_plan_reaches_goal(world, "", dir);
  Outcome table = stride("plan " + quote(world.string()), dir);
  ASSERT_EQ(table.code, 0) << table.err;
  EXPECT_NE(table.out.find("foot"), std::string::npos);
}

TEST_P(ShippedWorld, WritesValidX3dAndVrml) {
  const fs::path world = worlds_dir / (GetParam() + ".xml");
  const fs::path dir = fresh_dir("scenes");
  const fs::path x3d = dir / (GetParam() + ".x3d"), wrl = dir / (GetParam() + ".wrl");
  Outcome a = stride("walk " + quote(world.string()) + " -o " + quote(x3d.string()), dir);
  ASSERT_EQ(a.code, 0) << a.err;
  EXPECT_NE(a.out.find("steps"), std::string::npos) << a.out;
  EXPECT_NE(a.out.find("planned in"), std::string::npos) << a.out;
  Outcome b = stride("walk " + quote(world.string()) + " -o " + quote(wrl.string()) + " --markers", dir);
  ASSERT_EQ(b.code, 0) << b.err;
  EXPECT_EQ(files_in(dir), (std::vector<std::string>{wrl.filename().string(), x3d.filename().string()}));
  const bool schema = check_x3d_schema(x3d);
  const bool x3d_read = check_tovrmlx3d(x3d);
  const bool wrl_read = check_tovrmlx3d(wrl);
  if (!schema && !x3d_read && !wrl_read) GTEST_SKIP() << "neither the X3D schema nor tovrmlx3d is available";
}

INSTANTIATE_TEST_SUITE_P(Worlds, ShippedWorld,
                         ::testing::Values("default", "flat", "stairs-up", "stairs-down", "staircase", "trap",
                                           "obstacles", "gaps", "mixed", "corner", "l-staircase",
                                           "u-staircase"),
                         [](const auto& param_info) {
                           std::string name = param_info.param;
                           for (char& c : name) {
                             if (c == '-') c = '_';
                           }
                           return name;
                         });

// All footholds' x in `stride plan --json` output, in order.
std::vector<double> foothold_xs(const std::string& json) {
  static const std::regex x_field("\"x\": (-?[0-9.eE+-]+)");
  std::vector<double> xs;
  for (auto it = std::sregex_iterator(json.begin(), json.end(), x_field); it != std::sregex_iterator(); ++it)
    xs.push_back(std::stod((*it)[1]));
  return xs;
}

// `stride plan` on the shipped path worlds, both searches: every step with a part on an arc of the path is at
// most r max_turn_per_step / 2 long (issue 14's turning limit: a foot's heading turns at most 40 degrees from
// one foothold to its next). Without the limits the optimal search steps 0.72 m on corner.xml's arc of radius
// 2 m and 0.74 m on the staircases' (longest allowed 0.698 m); the paper search keeps within them anyway.
TEST(Plan, PathWorldsKeepTheirStepsOnArcsWithinTheTurningLimit) {
  const fs::path dir = fresh_dir("turning");
  for (const std::string name : {"corner", "l-staircase", "u-staircase"}) {
    const fs::path world = worlds_dir / (name + ".xml");
    auto loaded = stride::read_world_file(world.string());
    ASSERT_TRUE(loaded.ok()) << name;
    ASSERT_TRUE(loaded->path_terrain()) << name;
    const stride::GroundPath& path = loaded->path_terrain()->path();
    for (const std::string search : {"paper", "optimal"}) {
      SCOPED_TRACE(name + " " + search);
      Outcome run = stride("plan --json --search " + search + " " + quote(world.string()), dir);
      ASSERT_EQ(run.code, 0) << run.err;
      const std::vector<double> xs = foothold_xs(run.out);
      ASSERT_GE(xs.size(), 6u);
      int on_arcs = 0;
      for (std::size_t i = 1; i < xs.size(); ++i) {
        for (const stride::PathPiece& piece : path.pieces()) {
          if (piece.curvature == 0 || xs[i] <= piece.s0 || xs[i - 1] >= piece.s0 + piece.length) continue;
          ++on_arcs;
          EXPECT_LE(xs[i] - xs[i - 1], stride::max_turn_per_step / 2 / std::abs(piece.curvature) + 1e-9)
              << "the step from " << xs[i - 1] << " to " << xs[i] << " m on an arc of radius "
              << 1 / std::abs(piece.curvature) << " m";
        }
      }
      EXPECT_GE(on_arcs, 2) << "steps on the arcs";
    }
  }
}

TEST(Walk, OverridesAndFormats) {
  const fs::path world = worlds_dir / "flat.xml";
  const fs::path dir = fresh_dir("formats");
  for (const std::string& args :
       {std::string("-o ") + quote((dir / "a.x3d").string()) + " --x3d 4.0 --no-reduce --fps 50",
        std::string("-o ") + quote((dir / "b.html").string()) + " --speed 1.0 --lookahead 2",
        std::string("-o ") + quote((dir / "c.xite.html").string()) + " --search optimal",
        std::string("-o ") + quote((dir / "d.out").string()) + " --format vrml"}) {
    Outcome run = stride("walk " + quote(world.string()) + " " + args, dir);
    EXPECT_EQ(run.code, 0) << args << "\n" << run.err;
  }
  EXPECT_EQ(files_in(dir), (std::vector<std::string>{"a.x3d", "b.html", "c.xite.html", "d.out"}));
  EXPECT_NE(read_all(dir / "a.x3d").find("version=\"4.0\""), std::string::npos);
  EXPECT_EQ(read_all(dir / "d.out").rfind("#VRML V2.0", 0), 0u);
  // A slower walk takes longer.
  Outcome fast = stride("plan --json --speed 1.4 " + quote(world.string()), dir);
  Outcome slow = stride("plan --json --speed 0.8 " + quote(world.string()), dir);
  ASSERT_EQ(fast.code, 0);
  ASSERT_EQ(slow.code, 0);
  auto duration = [](const std::string& json) {
    std::smatch m;
    return std::regex_search(json, m, std::regex("\"duration\": ([0-9.]+)")) ? std::stod(m[1]) : 0.0;
  };
  EXPECT_GT(duration(slow.out), duration(fast.out) + 0.5);
}

// --figure: by default the formats that skin get a skin and the others the rigid segments; each choice the
// format can show is written; a skin asked of VRML97 or the X3DOM page is bad usage and writes nothing.
TEST(Walk, FigureIsTheBestTheFormatShowsAndTheOneAsked) {
  const fs::path world = worlds_dir / "flat.xml";
  const fs::path dir = fresh_dir("figure");
  const auto has_skin = [&](const std::string& name) {
    return read_all(dir / name).find("containerField=\"skinCoord\"") != std::string::npos;
  };
  const auto walk = [&](const std::string& name, const std::string& figure) {
    return stride("walk " + quote(world.string()) + " -o " + quote((dir / name).string()) +
                      (figure.empty() ? "" : " --figure " + figure),
                  dir);
  };
  for (const std::string name : {"a.x3d", "b.xite.html", "c.wrl", "d.html"}) {
    ASSERT_EQ(walk(name, "").code, 0) << name;
  }
  EXPECT_TRUE(has_skin("a.x3d"));
  EXPECT_TRUE(has_skin("b.xite.html"));
  EXPECT_FALSE(has_skin("c.wrl"));
  EXPECT_FALSE(has_skin("d.html"));
  EXPECT_NE(read_all(dir / "c.wrl").find("IndexedFaceSet"), std::string::npos) << "the segments' meshes";
  ASSERT_EQ(walk("e.x3d", "segments").code, 0);
  EXPECT_FALSE(has_skin("e.x3d"));
  ASSERT_EQ(walk("f.x3d", "skeleton").code, 0);
  EXPECT_EQ(read_all(dir / "f.x3d").find("IndexedFaceSet"), std::string::npos) << "bones are cylinders";
  for (const std::string name : {"g.wrl", "h.html"}) {
    const Outcome refused = walk(name, "skin");
    EXPECT_EQ(refused.code, 2) << name;
    EXPECT_NE(refused.err.find("cannot skin"), std::string::npos) << refused.err;
    EXPECT_FALSE(fs::exists(dir / name));
  }
  EXPECT_EQ(walk("i.x3d", "skinned").code, 2);
}

// --web-runtime: embed writes one page holding its player; local writes the player's folder beside the page;
// with no npm packages where --web-dir says, local and embed fail with exit 4 naming the missing file and the
// setup script, and write nothing. (Playing the pages offline: tests/x3d/browser_test.cpp.)
TEST(Walk, WebRuntimeFindsThePlayerOrSaysWhereItLooked) {
  const fs::path world = worlds_dir / "flat.xml";
  const fs::path dir = fresh_dir("web_runtime");
  const fs::path nowhere = dir / "no-players";
  for (const char* mode : {"local", "embed"}) {
    Outcome run = stride("walk " + quote(world.string()) + " -o " + quote((dir / "p.xite.html").string()) +
                             " --web-runtime " + mode + " --web-dir " + quote(nowhere.string()),
                         dir);
    EXPECT_EQ(run.code, 4) << mode << "\n" << run.err;
    EXPECT_NE(run.err.find("x_ite/package.json"), std::string::npos) << run.err;
    EXPECT_NE(run.err.find("tools/setup-web.sh"), std::string::npos) << run.err;
  }
  EXPECT_EQ(files_in(dir), std::vector<std::string>{});
  Outcome bad = stride("walk " + quote(world.string()) + " -o " + quote((dir / "p.html").string()) +
                           " --web-runtime somewhere",
                       dir);
  EXPECT_EQ(bad.code, 2) << bad.err;
  // cdn needs no packages.
  Outcome cdn = stride("walk " + quote(world.string()) + " -o " + quote((dir / "cdn.html").string()) +
                           " --web-runtime cdn --web-dir " + quote(nowhere.string()),
                       dir);
  EXPECT_EQ(cdn.code, 0) << cdn.err;
  EXPECT_NE(read_all(dir / "cdn.html").find("integrity=\"sha384-"), std::string::npos);

  const char* web = std::getenv("STRIDE_WEB_DIR");
  const fs::path players = web ? fs::path(web) : source_dir / "build" / "web";
  if (!fs::exists(players / "node_modules" / "x_ite" / "package.json") ||
      !fs::exists(players / "node_modules" / "x3dom" / "package.json")) {
    GTEST_SKIP() << "no npm players in " << players.string() << ": run tools/setup-web.sh";
  }
  fs::create_directories(dir / "embed");
  fs::create_directories(dir / "local");
  for (const char* page : {"e.html", "e.xite.html"}) {
    Outcome run = stride("walk " + quote(world.string()) + " -o " + quote((dir / "embed" / page).string()) +
                             " --web-runtime embed --web-dir " + quote(players.string()),
                         dir);
    EXPECT_EQ(run.code, 0) << run.err;
    EXPECT_EQ(run.err.find("stride:"), std::string::npos) << run.err;
    Outcome local = stride("walk " + quote(world.string()) + " -o " + quote((dir / "local" / page).string()) +
                               " --web-runtime local --web-dir " + quote(players.string()),
                           dir);
    EXPECT_EQ(local.code, 0) << local.err;
  }
  EXPECT_EQ(files_in(dir / "embed"), (std::vector<std::string>{"e.html", "e.xite.html"}));
  EXPECT_NE(read_all(dir / "embed" / "e.xite.html").find("<script type=\"importmap\">"), std::string::npos);
  EXPECT_EQ(read_all(dir / "embed" / "e.xite.html").find("src=\"https://"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir / "local" / "x_ite" / "x_ite.min.js"));
  EXPECT_TRUE(fs::exists(dir / "local" / "x_ite" / "assets" / "components" / "HAnimComponent.min.js"));
  EXPECT_TRUE(fs::exists(dir / "local" / "x3dom" / "x3dom.js"));
  EXPECT_NE(read_all(dir / "local" / "e.html").find("src=\"x3dom/x3dom.js\""), std::string::npos);
}

// The world file's terrain width is the width of the scene's terrain boxes (the ground stays wider); stairs
// --width does the same for the scene it writes.
TEST(Walk, TerrainWidthFromTheWorldFile) {
  const fs::path dir = fresh_dir("width");
  const fs::path world = dir / "wide.xml";
  {
    std::ofstream(world)
        << "<world name=\"wide\">\n  <terrain width=\"2.5\">\n    <flat length=\"1.5\"/>\n"
           "    <stairs count=\"3\" rise=\"0.15\" tread=\"0.32\"/>\n    <flat length=\"1.5\"/>\n"
           "  </terrain>\n</world>\n";
  }
  const fs::path x3d = dir / "wide.x3d", stairs = dir / "stairs.x3d";
  Outcome run = stride("walk " + quote(world.string()) + " -o " + quote(x3d.string()), dir);
  ASSERT_EQ(run.code, 0) << run.err;
  Outcome made = stride("stairs --count 3 --width 2.5 -o " + quote(stairs.string()), dir);
  ASSERT_EQ(made.code, 0) << made.err;
  for (const fs::path& scene : {x3d, stairs}) {
    const std::vector<double> widths = stride::x3d::testing::terrain_box_widths(read_all(scene));
    ASSERT_GE(widths.size(), 3u) << scene;
    for (std::size_t i = 0; i + 1 < widths.size(); ++i)
      EXPECT_DOUBLE_EQ(widths[i], 2.5) << scene << " box " << i;
    EXPECT_GT(widths.back(), 2.5) << scene << ": the ground";
  }
}

TEST(Walk, AutomaticLookaheadWalksFlatGround) {
  const fs::path world = worlds_dir / "flat.xml";
  expect_plan_reaches_goal(world, "--lookahead auto ", fresh_dir("auto"));
}

// ---------------------------------------------------------------------------------------------------------------
// The trap (paper Fig. 18/19): without look-ahead the walk is stuck on the ledge; with three steps it goes
// on.

TEST(Trap, FailsWithoutLookaheadNamingTheLedge) {
  const fs::path world = worlds_dir / "trap.xml";
  const fs::path dir = fresh_dir("trap1");
  const fs::path out = dir / "trap.x3d";
  Outcome run = stride("walk " + quote(world.string()) + " --lookahead 1 -o " + quote(out.string()), dir);
  EXPECT_EQ(run.code, 3) << run.err;
  EXPECT_FALSE(fs::exists(out));
  // The ledge is x 2.0 to 2.36 (worlds/trap.xml): the message names an x on it.
  std::smatch m;
  ASSERT_TRUE(std::regex_search(run.err, m, std::regex("x = (-?[0-9.]+)"))) << run.err;
  const double x = std::stod(m[1]);
  EXPECT_GE(x, 2.0) << run.err;
  EXPECT_LE(x, 2.36) << run.err;
  EXPECT_TRUE(files_in(dir).empty());
}

TEST(Trap, SucceedsWithLookaheadThree) {
  const fs::path world = worlds_dir / "trap.xml";
  const fs::path dir = fresh_dir("trap3");
  expect_plan_reaches_goal(world, "--lookahead 3 ", dir);
  Outcome walk =
      stride("walk " + quote(world.string()) + " --lookahead 3 -o " + quote((dir / "t.x3d").string()), dir);
  EXPECT_EQ(walk.code, 0) << walk.err;
}

TEST(Trap, FailedWalkLeavesAnExistingOutputUntouched) {
  const fs::path dir = fresh_dir("untouched");
  const fs::path out = dir / "keep.x3d";
  { std::ofstream(out) << "precious"; }
  Outcome run = stride(
      "walk " + quote((worlds_dir / "trap.xml").string()) + " --lookahead 1 -o " + quote(out.string()), dir);
  EXPECT_EQ(run.code, 3);
  EXPECT_TRUE(read_all(out) == "precious") << "the existing output was changed";
  EXPECT_EQ(files_in(dir), std::vector<std::string>{"keep.x3d"});
}

// ---------------------------------------------------------------------------------------------------------------
// Malformed worlds: exit 2, a message naming the file and line (and what is wrong), and no output.

struct BadWorld {
  const char* file;
  int line;              // the line the message names
  const char* mentions;  // and a word it contains
};

const BadWorld bad_worlds[] = {
    {"01-not-well-formed.xml", 4, "terain"},
    {"02-unclosed-attribute.xml", 4, "attribute"},  // libxml2 notices the open quote where the next '<' is
    {"03-unknown-element.xml", 4, "slide"},
    {"04-unknown-attribute.xml", 3, "colour"},
    {"05-negative-length.xml", 4, "length"},
    {"06-nan.xml", 4, "NaN"},
    {"07-infinity.xml", 4, "tread"},
    {"08-missing-rise.xml", 4, "rise"},
    {"09-missing-length.xml", 4, "length"},
    {"10-zero-count.xml", 4, "count"},
    {"11-not-a-number.xml", 2, "thigh"},
    {"12-step-too-long.xml", 2, "stepLength"},
    {"13-knee-range.xml", 3, "kneeMax"},
    {"14-profile-x-decreases.xml", 4, "profile"},
    {"15-profile-odd-count.xml", 4, "points"},
    {"16-route-outside.xml", 5, "to"},
    {"17-route-backwards.xml", 5, "from"},
    {"18-lookahead.xml", 2, "lookahead"},
    {"19-search.xml", 2, "greedy"},
    {"20-entity-expansion.xml", 2, "ENTITY"},
    {"21-inputs-out-of-order.xml", 6, "time order"},
    {"22-wrong-root.xml", 1, "scene"},
    {"23-empty-terrain.xml", 3, "terrain"},
    {"24-zero-fps.xml", 2, "fps"},
    {"25-start-over-gap.xml", 7, "from"},
    {"26-input-speed.xml", 6, "speed"},
    {"27-external-entity.xml", 2, "DOCTYPE"},
    {"28-body-after-terrain.xml", 5, "body"},
    {"29-path-one-point.xml", 5, "at least two points"},
    {"30-path-corner-on-stairs.xml", 4, "put a level landing there"},
    {"31-path-corner-too-tight.xml", 6, "cornerRadius"},
};

void PrintTo(const BadWorld& bad, std::ostream* os) { *os << bad.file; }

class MalformedWorld : public ::testing::TestWithParam<BadWorld> {};

TEST_P(MalformedWorld, ExitsTwoNamingTheLineAndWritesNothing) {
  const BadWorld& bad = GetParam();
  const fs::path world = bad_worlds_dir / bad.file;
  ASSERT_TRUE(fs::exists(world)) << world;
  const fs::path dir = fresh_dir("bad");
  for (const char* command : {"walk", "plot"}) {
    const fs::path out = dir / (std::string(command) == "walk" ? "out.x3d" : "out.svg");
    Outcome run =
        stride(std::string(command) + " " + quote(world.string()) + " -o " + quote(out.string()), dir);
    EXPECT_EQ(run.code, 2) << run.err;
    const std::string where = world.string() + ":" + std::to_string(bad.line) + ":";
    EXPECT_NE(run.err.find(where), std::string::npos) << "expected " << where << " in:\n" << run.err;
    EXPECT_NE(run.err.find(bad.mentions), std::string::npos) << "expected '" << bad.mentions << "' in:\n"
                                                             << run.err;
    EXPECT_TRUE(files_in(dir).empty());
  }
}

INSTANTIATE_TEST_SUITE_P(Files, MalformedWorld, ::testing::ValuesIn(bad_worlds), [](const auto& param_info) {
  std::string name = param_info.param.file;
  name = name.substr(0, name.find('.'));
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
});

TEST(MalformedWorld, EveryFileIsListed) {
  std::size_t count = 0;
  for (const auto& entry : fs::directory_iterator(bad_worlds_dir))
    count += entry.path().extension() == ".xml";
  EXPECT_EQ(count, std::size(bad_worlds));
  EXPECT_GE(count, 20u);
}

// ---------------------------------------------------------------------------------------------------------------
// stride stairs: generated staircases walk to the goal over a grid of rises and treads, up, down and up-down.

struct StairsCase {
  const char* mode;
  double rise, tread;
};

std::vector<StairsCase> stairs_grid() {
  std::vector<StairsCase> cases;
  for (const char* mode : {"--up", "--down", "--up-down"}) {
    for (double rise : {0.10, 0.15, 0.20}) {
      for (double tread : {0.26, 0.30, 0.35}) cases.push_back({mode, rise, tread});
    }
  }
  return cases;
}

void PrintTo(const StairsCase& c, std::ostream* os) {
  *os << "stairs " << c.mode << " --rise " << c.rise << " --tread " << c.tread;
}

class GeneratedStairs : public ::testing::TestWithParam<StairsCase> {};

TEST_P(GeneratedStairs, WalkToTheGoal) {
  const StairsCase& c = GetParam();
  const fs::path dir = fresh_dir("stairs");
  const fs::path world = dir / "stairs.xml";
  char args[200];
  std::snprintf(args, sizeof args, "stairs %s --count 5 --rise %.2f --tread %.2f -o ", c.mode, c.rise,
                c.tread);
  Outcome make = stride(args + quote(world.string()), dir);
  ASSERT_EQ(make.code, 0) << make.err;
  Outcome plan = stride("plan --json " + quote(world.string()), dir);
  ASSERT_EQ(plan.code, 0) << args << "\n" << plan.err;
  EXPECT_GE(last_foothold_x(plan.out), route_to(world) - goal_tolerance) << plan.out;
}

INSTANTIATE_TEST_SUITE_P(Grid, GeneratedStairs, ::testing::ValuesIn(stairs_grid()),
                         [](const auto& param_info) {
                           char name[64];
                           std::snprintf(name, sizeof name, "%s_rise%03d_tread%03d",
                                         param_info.param.mode + 2,
                                         static_cast<int>(std::lround(param_info.param.rise * 100)),
                                         static_cast<int>(std::lround(param_info.param.tread * 100)));
                           std::string text = name;
                           for (char& c : text) {
                             if (c == '-') c = '_';
                           }
                           return text;
                         });

TEST(Stairs, WritesAWorldTheReaderAccepts) {
  const fs::path dir = fresh_dir("world");
  const fs::path world = dir / "s.xml";
  Outcome run = stride(
      "stairs --up-down --flights 2 --count 4 --rise 0.17 --tread 0.3 --landing 1.5 --width 2 "
      "--lookahead 4 --name 'two flights' -o " +
          quote(world.string()),
      dir);
  ASSERT_EQ(run.code, 0) << run.err;
  auto w = stride::read_world_file(world.string());
  ASSERT_TRUE(w.ok()) << w.error().message;
  EXPECT_EQ(w->world().name, "two flights");
  EXPECT_EQ(w->world().planner.lookahead, 4);
  EXPECT_DOUBLE_EQ(w->world().width, 2);
  int flights = 0;
  for (const auto& f : w->world().features) flights += f.kind() == stride::TerrainFeature::Kind::stairs;
  EXPECT_EQ(flights, 4);
  // Up 2 x 4 x 0.17 and down again.
  EXPECT_NEAR(w->terrain().height_at(w->terrain().end_x()), 0.0, 1e-9);
  if (have_program("xmllint")) {
    const std::string command = "xmllint --noout --nonet --schema " +
                                quote((worlds_dir / "world.xsd").string()) + " " + quote(world.string()) +
                                " 2>/dev/null";
    EXPECT_EQ(std::system(command.c_str()), 0)
        << "the generated world does not validate against worlds/world.xsd";
  }
}

// --turn 90 and 180: a world with a path whose corners the walk can follow, turning by that much in all, laid
// on level landings (the reader checks both), walked to the path's last point; other turns are refused.
TEST(Stairs, TurnMakesLAndUShapedStaircasesThatWalkToThePathsEnd) {
  const fs::path dir = fresh_dir("turn");
  for (const int turn : {90, 180}) {
    SCOPED_TRACE(turn);
    const fs::path world = dir / ("turn" + std::to_string(turn) + ".xml");
    Outcome run =
        stride("stairs --turn " + std::to_string(turn) + " --count 5 -o " + quote(world.string()), dir);
    ASSERT_EQ(run.code, 0) << run.err;
    auto w = stride::read_world_file(world.string());
    ASSERT_TRUE(w.ok()) << w.error().message;
    ASSERT_TRUE(w->path_terrain().has_value());
    const stride::GroundPath& path = w->path_terrain()->path();
    const double heading_change = path.at(path.length()).heading - path.at(0).heading;
    EXPECT_NEAR(std::remainder(heading_change - turn * std::acos(-1.0) / 180, 2 * std::acos(-1.0)), 0.0,
                1e-9);
    int flights = 0;
    for (const auto& f : w->world().features) flights += f.kind() == stride::TerrainFeature::Kind::stairs;
    EXPECT_EQ(flights, 2);
    EXPECT_NEAR(w->world().route.to, path.length(), 0.001);
    Outcome plan = stride("plan --json " + quote(world.string()), dir);
    ASSERT_EQ(plan.code, 0) << plan.err;
    EXPECT_GE(last_foothold_x(plan.out), route_to(world) - goal_tolerance) << plan.out;
  }
  for (const std::string bad : {"--turn 45", "--turn 90 --flights 1"}) {
    Outcome run = stride("stairs " + bad + " -o " + quote((dir / "bad.xml").string()), dir);
    EXPECT_EQ(run.code, 2) << bad << ": " << run.err;
    EXPECT_NE(run.err.find("turn"), std::string::npos) << bad << ": " << run.err;
    EXPECT_FALSE(fs::exists(dir / "bad.xml")) << bad;
  }
}

TEST(Stairs, WritesASceneStraightAway) {
  const fs::path dir = fresh_dir("scene");
  Outcome run = stride("stairs --up --count 4 -o " + quote((dir / "s.wrl").string()), dir);
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_EQ(files_in(dir), std::vector<std::string>{"s.wrl"});
  if (!check_tovrmlx3d(dir / "s.wrl")) GTEST_SKIP() << "tovrmlx3d not installed (Debian package view3dscene)";
}

// ---------------------------------------------------------------------------------------------------------------
// stride plot: well-formed SVG with the terrain, the feet and the pelvis path; renders to PNG.

TEST(Plot, WritesWellFormedSvgWithTerrainFeetAndPelvisPath) {
  const fs::path dir = fresh_dir("plot");
  const fs::path svg = dir / "staircase.svg";
  Outcome run =
      stride("plot " + quote((worlds_dir / "stairs-up.xml").string()) + " -o " + quote(svg.string()), dir);
  ASSERT_EQ(run.code, 0) << run.err;
  xmlDoc* doc =
      xmlReadFile(svg.string().c_str(), nullptr, XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING);
  ASSERT_NE(doc, nullptr) << "not well-formed XML";
  const xmlNode* root = xmlDocGetRootElement(doc);
  EXPECT_STREQ(reinterpret_cast<const char*>(root->name), "svg");
  xmlFreeDoc(doc);
  const std::string text = read_all(svg);
  EXPECT_NE(text.find("id=\"terrain\""), std::string::npos);
  EXPECT_NE(text.find("id=\"footsteps\""), std::string::npos);
  EXPECT_NE(text.find("id=\"pelvis-path\""), std::string::npos);
  EXPECT_NE(text.find("id=\"figures\""), std::string::npos);
  // One sole per footstep in the plan.
  Outcome plan = stride("plan --json " + quote((worlds_dir / "stairs-up.xml").string()), dir);
  std::size_t feet = 0, pos = 0;
  while ((pos = text.find("class=\"foot ", pos)) != std::string::npos) ++feet, ++pos;
  std::size_t holds = 0;
  pos = 0;
  while ((pos = plan.out.find("\"foot\":", pos)) != std::string::npos) ++holds, ++pos;
  EXPECT_EQ(feet, holds);
  // Renders: ImageMagick when it has an SVG reader, else headless Chromium.
  const fs::path png = dir / "staircase.png";
  const std::string convert =
      "convert " + quote(svg.string()) + " " + quote(png.string()) + " >/dev/null 2>&1";
  const std::string chromium =
      "timeout 120 chromium --headless --no-sandbox --disable-gpu --hide-scrollbars "
      "--window-size=1200,500 --screenshot=" +
      quote(png.string()) + " " + quote("file://" + svg.string()) + " >/dev/null 2>&1";
  if (!(have_program("convert") && std::system(convert.c_str()) == 0 && fs::exists(png)) &&
      !(have_program("chromium") && std::system(chromium.c_str()) == 0 && fs::exists(png))) {
    GTEST_SKIP() << "neither ImageMagick (with an SVG reader) nor headless chromium could render the SVG";
  }
  EXPECT_GT(fs::file_size(png), 10000u);
}

}  // namespace

namespace {
// Removes this process's temporary directories at the end.
class CleanTemporaryDirectories : public ::testing::Environment {
 public:
  void TearDown() override {
    std::error_code ignored;
    std::filesystem::remove_all(
        std::filesystem::temp_directory_path() / ("stride-cli-" + std::to_string(::getpid())), ignored);
  }
};
const auto* const clean_environment = ::testing::AddGlobalTestEnvironment(new CleanTemporaryDirectories);
}  // namespace
