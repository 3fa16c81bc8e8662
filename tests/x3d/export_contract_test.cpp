// The stride::x3d API contract for bad arguments (x3d/include/stride/x3d/*.hpp): the exporter's option rules,
// write_scene's refusals and write_scene_file's promise that a failure leaves nothing at the path and an
// existing file untouched.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "stride/planner.hpp"
#include "stride/x3d/export.hpp"
#include "stride/x3d/scene.hpp"
#include "stride/x3d/writers.hpp"
#include "test_walks.hpp"

namespace {

namespace fs = std::filesystem;
using namespace stride;

constexpr double nan_value = std::numeric_limits<double>::quiet_NaN();
constexpr double inf_value = std::numeric_limits<double>::infinity();

using stride::x3d::testing::fresh_dir;  // test_walks.hpp
using stride::x3d::testing::read_all;

struct Walked {
  Terrain terrain;
  Motion motion;
};

// 4 m of level ground walked by the planner from 0.3 to 3 m (what the world file
// "<world><terrain><flat length="4"/></terrain><route from="0.3" to="3"/></world>" describes).
Walked short_walk() {
  const std::vector<TerrainFeature> features{TerrainFeature::flat(4)};
  Terrain terrain = Terrain::from_features(features).value();
  auto motion = walk_route(terrain, Body{}, PlannerSettings{}, Route{0.3, 3});
  EXPECT_TRUE(motion.ok()) << motion.error().message;
  return {terrain, *motion};
}

TEST(ExportContract, FormatFromPath) {
  EXPECT_FALSE(x3d::format_from_path("").has_value());
  EXPECT_FALSE(x3d::format_from_path("scene").has_value());
  EXPECT_FALSE(x3d::format_from_path(".").has_value());
  EXPECT_FALSE(x3d::format_from_path("scene.x3dv").has_value());
  EXPECT_EQ(x3d::format_from_path("A.X3D"), x3d::Format::x3d);
  EXPECT_EQ(x3d::format_from_path("a.WRL"), x3d::Format::vrml);
  EXPECT_EQ(x3d::format_from_path("a.html"), x3d::Format::x3dom_html);
  EXPECT_EQ(x3d::format_from_path("a.xite.html"), x3d::Format::xite_html);
}

TEST(ExportContract, OptionRules) {
  EXPECT_TRUE(x3d::validate(x3d::ExportOptions{}).ok());
  auto refused = [](auto change) {
    x3d::ExportOptions o;
    change(o);
    auto status = x3d::validate(o);
    if (!status.ok()) {
      EXPECT_EQ(status.error().kind, ErrorKind::invalid_argument);
    }
    return !status.ok();
  };
  EXPECT_TRUE(refused([](x3d::ExportOptions& o) { o.x3d_version = static_cast<x3d::X3dVersion>(2); }));
  EXPECT_FALSE(x3d::x3d_version_from_string("").has_value());
  for (double v : {nan_value, inf_value, -inf_value, 0.0, -1.0, 1e308}) {
    EXPECT_TRUE(refused([v](x3d::ExportOptions& o) { o.joint_tolerance_deg = v; })) << v;
    EXPECT_TRUE(refused([v](x3d::ExportOptions& o) { o.foot_tolerance_m = v; })) << v;
  }
  EXPECT_TRUE(refused([](x3d::ExportOptions& o) { o.joint_tolerance_deg = 10.5; }));
  EXPECT_TRUE(refused([](x3d::ExportOptions& o) { o.foot_tolerance_m = 0.11; }));
  EXPECT_TRUE(refused([](x3d::ExportOptions& o) { o.title = "a\nb"; }));
  EXPECT_TRUE(refused([](x3d::ExportOptions& o) { o.title = std::string("a\0b", 3); }));
  EXPECT_TRUE(refused([](x3d::ExportOptions& o) { o.x3dom_script = "x.js\"><script>"; }));
  EXPECT_TRUE(refused([](x3d::ExportOptions& o) { o.x_ite_script = "<x>"; }));
  EXPECT_FALSE(refused([](x3d::ExportOptions& o) { o.joint_tolerance_deg = 10; }));
  EXPECT_FALSE(refused([](x3d::ExportOptions& o) { o.title = "caf\xc3\xa9 <&> \"walk\""; }));
}

TEST(ExportContract, WriteSceneRefusesEmptyMotionBadBodyAndBadOptions) {
  const Walked w = short_walk();
  for (x3d::Format format :
       {x3d::Format::x3d, x3d::Format::vrml, x3d::Format::x3dom_html, x3d::Format::xite_html}) {
    std::ostringstream out;
    EXPECT_EQ(x3d::write_scene(out, w.terrain, Motion{}, format, {}).error().kind,
              ErrorKind::invalid_argument);
    Motion bad_body = w.motion;
    bad_body.body.geometry.thigh = nan_value;
    EXPECT_EQ(x3d::write_scene(out, w.terrain, bad_body, format, {}).error().kind,
              ErrorKind::invalid_argument);
    x3d::ExportOptions bad_options;
    bad_options.joint_tolerance_deg = nan_value;
    EXPECT_EQ(x3d::write_scene(out, w.terrain, w.motion, format, bad_options).error().kind,
              ErrorKind::invalid_argument);
    EXPECT_FALSE(x3d::build_scene(w.terrain, Motion{}, {}).ok());
    std::ostringstream good;
    EXPECT_TRUE(x3d::write_scene(good, w.terrain, w.motion, format, {}).ok()) << x3d::to_string(format);
    EXPECT_GT(good.str().size(), 1000u);
  }
}

TEST(ExportContract, WriteSceneReportsAFailedStream) {
  const Walked w = short_walk();
  std::ostringstream out;
  out.setstate(std::ios::badbit);
  EXPECT_FALSE(x3d::write_scene(out, w.terrain, w.motion, x3d::Format::vrml, {}).ok());
  EXPECT_FALSE(x3d::write_scene(out, w.terrain, w.motion, x3d::Format::x3d, {}).ok());
}

TEST(ExportContract, WriteSceneFileLeavesNothingOnFailure) {
  const Walked w = short_walk();
  const fs::path dir = fresh_dir("api-files");
  const fs::path existing = dir / "existing.x3d";
  { std::ofstream(existing) << "precious"; }
  x3d::ExportOptions bad;
  bad.foot_tolerance_m = -1;
  // Bad options onto an existing file; empty motion; a directory; a missing directory; a parent that is a
  // file.
  EXPECT_FALSE(x3d::write_scene_file(existing.string(), w.terrain, w.motion, x3d::Format::x3d, bad).ok());
  EXPECT_FALSE(x3d::write_scene_file(existing.string(), w.terrain, Motion{}, x3d::Format::x3d, {}).ok());
  fs::create_directory(dir / "a-dir.x3d");
  for (const fs::path& path : {dir / "a-dir.x3d", dir / "missing" / "o.x3d", existing / "o.x3d"}) {
    auto status = x3d::write_scene_file(path.string(), w.terrain, w.motion, x3d::Format::x3d, {});
    ASSERT_FALSE(status.ok()) << path;
    EXPECT_NE(status.error().message.find(path.string()), std::string::npos) << status.error().message;
  }
  EXPECT_EQ(read_all(existing), "precious");
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"a-dir.x3d", "existing.x3d"}));
  EXPECT_TRUE(fs::is_empty(dir / "a-dir.x3d"));
  // And a success replaces the file whole.
  ASSERT_TRUE(x3d::write_scene_file(existing.string(), w.terrain, w.motion, x3d::Format::vrml, {}).ok());
  EXPECT_EQ(read_all(existing).rfind("#VRML V2.0", 0), 0u);
  fs::remove_all(dir);
}

TEST(ExportContract, FormatNumberNeverWritesMinusZero) {
  EXPECT_EQ(x3d::format_number(-0.0, 3), "0");
  EXPECT_EQ(x3d::format_number(-0.0001, 3), "0");
  EXPECT_EQ(x3d::format_number(0.25, 3), "0.25");
  // Not documented for NaN and infinities: must not crash.
  (void)x3d::format_number(nan_value, 3);
  (void)x3d::format_number(inf_value, 3);
}

// format_number's fast path (integer digits, printf only near a tie) must write what printf's exact decimal
// rounding writes, trailing zeros dropped: random values of every magnitude the scenes use, ties, numbers
// just beside a tie, and values past the fast path's range.
TEST(ExportContract, FormatNumberMatchesPrintf) {
  auto printf_text = [](double value, int decimals) {
    char text[400];
    std::snprintf(text, sizeof text, "%.*f", decimals, value);
    std::string s = text;
    if (s.find('.') != std::string::npos) {
      while (s.back() == '0') s.pop_back();
      if (s.back() == '.') s.pop_back();
    }
    return s == "-0" ? std::string("0") : s;
  };
  std::mt19937_64 random(13);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::uniform_int_distribution<int> exponent(-9, 10), decimals(0, 12);
  for (int i = 0; i < 200000; ++i) {
    const int d = decimals(random);
    const double value = unit(random) * std::pow(10.0, exponent(random));
    ASSERT_EQ(x3d::format_number(value, d), printf_text(value, d)) << value << " at " << d << " decimals";
    const double tie = (std::round(value * 1e4) + 0.5) / 1e4;  // a tie (or the nearest double) at 4 decimals
    for (double v : {tie, std::nextafter(tie, 0.0), std::nextafter(tie, 1e300)})
      ASSERT_EQ(x3d::format_number(v, 4), printf_text(v, 4)) << v;
  }
  for (double v : {0.5, 1.5, 2.5, -0.5, 0.125, 1e12, -3e15, 2147.4836475, 0.0})
    for (int d = 0; d <= 9; ++d) EXPECT_EQ(x3d::format_number(v, d), printf_text(v, d)) << v << " at " << d;
  // Where the text's length changes: at and beside every power of ten (a digit more or less, "0.0001" with
  // its leading zeros, 9.9999996 rounding up to "10"), from 1e-10 to past the fast path's 2^31 at each number
  // of decimals, both signs; and every integer magnitude's digit count at 0 to 9 decimals.
  for (int e = -10; e <= 10; ++e) {
    const double power = std::pow(10.0, e);
    for (int d = 0; d <= 9; ++d) {
      const double half_unit = 0.5 * std::pow(10.0, -d);
      for (double v : {power, std::nextafter(power, 0.0), std::nextafter(power, 1e300), power - half_unit,
                       power - 0.6 * half_unit, power - 0.4 * half_unit, power + half_unit, 9 * power,
                       9.5 * power, 2147483647 * std::pow(10.0, -d), 2147483648 * std::pow(10.0, -d)}) {
        ASSERT_EQ(x3d::format_number(v, d), printf_text(v, d)) << v << " at " << d << " decimals";
        ASSERT_EQ(x3d::format_number(-v, d), printf_text(-v, d)) << -v << " at " << d << " decimals";
      }
    }
  }
  std::uniform_int_distribution<std::int64_t> digits_of(0, 2147483647);
  for (int i = 0; i < 100000; ++i) {
    const int d = i % 10;
    const std::int64_t magnitude = digits_of(random) >> (i % 31);  // every digit count about as often
    const double value = static_cast<double>(magnitude) * std::pow(10.0, -d) * (i % 2 ? -1 : 1);
    ASSERT_EQ(x3d::format_number(value, d), printf_text(value, d)) << value << " at " << d << " decimals";
  }
}

}  // namespace
