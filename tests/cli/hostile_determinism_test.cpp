// Determinism: the same world and options give byte-identical output on every run. Runs the real `stride`
// binary twice per world and format, the second time from another working directory and with another locale
// and time zone in the environment, and compares the files byte for byte; `plan --json` is compared with its
// one timing field (planning_seconds) taken out.
//
// A time budget makes a plan depend on the machine's speed (a slow machine, or the sanitizer build, runs out
// of the 10 s default where a fast one finds a plan), so each world is walked from a copy whose time budget
// is an hour: within its budget the planner is deterministic (node budgets are).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "cli_support.hpp"
#include "stride/world/world.hpp"

namespace {

using stride::cli_testing::quote;
using stride::cli_testing::read_all;

namespace fs = std::filesystem;

const fs::path worlds_dir = fs::path(STRIDE_SOURCE_DIR) / "worlds";

fs::path fresh_dir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("stride-determinism-" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Runs stride in `cwd` with `environment` (e.g. "LC_ALL=C.UTF-8 TZ=UTC") and returns the exit code; stdout
// goes to `stdout_file`.
int stride(const std::string& args, const fs::path& cwd, const std::string& environment,
           const fs::path& stdout_file) {
  const std::string command = "cd " + quote(cwd.string()) + " && env " + environment + " " +
                              quote(STRIDE_BINARY) + " " + args + " > " + quote(stdout_file.string()) +
                              " 2>/dev/null";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

class Determinism : public ::testing::TestWithParam<std::string> {};

TEST_P(Determinism, SameWorldSameBytes) {
  const std::string name = GetParam();
  const fs::path first = fresh_dir(name + "-1"), second = fresh_dir(name + "-2");
  auto source = stride::read_world_file((worlds_dir / (name + ".xml")).string());
  ASSERT_TRUE(source.ok()) << source.error().message;
  stride::World timeless = source->world();
  timeless.planner.time_budget = 3600;
  const fs::path world = first.parent_path() / (name + ".xml");
  std::ofstream(world) << stride::write_world(timeless);
  const std::string env_first = "LC_ALL=C TZ=UTC",
                    env_second = "LC_ALL=de_DE.UTF-8 LANG=de_DE.UTF-8 TZ=Asia/Tokyo";
  for (const char* file : {"walk.x3d", "walk.wrl", "walk.html", "walk.xite.html"}) {
    for (const char* extra : {"", " --markers --pelvis-path --x3d 4.0"}) {
      const std::string args = "walk " + quote(world.string()) + " -o " + file + extra + " -q";
      ASSERT_EQ(stride(args, first, env_first, first / "stdout"), 0) << args;
      ASSERT_EQ(stride(args, second, env_second, second / "stdout"), 0) << args;
      const std::string a = read_all(first / file), b = read_all(second / file);
      EXPECT_GT(a.size(), 1000u) << file;
      EXPECT_TRUE(a == b) << name << ": " << file << extra << " differs between two runs (" << a.size()
                          << " and " << b.size() << " bytes)";
    }
  }
  // The footstep table and its JSON: the same but for how long the planning took.
  for (const char* options : {"--json", "--json --search optimal"}) {
    const std::string args = std::string("plan ") + options + " " + quote(world.string());
    ASSERT_EQ(stride(args, first, env_first, first / "plan.json"), 0) << args;
    ASSERT_EQ(stride(args, second, env_second, second / "plan.json"), 0) << args;
    const std::regex timing("\"planning_seconds\": [^,]*,");
    const std::string a = std::regex_replace(read_all(first / "plan.json"), timing, "");
    const std::string b = std::regex_replace(read_all(second / "plan.json"), timing, "");
    EXPECT_NE(a.find("\"footsteps\""), std::string::npos) << a;
    EXPECT_EQ(a, b) << args;
  }
  // The generated staircase world and the plot.
  ASSERT_EQ(stride("plot " + quote(world.string()) + " -o plot.svg", first, env_first, first / "stdout"), 0);
  ASSERT_EQ(stride("plot " + quote(world.string()) + " -o plot.svg", second, env_second, second / "stdout"),
            0);
  EXPECT_TRUE(read_all(first / "plot.svg") == read_all(second / "plot.svg")) << name << ": plot.svg differs";
  fs::remove_all(first);
  fs::remove_all(second);
}

INSTANTIATE_TEST_SUITE_P(Worlds, Determinism, ::testing::Values("default", "staircase", "trap", "mixed"));

TEST(Determinism, GeneratedStairsAreTheSameEveryTime) {
  const fs::path first = fresh_dir("stairs-1"), second = fresh_dir("stairs-2");
  const std::string args = "stairs --up-down --flights 2 --count 4 --rise 0.17 --tread 0.3 -o s.xml";
  ASSERT_EQ(stride(args, first, "LC_ALL=C", first / "stdout"), 0);
  ASSERT_EQ(stride(args, second, "LC_ALL=de_DE.UTF-8", second / "stdout"), 0);
  EXPECT_TRUE(read_all(first / "s.xml") == read_all(second / "s.xml"));
  fs::remove_all(first.parent_path());
}

}  // namespace
