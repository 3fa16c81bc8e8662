#pragma once
// Seeded random courses for the planner tests and benchmarks: a start landing, then a few obstacles (stairs
// up or down, blocks, gaps, traps) separated by landings, then a finishing landing. The same seed gives the
// same course on every platform (std::mt19937 and our own uniform mapping, not std::uniform_*_distribution,
// whose output the standard leaves to the implementation).

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "stride/terrain.hpp"

namespace stride::testing {

struct Course {
  std::vector<TerrainFeature> features;
  std::string description;  // "stairs up 3x0.12/0.34, gap 0.30, ..." for failure messages
  double from = 0, to = 0;  // route, m
  double length = 0;        // m
};

// The trap of the paper's fig. 18/19: platform A (height 0), a narrow low ledge `drop` below it, and platform
// B `rise` above the ledge. The ledge holds one foot; from it B is too high to climb; from A a long step
// reaches B.
inline std::vector<TerrainFeature> trap_features(double approach, double drop, double ledge, double rise,
                                                 double after) {
  return {TerrainFeature::flat(approach), TerrainFeature::step(-drop), TerrainFeature::flat(ledge),
          TerrainFeature::step(rise), TerrainFeature::flat(after)};
}

class CourseGenerator {
 public:
  explicit CourseGenerator(std::uint32_t seed) : rng_(seed) {}

  // A start landing of 0.9-1.1 m, the obstacles with landings of 0.3-1.0 m between them, an end landing of
  // 0.8-1.0 m; the route from 0.3 m to 0.4 m before the end.
  Course next(int obstacles = 1) {
    Course c;
    add(c, TerrainFeature::flat(uniform(0.9, 1.1)), "");
    for (int i = 0; i < obstacles; ++i) {
      if (i > 0) add(c, TerrainFeature::flat(uniform(0.3, 1.0)), "landing");
      obstacle(c);
    }
    add(c, TerrainFeature::flat(uniform(0.8, 1.0)), "");
    c.from = 0.3;
    c.to = c.length - 0.4;
    return c;
  }

 private:
  double uniform(double lo, double hi) {
    const double u = static_cast<double>(rng_() >> 5) / static_cast<double>(std::uint32_t{1} << 27);
    return lo + (hi - lo) * u;
  }
  int pick(int n) { return static_cast<int>(rng_() % static_cast<std::uint32_t>(n)); }
  static double round_cm(double v) { return std::round(v * 100) / 100; }

  void add(Course& c, const TerrainFeature& f, const std::string& what) {
    c.features.push_back(f);
    if (auto* flat = f.as<TerrainFeature::Flat>()) c.length += flat->length;
    if (auto* block = f.as<TerrainFeature::Block>()) c.length += block->length;
    if (auto* gap = f.as<TerrainFeature::Gap>()) c.length += gap->length;
    if (auto* stairs = f.as<TerrainFeature::Stairs>()) c.length += stairs->count * stairs->tread;
    if (!what.empty()) c.description += (c.description.empty() ? "" : ", ") + what;
  }

  void obstacle(Course& c) {
    char text[96];
    switch (pick(5)) {
      case 0:
      case 1: {  // stairs up or down
        const bool up = pick(2) == 0;
        const int count = 2 + pick(3);
        const double rise = round_cm(uniform(0.08, 0.18)), tread = round_cm(uniform(0.32, 0.40));
        std::snprintf(text, sizeof text, "stairs %s %dx%.2f/%.2f", up ? "up" : "down", count, rise, tread);
        add(c, TerrainFeature::stairs(count, up ? rise : -rise, tread), text);
        break;
      }
      case 2: {  // a block to step onto or over
        const double length = round_cm(uniform(0.08, 0.6)), height = round_cm(uniform(0.04, 0.25));
        std::snprintf(text, sizeof text, "block %.2f high %.2f", length, height);
        add(c, TerrainFeature::block(length, height), text);
        break;
      }
      case 3: {  // a gap
        const double length = round_cm(uniform(0.08, 0.7));
        std::snprintf(text, sizeof text, "gap %.2f", length);
        add(c, TerrainFeature::gap(length), text);
        break;
      }
      default: {  // a trap: a low ledge, then up again
        const double drop = round_cm(uniform(0.08, 0.3)), ledge = round_cm(uniform(0.32, 0.42));
        const double rise = round_cm(drop + uniform(-0.05, 0.25));
        std::snprintf(text, sizeof text, "trap drop %.2f ledge %.2f rise %.2f", drop, ledge, rise);
        add(c, TerrainFeature::step(-drop), text);
        add(c, TerrainFeature::flat(ledge), "");
        add(c, TerrainFeature::step(rise), "");
        break;
      }
    }
  }
  std::mt19937 rng_;
};

}  // namespace stride::testing
