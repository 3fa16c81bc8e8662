// The motion library's API contract for bad arguments: every public function whose header comment says what
// it does with bad input (lib/include/stride/*.hpp) is called with NaN, infinities, 1e308, zero, negative
// values, empty spans, invalid enums and zero budgets, and must do exactly that: return the documented error
// kind (naming the field where the header says so), never crash, never hang, never return NaN.
// Also: planning with a node or time budget always ends, a million terrain features are refused at once and
// 100000 are handled in linear time, and the same input always gives the same walk.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <span>
#include <vector>

#include "stride/planner.hpp"
#include "stride/stride.hpp"

namespace {

using namespace stride;

constexpr double nan_value = std::numeric_limits<double>::quiet_NaN();
constexpr double inf_value = std::numeric_limits<double>::infinity();
const double hostile_values[] = {nan_value, inf_value, -inf_value, 1e308, -1e308};

// Timing bounds are scaled up in slow builds (tools/sanitize.sh sets STRIDE_TEST_TIMEOUT_SCALE).
double time_scale() {
  const char* scale = std::getenv("STRIDE_TEST_TIMEOUT_SCALE");
  return scale ? std::max(1.0, std::atof(scale)) : 1.0;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

Terrain flat_terrain(double length = 6.0) {
  const TerrainFeature features[] = {TerrainFeature::flat(length)};
  return *Terrain::from_features(features);
}

// Flat ground up to a wall no leg can climb (1 m) at x = `wall`, then more ground: every route across it is
// blocked.
Terrain walled_terrain(double wall) {
  const TerrainFeature features[] = {TerrainFeature::flat(wall), TerrainFeature::step(1.0),
                                     TerrainFeature::flat(3.0)};
  return *Terrain::from_features(features);
}

// ---------------------------------------------------------------------------------------------------------------
// Terrain (terrain.hpp): from_features fails naming the feature and field; from_points needs two points.

TEST(TerrainContract, EmptyFeatureListIsRefused) {
  auto t = Terrain::from_features(std::span<const TerrainFeature>{});
  ASSERT_FALSE(t.ok());
  EXPECT_EQ(t.error().kind, ErrorKind::invalid_argument);
  EXPECT_FALSE(t.error().message.empty());
}

TEST(TerrainContract, NonFiniteAndHugeValuesAreRefusedNamingFeatureAndField) {
  for (double v : hostile_values) {
    const std::vector<std::pair<TerrainFeature, std::string>> cases = {
        {TerrainFeature::flat(v), "length"},
        {TerrainFeature::gap(v), "length"},
        {TerrainFeature::step(v), "rise"},
        {TerrainFeature::stairs(3, v, 0.3), "rise"},
        {TerrainFeature::stairs(3, 0.15, v), "tread"},
        {TerrainFeature::block(v, 0.1), "length"},
        {TerrainFeature::block(0.2, v), "height"},
        {TerrainFeature::profile({{0, 0}, {1, v}}), "points"},
        {TerrainFeature::profile({{0, 0}, {v, 0}}), "points"},
    };
    for (const auto& [feature, field] : cases) {
      const TerrainFeature features[] = {TerrainFeature::flat(1.0), feature};
      auto t = Terrain::from_features(features);
      ASSERT_FALSE(t.ok()) << to_string(feature.kind()) << " " << field << " = " << v;
      EXPECT_EQ(t.error().kind, ErrorKind::invalid_argument);
      EXPECT_NE(t.error().field.find("terrain feature 2"), std::string::npos) << t.error().field;
      EXPECT_NE(t.error().message.find(to_string(feature.kind())), std::string::npos) << t.error().message;
    }
  }
}

TEST(TerrainContract, ZeroAndNegativeSizesAreRefused) {
  for (double v : {0.0, -0.0, -1.0, -1e-300}) {
    for (const TerrainFeature& f :
         {TerrainFeature::flat(v), TerrainFeature::gap(v), TerrainFeature::block(v, 0.1),
          TerrainFeature::block(0.2, v), TerrainFeature::stairs(2, 0.15, v)}) {
      const TerrainFeature features[] = {f};
      EXPECT_FALSE(Terrain::from_features(features).ok()) << to_string(f.kind()) << " " << v;
    }
  }
  for (int count : {0, -1, std::numeric_limits<int>::min()}) {
    const TerrainFeature features[] = {TerrainFeature::flat(1), TerrainFeature::stairs(count, 0.15, 0.3)};
    auto t = Terrain::from_features(features);
    ASSERT_FALSE(t.ok()) << count;
    EXPECT_NE(t.error().message.find("count"), std::string::npos) << t.error().message;
  }
}

TEST(TerrainContract, ProfileWhoseXDecreasesIsRefused) {
  const TerrainFeature features[] = {TerrainFeature::profile({{0, 0}, {1, 0}, {0.5, 0.2}, {2, 0.2}})};
  auto t = Terrain::from_features(features);
  ASSERT_FALSE(t.ok());
  EXPECT_NE(t.error().message.find("decreases"), std::string::npos) << t.error().message;
}

// A feature's kind is the type of its shape (a variant), so there is no invalid kind to refuse: each
// constructor makes its own kind, named in the error of a bad value of it.
TEST(TerrainContract, EachConstructorMakesItsKindNamedInErrors) {
  const std::pair<TerrainFeature, TerrainFeature::Kind> made[] = {
      {TerrainFeature::flat(-1), TerrainFeature::Kind::flat},
      {TerrainFeature::step(0), TerrainFeature::Kind::step},
      {TerrainFeature::stairs(0, 0.1, 0.3), TerrainFeature::Kind::stairs},
      {TerrainFeature::block(0.1, -1), TerrainFeature::Kind::block},
      {TerrainFeature::gap(0), TerrainFeature::Kind::gap},
      {TerrainFeature::profile({{0, 0}}), TerrainFeature::Kind::profile}};
  static_assert(std::variant_size_v<TerrainFeature::Shape> == 6);
  for (const auto& [feature, kind] : made) {
    EXPECT_EQ(feature.kind(), kind);
    const TerrainFeature features[] = {TerrainFeature::flat(1.0), feature, TerrainFeature::flat(1.0)};
    auto t = Terrain::from_features(features);
    ASSERT_FALSE(t.ok()) << to_string(kind) << " was accepted";
    EXPECT_EQ(t.error().kind, ErrorKind::invalid_argument);
    EXPECT_NE(t.error().field.find("terrain feature 2"), std::string::npos) << t.error().field;
    const std::string named = std::string("terrain feature 2 (") + to_string(kind) + ")";
    EXPECT_NE(t.error().message.find(named), std::string::npos) << t.error().message;
  }
}

TEST(TerrainContract, NonFiniteOrHugeStartIsRefused) {
  const TerrainFeature features[] = {TerrainFeature::flat(1.0)};
  for (double v : hostile_values) {
    EXPECT_FALSE(Terrain::from_features(features, v, 0.0).ok()) << "start_x " << v;
    EXPECT_FALSE(Terrain::from_features(features, 0.0, v).ok()) << "start_height " << v;
  }
}

// A finite value beyond the limits (1e308, max_terrain_extent) is out of range, not "not finite"; NaN and
// infinities are not finite. Each message names the field.
TEST(TerrainContract, HugeFiniteValuesAreOutOfRangeNotNonFinite) {
  const TerrainFeature flat[] = {TerrainFeature::flat(1.0)};
  auto says = [](const Result<Terrain>& t, const std::string& field, const std::string& what) {
    EXPECT_FALSE(t.ok()) << field;
    if (t.ok()) return;
    EXPECT_NE(t.error().message.find(field), std::string::npos) << t.error().message;
    EXPECT_NE(t.error().message.find(what), std::string::npos) << t.error().message;
    EXPECT_EQ(t.error().message.find(what == "out of range" ? "finite" : "out of range"), std::string::npos)
        << t.error().message;
  };
  for (double v : {1e308, -1e308, 2 * max_terrain_extent}) {
    says(Terrain::from_features(flat, v, 0.0), "start_x", "out of range");
    says(Terrain::from_features(flat, 0.0, v), "start_height", "out of range");
    const TerrainFeature step[] = {TerrainFeature::flat(1.0), TerrainFeature::step(v)};
    says(Terrain::from_features(step), "rise", "out of range");
    const TerrainFeature stairs[] = {TerrainFeature::stairs(2, v, 0.3)};
    says(Terrain::from_features(stairs), "rise", "out of range");
    const TerrainFeature profile[] = {TerrainFeature::profile({{0, 0}, {1, v}})};
    says(Terrain::from_features(profile), "pair 2", "out of range");
    const glm::dvec2 points[] = {{0, 0}, {v, 0}};
    says(Terrain::from_points(points), "point 2", "out of range");
  }
  for (double v : {nan_value, inf_value, -inf_value}) {
    says(Terrain::from_features(flat, v, 0.0), "start_x", "not a finite number");
    const TerrainFeature step[] = {TerrainFeature::flat(1.0), TerrainFeature::step(v)};
    says(Terrain::from_features(step), "rise", "not a finite number");
  }
  // Within the limits: accepted.
  EXPECT_TRUE(Terrain::from_features(flat, -max_terrain_extent + 10, max_terrain_extent).ok());
}

TEST(TerrainContract, BeyondTheExtentIsRefused) {
  // 10000 treads of 20 m: 200 km, twice max_terrain_extent.
  const TerrainFeature features[] = {TerrainFeature::stairs(10000, 0.1, 20.0)};
  auto t = Terrain::from_features(features);
  ASSERT_FALSE(t.ok());
  EXPECT_NE(t.error().message.find("100 km"), std::string::npos) << t.error().message;
}

TEST(TerrainContract, AMillionFeaturesAreRefusedAtOnceNamingTheLimit) {
  const std::vector<TerrainFeature> features(1'000'000, TerrainFeature::flat(0.01));
  const auto start = std::chrono::steady_clock::now();
  auto t = Terrain::from_features(features);
  const double seconds = seconds_since(start);
  ASSERT_FALSE(t.ok());
  EXPECT_NE(t.error().message.find(std::to_string(max_terrain_features)), std::string::npos)
      << t.error().message;
  EXPECT_LT(seconds, 0.5 * time_scale());
}

TEST(TerrainContract, TooManySegmentsAreRefused) {
  // 101 staircases of 10000 steps: over max_terrain_segments, each step 1 mm so the extent stays small.
  const std::vector<TerrainFeature> features(101, TerrainFeature::stairs(10000, 0.001, 0.001));
  auto t = Terrain::from_features(features);
  ASSERT_FALSE(t.ok());
  EXPECT_NE(t.error().message.find(std::to_string(max_terrain_segments)), std::string::npos)
      << t.error().message;
}

TEST(TerrainContract, HundredThousandFeaturesAreBuiltAndQueriedInLinearTime) {
  auto build_and_query = [](std::size_t n) {
    std::vector<TerrainFeature> features;
    for (std::size_t i = 0; i < n; ++i) {
      features.push_back(i % 2 ? TerrainFeature::step(i % 4 == 1 ? 0.1 : -0.1) : TerrainFeature::flat(0.5));
    }
    const auto start = std::chrono::steady_clock::now();
    auto t = Terrain::from_features(features);
    EXPECT_TRUE(t.ok()) << (t.ok() ? "" : t.error().message);
    if (!t.ok()) return 0.0;
    double sum = 0;
    for (int i = 0; i < 10000; ++i) sum += t->height_at(t->end_x() * i / 10000.0);
    EXPECT_TRUE(std::isfinite(sum));
    EXPECT_FALSE(t->level_surfaces().empty());
    return seconds_since(start);
  };
  const double small = build_and_query(10'000);
  const double large = build_and_query(max_terrain_features);
  EXPECT_LT(large, 5.0 * time_scale());
  // Ten times the features: well under a hundred times the time (a generous bound for a loaded machine).
  EXPECT_LT(large, std::max(0.05, small) * 40) << "10k: " << small << " s, 100k: " << large << " s";
}

TEST(TerrainContract, FromPointsNeedsTwoFinitePointsGoingForward) {
  EXPECT_FALSE(Terrain::from_points(std::span<const glm::dvec2>{}).ok());
  const glm::dvec2 one[] = {{0, 0}};
  EXPECT_FALSE(Terrain::from_points(one).ok());
  const glm::dvec2 zero_span[] = {{1, 0}, {1, 0.5}};
  EXPECT_FALSE(Terrain::from_points(zero_span).ok());
  const glm::dvec2 backwards[] = {{0, 0}, {2, 0}, {1, 0}};
  EXPECT_FALSE(Terrain::from_points(backwards).ok());
  for (double v : hostile_values) {
    const glm::dvec2 bad_x[] = {{0, 0}, {v, 0}};
    const glm::dvec2 bad_z[] = {{0, 0}, {1, v}};
    EXPECT_FALSE(Terrain::from_points(bad_x).ok()) << v;
    EXPECT_FALSE(Terrain::from_points(bad_z).ok()) << v;
  }
}

// Queries (terrain.hpp): NaN x has NaN height, beyond the ends the end's height; clearances of a non-finite
// point are NaN; no support is found at a non-finite or reversed sole.
TEST(TerrainContract, QueriesAtNonFiniteValuesAreDocumented) {
  const TerrainFeature features[] = {TerrainFeature::flat(2.0), TerrainFeature::step(0.2),
                                     TerrainFeature::flat(2.0)};
  const Terrain t = *Terrain::from_features(features);
  EXPECT_TRUE(std::isnan(t.height_at(nan_value)));
  EXPECT_EQ(t.height_at(inf_value), 0.2);
  EXPECT_EQ(t.height_at(-inf_value), 0.0);
  EXPECT_EQ(t.height_at(1e308), 0.2);
  EXPECT_EQ(t.height_at(-1e308), 0.0);
  for (double v : {nan_value, inf_value, -inf_value}) {
    EXPECT_TRUE(std::isnan(t.clearance({v, 0.5}))) << v;
    EXPECT_TRUE(std::isnan(t.clearance({1.0, v}))) << v;
    EXPECT_TRUE(std::isnan(t.lowest_clearance({v, 0.5}, {1, 0.5}))) << v;
    EXPECT_TRUE(std::isnan(t.lowest_clearance({0, 0.5}, {v, 0.5}))) << v;
    EXPECT_TRUE(std::isnan(t.lowest_clearance({0, v}, {1, 0.5}))) << v;
    EXPECT_TRUE(std::isnan(t.lowest_clearance({0, 0.5}, {1, v}))) << v;
  }
  EXPECT_DOUBLE_EQ(t.clearance({1.0, 0.5}), 0.5);
  EXPECT_DOUBLE_EQ(t.lowest_clearance({1.0, 0.5}, {3.0, 0.5}), 0.3);
  EXPECT_FALSE(t.support_height(nan_value, 0.2, 0.0).has_value());
  EXPECT_FALSE(t.support_height(0.1, nan_value, 0.0).has_value());
  EXPECT_FALSE(t.support_height(0.1, 0.3, nan_value).has_value());
  EXPECT_FALSE(t.support_height(-inf_value, inf_value, 0.0).has_value());
  EXPECT_FALSE(t.support_height(0.3, 0.1, 0.0).has_value());
  EXPECT_FALSE(t.support_height(-0.1, 0.2, 0.0).has_value());  // beyond the start
  EXPECT_EQ(t.support_height(0.1, 0.3, 0.0), 0.0);
  EXPECT_STREQ(to_string(static_cast<TerrainFeature::Kind>(42)), "?");
}

// ---------------------------------------------------------------------------------------------------------------
// Body (body.hpp): validate() gives one Error per broken rule, naming the field; every field must be finite.

TEST(BodyContract, DefaultsAreValid) { EXPECT_TRUE(Body{}.broken_rules().empty()); }

TEST(BodyContract, ValidateIsOneStatusWithALinePerBrokenRule) {
  EXPECT_TRUE(Body{}.validate().ok());
  Body bad;
  bad.geometry.thigh = 3;
  bad.gait.speed = 9;
  const std::vector<Error> rules = bad.broken_rules();
  ASSERT_EQ(rules.size(), 2u);
  const Status status = bad.validate();
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.error().kind, ErrorKind::invalid_argument);
  EXPECT_EQ(status.error().field, "body.thigh");
  EXPECT_EQ(status.error().message, rules[0].message + "\n" + rules[1].message);
  EXPECT_EQ(rules[0].message, "body thigh is 3 m; it must be in [0.1, 2] m");
  EXPECT_EQ(rules[1].message, "body speed is 9 m/s; it must be in [0.1, 5] m/s");
}

TEST(BodyContract, EveryFieldMustBeFinite) {
  struct Field {
    const char* name;
    double& (*member)(Body&);  // the field in its group
  };
  const Field fields[] = {
      {"thigh", [](Body& b) -> double& { return b.geometry.thigh; }},
      {"shank", [](Body& b) -> double& { return b.geometry.shank; }},
      {"ankle_height", [](Body& b) -> double& { return b.geometry.ankle_height; }},
      {"heel_length", [](Body& b) -> double& { return b.geometry.heel_length; }},
      {"toe_length", [](Body& b) -> double& { return b.geometry.toe_length; }},
      {"hip_width", [](Body& b) -> double& { return b.geometry.hip_width; }},
      {"max_heel_rise", [](Body& b) -> double& { return b.limits.max_heel_rise; }},
      {"max_joint_speed", [](Body& b) -> double& { return b.limits.max_joint_speed; }},
      {"step_length", [](Body& b) -> double& { return b.gait.step_length; }},
      {"lift_height", [](Body& b) -> double& { return b.gait.lift_height; }},
      {"speed", [](Body& b) -> double& { return b.gait.speed; }},
      {"clearance", [](Body& b) -> double& { return b.gait.clearance; }},
      {"edge_margin", [](Body& b) -> double& { return b.gait.edge_margin; }},
  };
  for (const Field& f : fields) {
    for (double v : hostile_values) {
      Body body;
      f.member(body) = v;
      const std::vector<Error> errors = body.broken_rules();
      ASSERT_FALSE(errors.empty()) << f.name << " = " << v;
      bool named = false;
      for (const Error& e : errors) named = named || e.field.find(f.name) != std::string::npos;
      EXPECT_TRUE(named) << f.name << " = " << v << ": " << errors.front().field << ": "
                         << errors.front().message;
      for (const Error& e : errors) EXPECT_EQ(e.kind, ErrorKind::invalid_argument);
    }
  }
  for (double v : hostile_values) {
    Body body;
    body.limits.knee.max = v;
    EXPECT_FALSE(body.broken_rules().empty()) << "knee.max = " << v;
    body = Body{};
    body.limits.hip.min = v;
    EXPECT_FALSE(body.broken_rules().empty()) << "hip.min = " << v;
  }
}

TEST(BodyContract, ZeroAndNegativeSegmentsAreRefused) {
  for (double v : {0.0, -0.4, 0.05, 2.5}) {
    Body body;
    body.geometry.thigh = v;
    EXPECT_FALSE(body.broken_rules().empty()) << "thigh " << v;
  }
  Body reversed;
  reversed.limits.knee = {0.0, -1.0};
  EXPECT_FALSE(reversed.broken_rules().empty());
}

// ---------------------------------------------------------------------------------------------------------------
// Leg IK (leg_ik.hpp): unreachable, never NaN, when the target is out of reach or an input is not finite.

TEST(LegIkContract, NonFiniteInputsAreUnreachableNeverNan) {
  const Body body;
  const glm::dvec2 hip{0, 0.9}, ankle{0.1, 0.1};
  for (double v : hostile_values) {
    for (const auto& r : {solve_leg(body, {v, 0.9}, ankle, 0), solve_leg(body, hip, {0.1, v}, 0)}) {
      ASSERT_FALSE(r.ok()) << v;
      EXPECT_EQ(r.error().kind, ErrorKind::unreachable) << v;
    }
    auto pitched = solve_leg(body, hip, ankle, v);
    if (std::isfinite(v)) {
      // A finite pitch, however large, is solved (joint limits are within_limits()'s business), never NaN.
      ASSERT_TRUE(pitched.ok()) << v;
      EXPECT_TRUE(std::isfinite(pitched->ankle)) << v;
      EXPECT_FALSE(within_limits(body, *pitched)) << v;
      EXPECT_FALSE(limit_violation(body, *pitched).empty()) << v;
    } else {
      ASSERT_FALSE(pitched.ok()) << v;
      EXPECT_EQ(pitched.error().kind, ErrorKind::unreachable) << v;
    }
  }
}

// leg_ik.hpp: forward kinematics and the foot points check nothing (NaN in, NaN out, never a crash);
// within_limits() never accepts a NaN angle and limit_violation() names it.
TEST(LegIkContract, ForwardKinematicsPassNanThroughAndLimitsRefuseIt) {
  const Body body;
  const LegPoints p = leg_points(body, {0, 0.9}, LegAngles{nan_value, 0.1, 0});
  EXPECT_TRUE(std::isnan(p.knee.x) && std::isnan(p.ankle.x) && std::isnan(p.toe.x));
  EXPECT_TRUE(std::isnan(heel_point(body, {nan_value, 0}, 0).x));
  EXPECT_TRUE(std::isnan(toe_point(body, {0, 0}, nan_value).y));
  EXPECT_TRUE(std::isnan(ankle_from_toe(body, {0, nan_value}, 0).y));
  EXPECT_TRUE(std::isnan(foot_pitch(LegAngles{0, nan_value, 0})));
  for (const LegAngles& a :
       {LegAngles{nan_value, 0.2, 0}, LegAngles{0, nan_value, 0}, LegAngles{0, 0.2, nan_value}}) {
    EXPECT_FALSE(within_limits(body, a));
    EXPECT_NE(limit_violation(body, a).find("nan"), std::string::npos) << limit_violation(body, a);
  }
  EXPECT_TRUE(within_limits(body, LegAngles{0, 0.2, 0}));
  EXPECT_EQ(limit_violation(body, LegAngles{0, 0.2, 0}), "");
}

TEST(LegIkContract, OutOfReachIsUnreachable) {
  Body body;
  auto far = solve_leg(body, {0, 0.9}, {0, 0.9 - body.leg_length() - 0.01}, 0);
  ASSERT_FALSE(far.ok());
  EXPECT_EQ(far.error().kind, ErrorKind::unreachable);
  body.geometry.thigh = 0.5;
  body.geometry.shank = 0.3;  // |thigh - shank| = 0.2: nearer than that cannot be reached
  auto near = solve_leg(body, {0, 0.9}, {0, 0.85}, 0);
  ASSERT_FALSE(near.ok());
  EXPECT_EQ(near.error().kind, ErrorKind::unreachable);
  auto ok = solve_leg(Body{}, {0, 0.9}, {0.05, 0.9 - 0.8}, 0);
  ASSERT_TRUE(ok.ok());
  EXPECT_TRUE(std::isfinite(ok->hip) && std::isfinite(ok->knee) && std::isfinite(ok->ankle));
}

// ---------------------------------------------------------------------------------------------------------------
// Steps (step.hpp): synthesise_step fails with infeasible; step_pose takes only the three step phases.

TEST(StepContract, BadFootholdsAreInfeasible) {
  const Terrain t = flat_terrain();
  const Body body;
  for (double v : hostile_values) {
    for (const auto& [from, to] : {std::pair<Foothold, Foothold>{{v, 0}, {1.5, 0}},
                                   {{1, 0}, {v, 0}},
                                   {{1, v}, {1.5, 0}},
                                   {{1, 0}, {1.5, v}}}) {
      auto s = synthesise_step(t, body, from, to);
      ASSERT_FALSE(s.ok()) << v;
      EXPECT_EQ(s.error().kind, ErrorKind::infeasible);
    }
  }
  auto backwards = synthesise_step(t, body, {2, 0}, {1.5, 0});
  ASSERT_FALSE(backwards.ok());
  EXPECT_EQ(backwards.error().kind, ErrorKind::infeasible);
  auto in_place = synthesise_step(t, body, {2, 0}, {2, 0});
  EXPECT_FALSE(in_place.ok());
  auto off_terrain = synthesise_step(t, body, {5.8, 0}, {6.4, 0});
  ASSERT_FALSE(off_terrain.ok());
  EXPECT_EQ(off_terrain.error().kind, ErrorKind::infeasible);
  auto wrong_height = synthesise_step(t, body, {1, 0}, {1.6, 0.3});
  EXPECT_FALSE(wrong_height.ok());
}

TEST(StepContract, StepPoseTakesOnlyStepPhasesAndClampsProgress) {
  const Terrain t = flat_terrain();
  const Body body;
  auto step = synthesise_step(t, body, {1, 0}, {1.6, 0});
  ASSERT_TRUE(step.ok()) << step.error().message;
  for (Phase p : {Phase::start, Phase::stop}) {
    auto pose = step_pose(body, *step, p, 0.5);
    ASSERT_FALSE(pose.ok());
    EXPECT_EQ(pose.error().kind, ErrorKind::invalid_argument);
  }
  for (Phase p : {Phase::land, Phase::double_support, Phase::pass}) {
    auto below = step_pose(body, *step, p, -5), at0 = step_pose(body, *step, p, 0);
    auto above = step_pose(body, *step, p, 1e308), at1 = step_pose(body, *step, p, 1);
    ASSERT_TRUE(below.ok() && at0.ok() && above.ok() && at1.ok()) << to_string(p);
    EXPECT_EQ(below->pelvis, at0->pelvis) << to_string(p);
    EXPECT_EQ(above->pelvis, at1->pelvis) << to_string(p);
  }
}

TEST(StepContract, FootholdAtNonFiniteOrOutsideIsNothing) {
  const Terrain t = flat_terrain();
  for (double v : hostile_values) EXPECT_FALSE(foothold_at(t, Body{}, v).has_value()) << v;
  EXPECT_FALSE(foothold_at(t, Body{}, -1.0).has_value());
  EXPECT_FALSE(foothold_at(t, Body{}, 6.5).has_value());
  EXPECT_TRUE(foothold_at(t, Body{}, 3.0).has_value());
}

// swing_curve.hpp: a problem without its functions is invalid_argument (never std::bad_function_call); a
// curve through non-finite points never counts as clear.
TEST(SwingCurveContract, ProblemWithoutItsFunctionsIsInvalidArgument) {
  const Terrain t = flat_terrain();
  const Body body;
  SwingProblem problem;
  const Result<CubicBezier> none = find_swing_curve(t, body, problem);
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.error().kind, ErrorKind::invalid_argument);
  EXPECT_EQ(none.error().field, "problem");
}

TEST(SwingCurveContract, NonFiniteCurvesAreNeverClear) {
  const Terrain t = flat_terrain();
  const Body body;
  for (double v : hostile_values) {
    if (std::isfinite(v)) continue;  // 1e308 above the ground is clear, rightly
    SwingProblem problem;
    problem.candidate = [&](double raise, double widen, double level) {
      return raised_curve({1.0, v}, {1.6, 0.1}, raise, widen, level);
    };
    problem.ankle_at = [](double s, const CubicBezier& curve) { return curve.at(s); };
    problem.foot = [](double, glm::dvec2) { return SwingFoot{}; };
    problem.leave_from = 0.0, problem.leave_to = 6.0, problem.land_from = 0.0, problem.land_to = 6.0;
    EXPECT_FALSE(find_swing_curve(t, body, problem).ok()) << v;
  }
}

// ---------------------------------------------------------------------------------------------------------------
// walk() (motion.hpp): invalid fps, body or footholds are invalid_argument; unsupported footholds fail with
// the step index and x.

const double bad_fps[] = {0.0, -0.0, -30.0, 0.5, 1000.5, nan_value, inf_value, -inf_value, 1e308, -1e308};

TEST(WalkContract, BadFpsIsInvalidArgument) {
  const Terrain t = flat_terrain();
  const double xs[] = {1.0, 1.6, 2.2};
  for (double fps : bad_fps) {
    auto m = walk(t, Body{}, xs, WalkOptions{fps});
    ASSERT_FALSE(m.ok()) << fps;
    EXPECT_EQ(m.error().kind, ErrorKind::invalid_argument) << fps;
    EXPECT_EQ(m.error().field, "fps") << fps;
    auto live = LiveWalker::start(t, Body{}, {}, Route{0.5, 3}, WalkOptions{fps});
    ASSERT_FALSE(live.ok()) << fps;
    EXPECT_EQ(live.error().field, "fps") << fps;
  }
  EXPECT_TRUE(walk(t, Body{}, xs, WalkOptions{1}).ok());
  EXPECT_TRUE(walk(t, Body{}, xs, WalkOptions{1000}).ok());
}

// MotionBuilder emits frames at k / fps until the piece ends: with fps 0, negative or NaN it would never end.
TEST(MotionBuilderContract, BadFpsIsInvalidArgumentNamingFps) {
  for (double fps : bad_fps) {
    auto b = MotionBuilder::create(Body{}, Foothold{1.0, 0.0}, fps);
    ASSERT_FALSE(b.ok()) << fps;
    EXPECT_EQ(b.error().kind, ErrorKind::invalid_argument) << fps;
    EXPECT_EQ(b.error().field, "fps") << fps;
  }
  const Terrain t = flat_terrain();
  for (double fps : {1.0, 30.0, 1000.0}) {
    auto b = MotionBuilder::create(Body{}, Foothold{1.0, 0.0}, fps);
    ASSERT_TRUE(b.ok()) << fps << ": " << b.error().message;
    auto step = synthesise_step(t, Body{}, {1.0, 0.0}, {1.6, 0.0});
    ASSERT_TRUE(step.ok()) << step.error().message;
    b->add_step(Body{}, *step);
    b->finish();
    EXPECT_GE(b->motion().frames.size(), 2u) << fps;
    EXPECT_EQ(b->motion().fps, fps);
    // After finish(): add_step and finish add nothing and return the frame count.
    const std::size_t frames = b->motion().frames.size(), footsteps = b->motion().footsteps.size();
    EXPECT_EQ(b->add_step(Body{}, *step), frames);
    EXPECT_EQ(b->finish(), frames);
    EXPECT_EQ(b->motion().frames.size(), frames);
    EXPECT_EQ(b->motion().footsteps.size(), footsteps);
  }
  EXPECT_STREQ(to_string(Foot::left), "left");
  EXPECT_STREQ(to_string(static_cast<Foot>(5)), "right");
}

TEST(WalkContract, BadFootholdListsAreInvalidArgument) {
  const Terrain t = flat_terrain();
  EXPECT_EQ(walk(t, Body{}, std::span<const double>{}).error().kind, ErrorKind::invalid_argument);
  const double one[] = {1.0};
  EXPECT_EQ(walk(t, Body{}, one).error().kind, ErrorKind::invalid_argument);
  const double backwards[] = {2.0, 1.4};
  EXPECT_EQ(walk(t, Body{}, backwards).error().kind, ErrorKind::invalid_argument);
  const double repeated[] = {1.0, 1.0};
  EXPECT_EQ(walk(t, Body{}, repeated).error().kind, ErrorKind::invalid_argument);
  for (double v : hostile_values) {
    const double bad[] = {1.0, v};
    auto m = walk(t, Body{}, bad);
    ASSERT_FALSE(m.ok()) << v;
    // Not finite or not ahead: invalid_argument; finite and ahead but off the terrain (1e308): not supported.
    EXPECT_EQ(m.error().kind,
              std::isfinite(v) && v > 1.0 ? ErrorKind::infeasible : ErrorKind::invalid_argument)
        << v;
    EXPECT_EQ(m.error().step, 1) << v;
  }
  Body body;
  body.geometry.thigh = nan_value;
  const double xs[] = {1.0, 1.6};
  EXPECT_EQ(walk(t, body, xs).error().kind, ErrorKind::invalid_argument);
}

TEST(WalkContract, UnsupportedFootholdNamesTheStepAndX) {
  const TerrainFeature features[] = {TerrainFeature::flat(2.0), TerrainFeature::gap(0.5),
                                     TerrainFeature::flat(2.0)};
  const Terrain t = *Terrain::from_features(features);
  const double xs[] = {1.0, 1.6, 2.25, 2.9};  // 2.25 is over the gap
  auto m = walk(t, Body{}, xs);
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().step, 2);
  EXPECT_DOUBLE_EQ(m.error().x, 2.25);
}

// ---------------------------------------------------------------------------------------------------------------
// Planner settings and routes (planner.hpp): validate() enforces each written rule.

TEST(PlannerContract, SettingsRules) {
  EXPECT_TRUE(validate(PlannerSettings{}).ok());
  auto refused = [](auto change) {
    PlannerSettings s;
    change(s);
    auto status = validate(s);
    if (status.ok()) return false;
    EXPECT_EQ(status.error().kind, ErrorKind::invalid_argument);
    EXPECT_FALSE(status.error().field.empty()) << status.error().message;
    return true;
  };
  EXPECT_TRUE(refused([](PlannerSettings& s) { s.lookahead = -1; }));
  EXPECT_TRUE(refused([](PlannerSettings& s) { s.lookahead = 7; }));
  EXPECT_TRUE(refused([](PlannerSettings& s) { s.lookahead = std::numeric_limits<int>::min(); }));
  EXPECT_TRUE(refused([](PlannerSettings& s) { s.resolution = 0; }));
  EXPECT_TRUE(refused([](PlannerSettings& s) { s.resolution = 0.004; }));
  EXPECT_TRUE(refused([](PlannerSettings& s) { s.resolution = 0.21; }));
  EXPECT_TRUE(refused([](PlannerSettings& s) { s.node_budget = 0; }));
  EXPECT_TRUE(refused([](PlannerSettings& s) { s.time_budget = 0; }));
  EXPECT_TRUE(refused([](PlannerSettings& s) { s.time_budget = -1; }));
  EXPECT_TRUE(refused([](PlannerSettings& s) { s.time_budget = 3601; }));
  for (double v : hostile_values) {
    EXPECT_TRUE(refused([v](PlannerSettings& s) { s.resolution = v; })) << v;
    EXPECT_TRUE(refused([v](PlannerSettings& s) { s.time_budget = v; })) << v;
    if (v == 1e308) continue;  // a finite weight >= 0, however large, is allowed (tested below)
    EXPECT_TRUE(refused([v](PlannerSettings& s) { s.weights.per_step = v; })) << v;
    EXPECT_TRUE(refused([v](PlannerSettings& s) { s.weights.length_deviation = v; })) << v;
    EXPECT_TRUE(refused([v](PlannerSettings& s) { s.weights.climb = v; })) << v;
    EXPECT_TRUE(refused([v](PlannerSettings& s) { s.weights.drop = v; })) << v;
  }
  EXPECT_TRUE(refused([](PlannerSettings& s) { s.weights.climb = -1; }));
  // The edges of the documented ranges are allowed.
  EXPECT_FALSE(refused([](PlannerSettings& s) { s.lookahead = 0; }));
  EXPECT_FALSE(refused([](PlannerSettings& s) { s.lookahead = 6; }));
  EXPECT_FALSE(refused([](PlannerSettings& s) { s.resolution = 0.005; }));
  EXPECT_FALSE(refused([](PlannerSettings& s) { s.node_budget = 1; }));
  EXPECT_FALSE(refused([](PlannerSettings& s) { s.time_budget = 3600; }));
}

TEST(PlannerContract, HugeWeightsPlanWithoutOverflowTrouble) {
  // Costs of 1e308 per step overflow to infinity when added up; the optimal search must still end, either
  // with a plan or saying why not.
  const TerrainFeature features[] = {TerrainFeature::flat(1.5), TerrainFeature::step(0.1),
                                     TerrainFeature::flat(1.5)};
  const Terrain t = *Terrain::from_features(features);
  PlannerSettings s;
  s.search = Search::optimal;
  s.weights = {1e308, 1e308, 1e308, 1e308};
  auto plan = plan_route(t, Body{}, s, Route{0.3, 2.7});
  if (!plan.ok()) {
    EXPECT_EQ(plan.error().kind, ErrorKind::no_plan);
    EXPECT_FALSE(plan.error().message.empty());
  }
}

TEST(PlannerContract, InvalidSearchEnumIsRefused) {
  const Terrain t = flat_terrain();
  for (int search : {7, -1, 2}) {
    PlannerSettings s;
    s.search = static_cast<Search>(search);
    const Status status = validate(s);
    ASSERT_FALSE(status.ok()) << "search = " << search << " was accepted";
    EXPECT_EQ(status.error().kind, ErrorKind::invalid_argument);
    EXPECT_EQ(status.error().field, "search");
    EXPECT_NE(status.error().message.find(std::to_string(search)), std::string::npos)
        << status.error().message;
    EXPECT_EQ(plan_route(t, Body{}, s, Route{0.5, 3}).error().kind, ErrorKind::invalid_argument);
    EXPECT_EQ(LiveWalker::start(t, Body{}, s, Route{0.5, 3}).error().field, "search");
  }
}

TEST(PlannerContract, RouteRules) {
  EXPECT_TRUE(validate(Route{0, 1}).ok());
  for (double v : hostile_values) {
    EXPECT_FALSE(validate(Route{v, 1}).ok()) << v;
    EXPECT_FALSE(validate(Route{0, v}).ok()) << v;
  }
  EXPECT_FALSE(validate(Route{0, max_terrain_extent * 2}).ok());
}

TEST(PlannerContract, PlanRouteRefusesBadArguments) {
  const Terrain t = flat_terrain();
  PlannerSettings bad_settings;
  bad_settings.node_budget = 0;
  EXPECT_EQ(plan_route(t, Body{}, bad_settings, Route{0.5, 3}).error().kind, ErrorKind::invalid_argument);
  EXPECT_EQ(plan_route(t, Body{}, {}, Route{nan_value, 3}).error().kind, ErrorKind::invalid_argument);
  EXPECT_EQ(plan_route(t, Body{}, {}, Route{0.5, inf_value}).error().kind, ErrorKind::invalid_argument);
  Body bad_body;
  bad_body.gait.speed = -1;
  EXPECT_EQ(plan_route(t, bad_body, {}, Route{0.5, 3}).error().kind, ErrorKind::invalid_argument);
  // No foot can stand at the start: off the terrain, or over a gap.
  EXPECT_EQ(plan_route(t, Body{}, {}, Route{-3, 3}).error().kind, ErrorKind::invalid_argument);
  const TerrainFeature gap[] = {TerrainFeature::flat(1), TerrainFeature::gap(1), TerrainFeature::flat(2)};
  EXPECT_EQ(plan_route(*Terrain::from_features(gap), Body{}, {}, Route{1.5, 3.5}).error().kind,
            ErrorKind::invalid_argument);
}

TEST(PlannerContract, GoalAtOrBehindTheStartHasNoSteps) {
  const Terrain t = flat_terrain();
  for (double to : {3.0, 2.0, 0.5}) {
    auto plan = plan_route(t, Body{}, {}, Route{3.0, to});
    ASSERT_TRUE(plan.ok()) << to << ": " << plan.error().message;
    EXPECT_EQ(plan->footholds.size(), 1u) << to;
  }
}

TEST(PlannerContract, CacheMadeForAnotherRouteIsRefused) {
  const Terrain t = flat_terrain();
  StepCache cache(t, Body{}, 1.0, 0.02);
  EXPECT_EQ(plan_route(t, Body{}, {}, Route{0.5, 3}, cache).error().kind, ErrorKind::invalid_argument);
  StepCache other_resolution(t, Body{}, 0.5, 0.05);
  EXPECT_EQ(plan_route(t, Body{}, {}, Route{0.5, 3}, other_resolution).error().kind,
            ErrorKind::invalid_argument);
  StepCache fits(t, Body{}, 0.5, 0.02);
  EXPECT_TRUE(plan_route(t, Body{}, {}, Route{0.5, 3}, fits).ok());
}

// rebind keeps the known steps exactly when the new body differs only in what synthesise_step does not read
// (the gait's speed and step_length, the joint speed limit) and forgets them on any other change.
TEST(PlannerContract, RebindKeepsStepsOnlyForTimingAndPreferredLength) {
  const Terrain t = flat_terrain();
  using Change = void (*)(Body&);
  const std::pair<const char*, Change> kept[] = {
      {"speed", [](Body& b) { b.gait.speed = 0.8; }},
      {"step_length", [](Body& b) { b.gait.step_length = 0.5; }},
      {"max_joint_speed", [](Body& b) { b.limits.max_joint_speed = 100 * degrees; }},
  };
  const std::pair<const char*, Change> forgotten[] = {
      {"thigh", [](Body& b) { b.geometry.thigh = 0.43; }},
      {"shank", [](Body& b) { b.geometry.shank = 0.43; }},
      {"ankle_height", [](Body& b) { b.geometry.ankle_height = 0.07; }},
      {"heel_length", [](Body& b) { b.geometry.heel_length = 0.06; }},
      {"toe_length", [](Body& b) { b.geometry.toe_length = 0.18; }},
      {"hip_width", [](Body& b) { b.geometry.hip_width = 0.2; }},
      {"hip", [](Body& b) { b.limits.hip.max = 90 * degrees; }},
      {"knee", [](Body& b) { b.limits.knee.max = 130 * degrees; }},
      {"ankle", [](Body& b) { b.limits.ankle.min = -35 * degrees; }},
      {"max_heel_rise", [](Body& b) { b.limits.max_heel_rise = 45 * degrees; }},
      {"lift_height", [](Body& b) { b.gait.lift_height = 0.04; }},
      {"clearance", [](Body& b) { b.gait.clearance = 0.03; }},
      {"edge_margin", [](Body& b) { b.gait.edge_margin = 0.01; }},
  };
  auto known_after = [&](Change change) {
    StepCache cache(t, Body{}, 0.5, 0.02);
    EXPECT_TRUE(cache.feasible(0, 30));
    EXPECT_EQ(cache.known_steps(), 1u);
    Body body;
    change(body);
    cache.rebind(body);
    return cache.known_steps();
  };
  for (const auto& [name, change] : kept) EXPECT_EQ(known_after(change), 1u) << name;
  for (const auto& [name, change] : forgotten) EXPECT_EQ(known_after(change), 0u) << name;
}

// ---------------------------------------------------------------------------------------------------------------
// Budgets (planner.hpp, "Budgets"): every planning call stops after node_budget nodes or time_budget seconds
// with no_plan saying which ran out; so planning always ends.

TEST(PlannerBudget, OneNodeEndsAtOnceSayingSo) {
  const Terrain t = flat_terrain();
  for (Search search : {Search::paper, Search::optimal}) {
    PlannerSettings s;
    s.search = search;
    s.node_budget = 1;
    auto plan = plan_route(t, Body{}, s, Route{0.5, 5});
    ASSERT_FALSE(plan.ok()) << to_string(search);
    EXPECT_EQ(plan.error().kind, ErrorKind::no_plan);
    EXPECT_NE(plan.error().message.find("node budget"), std::string::npos) << plan.error().message;
    EXPECT_TRUE(std::isfinite(plan.error().x)) << plan.error().message;
  }
}

TEST(PlannerBudget, NodeBudgetEndsAnExplodingSearch) {
  // The paper planner six steps ahead without reuse just before a wall: no six steps fit before it, and the
  // depth-first search, with tens of candidates per level, takes long to find that out; a small budget ends
  // it at the first call, saying so.
  const Terrain t = walled_terrain(1.0);
  PlannerSettings s;
  s.lookahead = 6;
  s.reuse_feasibility = false;
  s.node_budget = 20;
  s.time_budget = 3600;
  const auto start = std::chrono::steady_clock::now();
  auto plan = plan_route(t, Body{}, s, Route{0.3, 3.5});
  const double seconds = seconds_since(start);
  ASSERT_FALSE(plan.ok());
  EXPECT_EQ(plan.error().kind, ErrorKind::no_plan);
  EXPECT_NE(plan.error().message.find("node budget"), std::string::npos) << plan.error().message;
  EXPECT_LT(seconds, 60 * time_scale());
  EXPECT_LE(plan.error().x, 1.0) << plan.error().message;
  EXPECT_GE(plan.error().x, 0.3) << plan.error().message;
}

TEST(PlannerBudget, ExhaustedSearchEndsWithoutTheBudget) {
  // The same search with a budget large enough: it ends by itself, having tried everything.
  const Terrain t = walled_terrain(1.0);
  PlannerSettings s;
  s.lookahead = 6;
  s.node_budget = 1'000'000;
  auto plan = plan_route(t, Body{}, s, Route{0.3, 3.5});
  ASSERT_FALSE(plan.ok());
  EXPECT_EQ(plan.error().kind, ErrorKind::no_plan);
  EXPECT_LE(plan.error().x, 1.0) << plan.error().message;
}

TEST(PlannerBudget, TimeBudgetEndsTheSearch) {
  const Terrain t = walled_terrain(1.0);
  PlannerSettings s;
  s.lookahead = 6;
  s.reuse_feasibility = false;
  s.node_budget = std::numeric_limits<std::size_t>::max();
  s.time_budget = 0.3;
  const auto start = std::chrono::steady_clock::now();
  auto plan = plan_route(t, Body{}, s, Route{0.3, 3.5});
  const double seconds = seconds_since(start);
  ASSERT_FALSE(plan.ok());
  EXPECT_EQ(plan.error().kind, ErrorKind::no_plan);
  EXPECT_NE(plan.error().message.find("time budget"), std::string::npos) << plan.error().message;
  ASSERT_LT(seconds, 120 * time_scale()) << plan.error().message;
  EXPECT_LT(seconds, 0.3 + 1.0 * time_scale()) << plan.error().message;
}

// The longest single synthesise_step over the steps a search from `from` towards the wall of walled_terrain
// tries: the planner's unit of work between two readings of its clock. The smallest of three rounds, so a
// round in which the process was descheduled does not count.
double longest_step_synthesis(const Terrain& t, double from, double to) {
  const Body body;
  const StepRange range = step_range(body);
  double least_longest = inf_value;
  for (int round = 0; round < 3; ++round) {
    double longest = 0;
    for (double a = from; a <= to; a += 0.1) {
      for (double length = range.min; length <= range.max; length += 0.06) {
        const auto ha = foothold_at(t, body, a), hb = foothold_at(t, body, a + length);
        if (!ha || !hb) continue;
        const auto start = std::chrono::steady_clock::now();
        (void)synthesise_step(t, body, *ha, *hb);
        longest = std::max(longest, seconds_since(start));
      }
    }
    least_longest = std::min(least_longest, longest);
  }
  return least_longest;
}

// planner.hpp, Budgets: the clock is read at every node and after every step synthesis, so a time budget is
// overrun by about one step synthesis at most, however many candidates a node has. Measured with a 1 ms
// budget on a search that needs far longer (six steps ahead to a wall, nothing reused); the bound is two of
// the longest syntheses measured here (so it does not depend on the machine's speed) plus 2 ms for the rest
// of the call (scaled in slow builds). The median of five runs, so one descheduled run does not fail it.
TEST(PlannerBudget, OneMillisecondBudgetIsOverrunByAtMostAboutOneStepSynthesis) {
  const Terrain t = walled_terrain(1.0);
  const double longest = longest_step_synthesis(t, 0.3, 1.0);
  for (Search search : {Search::paper, Search::optimal}) {
    PlannerSettings s;
    s.search = search;
    s.lookahead = 6;
    s.reuse_feasibility = false;
    s.node_budget = std::numeric_limits<std::size_t>::max();
    s.time_budget = 1e-3;
    std::vector<double> overruns;
    for (int run = 0; run < 5; ++run) {
      const auto start = std::chrono::steady_clock::now();
      auto plan = plan_route(t, Body{}, s, Route{0.3, 3.5});
      const double seconds = seconds_since(start);
      ASSERT_FALSE(plan.ok()) << to_string(search);
      EXPECT_EQ(plan.error().kind, ErrorKind::no_plan);
      EXPECT_NE(plan.error().message.find("time budget"), std::string::npos) << plan.error().message;
      overruns.push_back(seconds - s.time_budget);
    }
    std::sort(overruns.begin(), overruns.end());
    const double median = overruns[2], bound = 2 * longest + 2e-3 * time_scale();
    std::printf(
        "%s: 1 ms budget overrun by %.3f ms (median of 5; worst %.3f ms); longest step synthesis "
        "%.3f ms; bound %.3f ms\n",
        to_string(search), median * 1e3, overruns.back() * 1e3, longest * 1e3, bound * 1e3);
    EXPECT_LE(median, bound) << to_string(search) << ": a 1 ms budget took " << (median + 1e-3) * 1e3
                             << " ms; the longest step synthesis is " << longest * 1e3 << " ms";
  }
}

TEST(PlannerBudget, OptimalSearchEndsWithoutABudgetOnABlockedRoute) {
  // "The optimal search only considers footholds from route.from to one longest step beyond the goal, so it
  // ends even with an unlimited budget."
  const Terrain t = walled_terrain(1.5);
  PlannerSettings s;
  s.search = Search::optimal;
  s.node_budget = std::numeric_limits<std::size_t>::max();
  s.time_budget = 3600;
  const auto start = std::chrono::steady_clock::now();
  auto plan = plan_route(t, Body{}, s, Route{0.3, 3.5});
  ASSERT_FALSE(plan.ok());
  EXPECT_EQ(plan.error().kind, ErrorKind::no_plan);
  EXPECT_LT(seconds_since(start), 120 * time_scale());
  EXPECT_LE(plan.error().x, 1.5) << plan.error().message;
}

// ---------------------------------------------------------------------------------------------------------------
// The live walker and walk_route (planner.hpp).

TEST(LiveWalkerContract, BadStartIsRefused) {
  const Terrain t = flat_terrain();
  EXPECT_FALSE(LiveWalker::start(t, Body{}, {}, Route{nan_value, 3}).ok());
  PlannerSettings s;
  s.time_budget = 0;
  EXPECT_FALSE(LiveWalker::start(t, Body{}, s, Route{0.5, 3}).ok());
  EXPECT_FALSE(LiveWalker::start(t, Body{}, {}, Route{0.5, 3}, WalkOptions{0}).ok());
}

TEST(LiveWalkerContract, BadCommandsAreRefusedAndQueueNothing) {
  const Terrain t = flat_terrain();
  auto walker = LiveWalker::start(t, Body{}, {}, Route{0.5, 4});
  ASSERT_TRUE(walker.ok()) << walker.error().message;
  for (double v : hostile_values) {
    WalkInput speed{0.0, v, {}, {}, {}}, step{0.0, {}, v, {}, {}}, lift{0.0, {}, {}, v, {}},
        goal{0.0, {}, {}, {}, v};
    EXPECT_FALSE(walker->command(speed).ok()) << v;
    EXPECT_FALSE(walker->command(step).ok()) << v;
    EXPECT_FALSE(walker->command(lift).ok()) << v;
    EXPECT_FALSE(walker->command(goal).ok()) << v;
  }
  WalkInput zero_speed{0.0, 0.0, {}, {}, {}};
  EXPECT_FALSE(walker->command(zero_speed).ok());
  // Nothing was queued: the walk goes on with the body it started with.
  auto first = walker->next_step();
  ASSERT_TRUE(first.ok()) << first.error().message;
  EXPECT_DOUBLE_EQ(walker->body().gait.speed, Body{}.gait.speed);
}

TEST(LiveWalkerContract, AfterTheEndNextStepDoesNotCrash) {
  const Terrain t = flat_terrain();
  auto walker = LiveWalker::start(t, Body{}, {}, Route{0.5, 2});
  ASSERT_TRUE(walker.ok());
  int calls = 0;
  while (!walker->done() && calls < 100) {
    ASSERT_TRUE(walker->next_step().ok());
    ++calls;
  }
  ASSERT_TRUE(walker->done());
  const std::size_t frames = walker->motion().frames.size();
  for (int i = 0; i < 3; ++i) {
    auto more = walker->next_step();  // not documented: must not crash, nor add frames
    if (more.ok()) {
      EXPECT_TRUE(more->finished);
    }
  }
  EXPECT_EQ(walker->motion().frames.size(), frames);
}

TEST(WalkRouteContract, NonFiniteInputsAreRefused) {
  const Terrain t = flat_terrain();
  for (double v : hostile_values) {
    std::vector<WalkInput> inputs = {WalkInput{1.0, v, {}, {}, {}}};
    auto m = walk_route(t, Body{}, {}, Route{0.5, 4}, inputs);
    ASSERT_FALSE(m.ok()) << v;
    EXPECT_EQ(m.error().kind, ErrorKind::invalid_argument) << v;
  }
}

// ---------------------------------------------------------------------------------------------------------------
// Determinism: the same arguments give the same walk, value for value.

TEST(Determinism, SameArgumentsSameWalk) {
  const TerrainFeature features[] = {TerrainFeature::flat(2), TerrainFeature::stairs(3, 0.15, 0.32),
                                     TerrainFeature::flat(1.5), TerrainFeature::block(0.1, 0.1),
                                     TerrainFeature::flat(1.5)};
  const Terrain t = *Terrain::from_features(features);
  for (Search search : {Search::paper, Search::optimal}) {
    PlannerSettings s;
    s.search = search;
    s.time_budget = 3600;  // a time budget makes the plan depend on the machine's speed; nodes do not
    const std::vector<WalkInput> inputs = {WalkInput{1.5, 1.0, {}, {}, {}}};
    auto a = walk_route(t, Body{}, s, Route{0.3, 5.4}, inputs);
    auto b = walk_route(t, Body{}, s, Route{0.3, 5.4}, inputs);
    ASSERT_TRUE(a.ok() && b.ok()) << to_string(search) << ": " << (a.ok() ? b : a).error().message;
    ASSERT_EQ(a->frames.size(), b->frames.size());
    ASSERT_EQ(a->footsteps.size(), b->footsteps.size());
    for (std::size_t i = 0; i < a->frames.size(); ++i) {
      const Frame &x = a->frames[i], &y = b->frames[i];
      ASSERT_TRUE(x.time == y.time && x.pelvis == y.pelvis && x.left.hip == y.left.hip &&
                  x.left.knee == y.left.knee && x.left.ankle == y.left.ankle && x.right.hip == y.right.hip &&
                  x.right.knee == y.right.knee && x.right.ankle == y.right.ankle)
          << to_string(search) << ": frame " << i << " differs";
    }
    for (std::size_t i = 0; i < a->footsteps.size(); ++i) {
      EXPECT_EQ(a->footsteps[i].hold.x, b->footsteps[i].hold.x);
    }
  }
}

}  // namespace
