// The stride::world API contract for bad arguments (x3d/world/include/stride/world/world.hpp): the world
// reader's limits and errors, load_world's refusals of a world built in memory, and write_world's round trip
// of every shipped world.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>

#include "stride/world/world.hpp"

namespace {

namespace fs = std::filesystem;
using namespace stride;

constexpr double nan_value = std::numeric_limits<double>::quiet_NaN();
constexpr double inf_value = std::numeric_limits<double>::infinity();

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("stride-world-api-" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(WorldReaderContract, OverTheSizeLimitIsRefusedNamingIt) {
  const std::string text(max_world_bytes + 1, ' ');
  auto w = read_world_string(text, "big.xml");
  ASSERT_FALSE(w.ok());
  EXPECT_EQ(w.error().kind, ErrorKind::invalid_argument);
  EXPECT_NE(w.error().message.find(std::to_string(max_world_bytes)), std::string::npos);
  EXPECT_EQ(w.error().message.rfind("big.xml", 0), 0u) << w.error().message;
}

TEST(WorldReaderContract, EmptyAndGarbageTextAreRefusedNamingTheFile) {
  for (const std::string& text : {std::string(), std::string("\0\0\0", 3), std::string("not xml"),
                                  std::string("<world>"), std::string("\xff\xfe<\x00w\x00", 6)}) {
    auto w = read_world_string(text, "in-memory.xml");
    ASSERT_FALSE(w.ok());
    EXPECT_EQ(w.error().kind, ErrorKind::invalid_argument);
    EXPECT_EQ(w.error().message.rfind("in-memory.xml", 0), 0u) << w.error().message;
  }
}

TEST(WorldReaderContract, EntitiesAreNeverExpandedNorLoaded) {
  const std::string laughs =
      "<?xml version=\"1.0\"?><!DOCTYPE world [<!ENTITY a \"aaaaaaaaaa\"><!ENTITY b \"&a;&a;&a;&a;&a;&a;\">]>"
      "<world name=\"&b;\"><terrain><flat length=\"4\"/></terrain></world>";
  const std::string passwd =
      "<?xml version=\"1.0\"?><!DOCTYPE world [<!ENTITY p SYSTEM \"file:///etc/passwd\">]>"
      "<world name=\"&p;\"><terrain><flat length=\"4\"/></terrain></world>";
  for (const std::string& text : {laughs, passwd}) {
    auto w = read_world_string(text, "entities.xml");
    ASSERT_FALSE(w.ok());
    EXPECT_NE(w.error().message.find("DOCTYPE"), std::string::npos) << w.error().message;
    EXPECT_EQ(w.error().message.find("root:"), std::string::npos) << w.error().message;
  }
}

TEST(WorldReaderContract, FilesThatCannotBeReadAreIoErrors) {
  const fs::path dir = fresh_dir("io");
  for (const fs::path& path : {dir / "missing.xml", dir}) {
    auto w = read_world_file(path.string());
    ASSERT_FALSE(w.ok()) << path;
    EXPECT_EQ(w.error().kind, ErrorKind::io) << path << ": " << w.error().message;
    EXPECT_NE(w.error().message.find(path.string()), std::string::npos) << w.error().message;
  }
}

TEST(WorldReaderContract, LoadWorldRefusesABadWorldBuiltInMemory) {
  auto empty = load_world(World{});
  ASSERT_FALSE(empty.ok());
  EXPECT_EQ(empty.error().kind, ErrorKind::invalid_argument);
  EXPECT_EQ(empty.error().message.rfind("world: ", 0), 0u) << empty.error().message;  // no name: "world"
  World world;
  world.features = {TerrainFeature::flat(4)};
  world.route = {0.3, 3};
  EXPECT_TRUE(load_world(world).ok());
  for (double v : {nan_value, inf_value, 0.0, -1.0, 1e308}) {
    World bad = world;
    bad.width = v;
    EXPECT_FALSE(load_world(bad).ok()) << "width " << v;
    bad = world;
    bad.walk.fps = v;
    EXPECT_FALSE(load_world(bad).ok()) << "fps " << v;
    bad = world;
    bad.route.to = v;
    EXPECT_FALSE(load_world(bad).ok()) << "route.to " << v;
  }
}

TEST(WorldReaderContract, ShippedWorldsRoundTripThroughWriteWorld) {
  for (const auto& entry : fs::directory_iterator(fs::path(STRIDE_SOURCE_DIR) / "worlds")) {
    if (entry.path().extension() != ".xml") continue;
    auto w = read_world_file(entry.path().string());
    ASSERT_TRUE(w.ok()) << w.error().message;
    const std::string written = write_world(w->world());
    auto again = read_world_string(written, "again.xml");
    ASSERT_TRUE(again.ok()) << entry.path() << ": " << again.error().message << "\n" << written;
    EXPECT_EQ(write_world(again->world()), written) << entry.path();
  }
}

TEST(WorldWriterContract, WriteWorldFileWritesWhatReadWorldFileReadsBackOrNothing) {
  const fs::path dir = fresh_dir("write");
  World world;
  world.name = "written";
  world.features = {TerrainFeature::flat(3), TerrainFeature::step(0.1), TerrainFeature::flat(2)};
  world.route = {0.3, 4.5};
  const fs::path path = dir / "w.xml";
  ASSERT_TRUE(write_world_file(path.string(), world).ok());
  auto back = read_world_file(path.string());
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(write_world(back->world()), write_world(world));
  const fs::path missing = dir / "missing" / "w.xml";
  auto refused = write_world_file(missing.string(), world);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().kind, ErrorKind::io);
  EXPECT_EQ(refused.error().message.rfind(missing.string() + ": ", 0), 0u) << refused.error().message;
  EXPECT_FALSE(fs::exists(dir / "missing"));
}

}  // namespace
