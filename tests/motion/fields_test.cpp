// The field tables (fields.hpp): every row names its own member, unique names and attributes, a doc; the
// defaults satisfy every row; Body::broken_rules and validate(PlannerSettings) enforce each row's range
// (just inside each end accepted, just outside refused, naming the row's field), ranges that depend on
// other fields included; non-finite numbers and unknown choices are refused.
#include "stride/fields.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <set>
#include <span>
#include <string>

namespace stride {
namespace {

template <class S>
void expect_rows_reach_their_own_members(std::span<const Field<S>> table) {
  std::set<std::string> names, attributes;
  for (const Field<S>& row : table) {
    EXPECT_TRUE(names.insert(row.name).second) << "two rows named " << row.name;
    EXPECT_TRUE(attributes.insert(row.attribute).second) << "two rows with attribute " << row.attribute;
    EXPECT_FALSE(std::string(row.doc).empty()) << row.name;
    EXPECT_EQ(row.kind == FieldKind::choice, !row.choices.empty()) << row.name;
    S changed{};
    row.member.set(changed, row.member.get(changed) == 0 ? 1 : 0);
    for (const Field<S>& other : table) {
      const bool same = other.member.get(changed) == other.member.get(S{});
      EXPECT_EQ(same, &other != &row) << "setting " << row.name << " changed " << other.name;
    }
  }
}

TEST(FieldTables, EveryRowReachesItsOwnMember) {
  expect_rows_reach_their_own_members<Body>(body_fields);
  expect_rows_reach_their_own_members<PlannerSettings>(planner_fields);
  expect_rows_reach_their_own_members<CostWeights>(cost_weight_fields);
  expect_rows_reach_their_own_members<WalkOptions>(walk_fields);
}

TEST(FieldTables, DefaultsSatisfyEveryRow) {
  EXPECT_TRUE(check_fields<Body>(body_fields, Body{}).empty());
  EXPECT_TRUE(check_fields<PlannerSettings>(planner_fields, PlannerSettings{}).empty());
  EXPECT_TRUE(check_fields<CostWeights>(cost_weight_fields, CostWeights{}).empty());
  EXPECT_TRUE(check_fields<WalkOptions>(walk_fields, WalkOptions{}).empty());
}

// `refusal(s)`: the field the struct's own check names, or "" when it accepts.
template <class S>
void expect_ranges_enforced(std::span<const Field<S>> table,
                            const std::function<std::string(const S&)>& refusal, const std::string& prefix) {
  for (const Field<S>& row : table) {
    if (row.kind != FieldKind::number && row.kind != FieldKind::integer) continue;
    const Range range = effective_range(row, S{});
    const auto refused_as = [&](double value) {
      S s{};
      row.member.set(s, value);
      return refusal(s);
    };
    const std::string field = prefix + row.name;
    const bool whole = row.kind == FieldKind::integer;
    for (const auto& [bound, outward] : {std::pair{range.min, -1.0}, std::pair{range.max, 1.0}}) {
      if (!std::isfinite(bound.value)) continue;
      const double step = whole ? 1 : 1e-9 * std::max(1.0, std::abs(bound.value));
      const double inside = bound.closed ? bound.value : bound.value - outward * step;
      const double outside = bound.closed ? bound.value + outward * step : bound.value;
      EXPECT_EQ(refused_as(inside), "") << field << " = " << inside;
      EXPECT_EQ(refused_as(outside), field) << field << " = " << outside;
    }
    if (!whole) {
      EXPECT_EQ(refused_as(std::nan("")), field) << field;
      EXPECT_EQ(refused_as(INFINITY), field) << field;
    }
  }
}

TEST(FieldTables, BodyRulesAreTheRowsRanges) {
  expect_ranges_enforced<Body>(
      body_fields,
      [](const Body& b) {
        const auto errors = b.broken_rules();
        return errors.empty() ? std::string() : errors.front().field;
      },
      "body.");
  // A range that depends on other fields follows them: step_length <= 1.6 leg length.
  Body tall;
  tall.geometry.thigh = tall.geometry.shank = 1.0;
  tall.gait.step_length = 3.1;
  EXPECT_TRUE(tall.broken_rules().empty());
  tall.gait.step_length = 3.3;
  ASSERT_EQ(tall.broken_rules().size(), 1u);
  EXPECT_EQ(tall.broken_rules()[0].message,
            "body step_length is 3.3 m; it must be in [0.1, 3.2] m, the upper bound being 1.6 leg length");
  // hip_max > hip_min: both 0 is refused, naming hip_max.
  Body stiff;
  stiff.limits.hip = {0, 0};
  ASSERT_EQ(stiff.broken_rules().size(), 1u);
  EXPECT_EQ(stiff.broken_rules()[0].field, "body.hip_max");
}

TEST(FieldTables, PlannerRulesAreTheRowsRanges) {
  const auto field_of = [](const PlannerSettings& s) {
    const Status status = validate(s);
    return status.ok() ? std::string() : status.error().field;
  };
  expect_ranges_enforced<PlannerSettings>(planner_fields, field_of, "");
  expect_ranges_enforced<CostWeights>(
      cost_weight_fields,
      [&](const CostWeights& w) {
        PlannerSettings s;
        s.weights = w;
        return field_of(s);
      },
      "weights.");
}

TEST(FieldTables, ChoicesOutsideTheEnumAreRefused) {
  const Field<PlannerSettings>& search = planner_fields[0];
  PlannerSettings s;
  search.member.set(s, 2);
  ASSERT_TRUE(check_field(search, s).has_value());
  EXPECT_EQ(what_is_wrong(*check_field(search, s), false), "is 2; it must be one of paper, optimal");
  EXPECT_EQ(choice_value(search, "optimal"), 1.0);
  EXPECT_EQ(choice_value(search, "greedy"), std::nullopt);
  EXPECT_STREQ(choice_name(walk_fields[1], 1), "paper");
  EXPECT_EQ(choice_name(walk_fields[1], 2), nullptr);
}

TEST(FieldTables, UnitsAndRangesInWords) {
  EXPECT_DOUBLE_EQ(to_file_units(Unit::radian, 90 * degrees), 90);
  EXPECT_DOUBLE_EQ(from_file_units(Unit::radian_per_second, 250), 250 * degrees);
  EXPECT_DOUBLE_EQ(to_file_units(Unit::metre, 0.3), 0.3);
  EXPECT_STREQ(file_unit_name(Unit::radian_per_second), "deg/s");
  EXPECT_STREQ(engine_unit_name(Unit::radian_per_second), "rad/s");
  const Field<Body>& knee = *find_field<Body>(body_fields, "kneeMax");
  EXPECT_EQ(range_doc(knee), "in (0, 170] deg");
  EXPECT_EQ(range_doc(*find_field<Body>(body_fields, "knee_min")), "must be 0 deg");
  EXPECT_EQ(range_doc(*find_field<Body>(body_fields, "step_length")),
            "at least 0.1 m or auto, at most 1.6 leg length");
  EXPECT_EQ(range_doc(*find_field<PlannerSettings>(planner_fields, "lookahead")), "in [1, 6] or auto");
  EXPECT_EQ(range_doc(*find_field<PlannerSettings>(planner_fields, "time_budget")), "in (0, 3600] s");
}

}  // namespace
}  // namespace stride
