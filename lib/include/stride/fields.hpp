#pragma once
// One description per settings field: a table per settings struct (Body, PlannerSettings, CostWeights,
// WalkOptions) whose rows name each field (its member), its world-file attribute, its unit, its range and
// a one-line doc. Everything else follows from the rows:
//   Body::broken_rules / validate(PlannerSettings)   the ranges (check_fields below)
//   the world reader and writer (x3d/world/)         attribute names, file units (deg for rad), defaults
//   worlds/world.xsd                                 generated: tools/embed-world-schema.sh
//   the stride command's overrides (tools/src/)      --speed, --step-length, --fps, ... help and checks
//   error messages                                   "body.<name>" in the engine, the attribute in files
//
// Adding a field is one row plus its use. For a new gait preference, say `stance_ratio` in
// GaitPreferences (a plain double with its default, e.g. `double stance_ratio = 0.6;`):
//
//   {.name = "stance_ratio",
//    .attribute = "stanceRatio",
//    .member = member<&Body::gait, &GaitPreferences::stance_ratio>,
//    .unit = Unit::ratio,
//    .min = open_bound(0),
//    .max = open_bound(1),
//    .doc = "stance share of a gait cycle"},
//
// in body_fields below; the world file then reads and writes <body stanceRatio="...">, the schema gets
// the attribute after tools/embed-world-schema.sh, and Body::validate() checks the range. A field's
// default is its struct's own default member initializer (read from a default-made struct, never written
// twice).
//
// Ranges: `min` and `max` are constant bounds, each closed ([ ], the bound itself allowed) or open (( ));
// an absent bound is an infinite one. A row may add one bound that depends on other fields (`rule`: e.g.
// step_length <= 1.6 leg length); the range a value must be in is the tighter of the two (effective_range).
// Non-finite numbers are always refused.

#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "stride/body.hpp"
#include "stride/motion.hpp"
#include "stride/planner.hpp"

namespace stride {

// Engine units and how world files and the command line show them: radians as degrees, rad/s as deg/s,
// everything else as it is.
enum class Unit {
  metre,              // m
  second,             // s
  metre_per_second,   // m/s
  radian,             // rad, deg in files
  radian_per_second,  // rad/s, deg/s in files
  degree,             // deg (a field the engine keeps in degrees)
  frames_per_second,  // frames/s
  count,              // a whole number of things (steps, risers, nodes)
  weight,             // dimensionless, per unit named in the doc
  ratio,              // dimensionless
  none,               // a choice, a flag or a text
};
const char* engine_unit_name(Unit unit);  // "m", "rad", "deg/s"...; "" for count, weight, ratio and none
const char* file_unit_name(Unit unit);    // the same as files show it: "deg" for radian
double to_file_units(Unit unit, double engine_value);  // radians -> degrees, else the value itself
double from_file_units(Unit unit, double file_value);

// What a field holds: a number (double), a whole number (int, std::size_t), one of named values (an enum:
// `choices` names them in the enum's order), a flag (bool) or a text (std::string).
enum class FieldKind { number, integer, choice, flag, text };

struct Bound {
  double value = 0;
  bool closed = true;  // [value rather than (value
};
inline constexpr Bound closed_bound(double value) { return {value, true}; }
inline constexpr Bound open_bound(double value) { return {value, false}; }
inline constexpr Bound no_lower_bound{-std::numeric_limits<double>::infinity(), false};
inline constexpr Bound no_upper_bound{std::numeric_limits<double>::infinity(), false};

// How a row reads and writes its member in a struct S: as a double (numbers, whole numbers, an enum's
// value, a flag as 0 or 1) or, for a text, as a string. Made by `member<...>` below.
template <class S>
struct Member {
  double (*get)(const S&) = nullptr;
  void (*set)(S&, double) = nullptr;
  const std::string& (*text)(const S&) = nullptr;  // text fields only
  void (*set_text)(S&, const std::string&) = nullptr;
};

namespace field_detail {
template <class M>
struct MemberOf;
template <class S, class T>
struct MemberOf<T S::*> {
  using Struct = S;
};
// The struct the first member pointer belongs to.
template <auto first, auto... rest>
struct Root {
  using type = typename MemberOf<decltype(first)>::Struct;
};

template <auto... path>
struct Access {
  template <class S>
  static decltype(auto) of(S& s) {
    return (s.*....*path);
  }
  template <class S>
  static double get(const S& s) {
    const auto& m = of(s);
    using T = std::remove_cvref_t<decltype(m)>;
    if constexpr (std::is_enum_v<T>) {
      return static_cast<double>(static_cast<std::underlying_type_t<T>>(m));
    } else {
      return static_cast<double>(m);
    }
  }
  template <class S>
  static void set(S& s, double value) {
    auto& m = of(s);
    using T = std::remove_cvref_t<decltype(m)>;
    if constexpr (std::is_same_v<T, bool>) {
      m = value != 0;
    } else if constexpr (std::is_enum_v<T>) {
      m = static_cast<T>(static_cast<std::underlying_type_t<T>>(value));
    } else {
      m = static_cast<T>(value);
    }
  }
  template <class S>
  static const std::string& text(const S& s) {
    return of(s);
  }
  template <class S>
  static void set_text(S& s, const std::string& value) {
    of(s) = value;
  }
};

template <auto... path>
constexpr auto make_member() {
  using S = typename Root<path...>::type;
  using A = Access<path...>;
  using T = std::remove_cvref_t<decltype(A::of(std::declval<S&>()))>;
  Member<S> m;
  if constexpr (std::is_same_v<T, std::string>) {
    m.text = &A::template text<S>;
    m.set_text = &A::template set_text<S>;
  } else {
    m.get = &A::template get<S>;
    m.set = &A::template set<S>;
  }
  return m;
}
}  // namespace field_detail

// member<&S::a>, member<&S::a, &A::b>: the member s.a (or s.a.b) of a struct S.
template <auto... path>
inline constexpr auto member = field_detail::make_member<path...>();

// A bound that depends on other fields of the struct: factor * of(s), e.g. 1.6 * leg length.
template <class S>
struct Rule {
  enum class Side { none, min, max };
  Side side = Side::none;
  double factor = 1;
  bool closed = true;
  double (*of)(const S&) = nullptr;
  const char* text = "";  // the bound in words, for messages and the schema ("1.6 leg length")
};

template <class S>
struct Field {
  const char* name = "";       // the C++ name, in engine messages ("body.thigh"): "hip_min" for hip.min
  const char* attribute = "";  // the world-file attribute ("ankleHeight")
  Member<S> member{};
  FieldKind kind = FieldKind::number;
  Unit unit = Unit::none;
  Bound min = no_lower_bound, max = no_upper_bound;  // in engine units
  Rule<S> rule{};
  const char* doc = "";                    // one line, what the field is
  std::span<const char* const> choices{};  // FieldKind::choice: the names of the enum's values, in order
  // FieldKind::integer or number: 0 is written as this word ("auto") and is valid whatever the range says;
  // the number 0 itself is not (files and the command line write the word).
  const char* zero_name = nullptr;
};

// The range a value of the row must be in, given the struct's other fields (constant bounds and the rule,
// the tighter of them; a rule whose quantity is not finite is left out: that field is reported itself).
struct Range {
  Bound min = no_lower_bound, max = no_upper_bound;
  const char* rule_text = nullptr;  // set when the rule gave the bound that is in force
  bool rule_is_max = false;         // and which one it gave
  bool contains(double value) const {
    return (value > min.value || (min.closed && value == min.value)) &&
           (value < max.value || (max.closed && value == max.value));
  }
};
template <class S>
Range effective_range(const Field<S>& row, const S& s) {
  Range range{row.min, row.max};
  using Side = typename Rule<S>::Side;
  if (row.rule.side == Side::none) return range;
  const Bound bound{row.rule.factor * row.rule.of(s), row.rule.closed};
  if (!std::isfinite(bound.value)) return range;
  Bound& side = row.rule.side == Side::min ? range.min : range.max;
  const bool tighter = row.rule.side == Side::min ? bound.value > side.value : bound.value < side.value;
  if (tighter || (bound.value == side.value && !bound.closed)) {
    side = bound;
    range.rule_text = row.rule.text;
    range.rule_is_max = row.rule.side == Side::max;
  }
  return range;
}

// A value the row refuses: not finite, out of its range, not a whole number, or not one of the choices.
template <class S>
struct BrokenField {
  const Field<S>* row = nullptr;
  double value = 0;  // engine units
  Range range;
};

template <class S>
std::optional<BrokenField<S>> check_field(const Field<S>& row, const S& s) {
  if (row.kind == FieldKind::text || row.kind == FieldKind::flag) return std::nullopt;
  const double value = row.member.get(s);
  if (row.zero_name && value == 0) return std::nullopt;  // the word: "auto"
  Range range = effective_range(row, s);
  if (row.kind == FieldKind::choice) range = {closed_bound(0), closed_bound(double(row.choices.size()) - 1)};
  const bool whole = row.kind == FieldKind::number || std::floor(value) == value;
  if (std::isfinite(value) && whole && range.contains(value)) return std::nullopt;
  return BrokenField<S>{&row, value, range};
}

// Every broken row, in the table's order.
template <class S>
std::vector<BrokenField<S>> check_fields(std::span<const Field<S>> table, const S& s) {
  std::vector<BrokenField<S>> broken;
  for (const Field<S>& row : table) {
    if (auto b = check_field(row, s)) broken.push_back(*b);
  }
  return broken;
}

// "paper, optimal": a choice's names joined by `separator`.
std::string choices_text(std::span<const char* const> choices, const char* separator = ", ");
// A number as messages show it: 6 significant digits ("0.425", "170", "-1").
std::string message_number(double value);
// "in [0.1, 2] m", "in (0, 170] deg", "at least 0", "0": the range in engine units or (`in_file_units`)
// as files show them, with the rule that gave a bound, if one did ("in [0.1, 1.3536] m, the upper bound
// being 1.6 leg length").
std::string range_text(const Range& range, Unit unit, bool in_file_units);
// What is wrong with a value of a field of `kind`: "must be a finite number", "is 3 m; it must be in [0.1,
// 2] m", "is 1.5; it must be a whole number in [0, 6]", "is 7; it must be one of paper, optimal".
std::string what_is_wrong(FieldKind kind, Unit unit, std::span<const char* const> choices, double value,
                          const Range& range, bool in_file_units);
template <class S>
std::string what_is_wrong(const BrokenField<S>& b, bool in_file_units) {
  return what_is_wrong(b.row->kind, b.row->unit, b.row->choices, b.value, b.range, in_file_units);
}

// The constant range of a row as files and the command line write it: min and max, from 1 when 0 of a whole
// number is written as a word (lookahead: 1..6 or auto). The rule, when the row has one, is checked with the struct.
template <class S>
Range file_range(const Field<S>& row) {
  Range range{row.min, row.max};
  if (row.zero_name && row.kind == FieldKind::integer && range.min.value < 1) range.min = closed_bound(1);
  return range;
}

// The range of a number or whole-number row as files and the command line take it, for docs: "in [0.1, 2]
// m", "must be 0 deg", "in [1, 6] or auto", "at least 0.1 m, at most 1.6 leg length"; "" for other kinds.
template <class S>
std::string range_doc(const Field<S>& row) {
  if (row.kind != FieldKind::number && row.kind != FieldKind::integer) return "";
  const Range range = file_range(row);
  const bool point = range.min.value == range.max.value;
  std::string text = (point ? "must be " : "") + range_text(range, row.unit, true);
  if (row.zero_name) text += std::string(" or ") + row.zero_name;
  using Side = typename Rule<S>::Side;
  if (row.rule.side == Side::max) text += std::string(", at most ") + row.rule.text;
  if (row.rule.side == Side::min)
    text += std::string(row.rule.closed ? ", at least " : ", greater than ") + row.rule.text;
  return text;
}

// The row named `name` (its C++ name or its attribute), or null.
template <class S>
const Field<S>* find_field(std::span<const Field<S>> table, std::string_view name) {
  for (const Field<S>& row : table) {
    if (name == row.name || name == row.attribute) return &row;
  }
  return nullptr;
}

// A choice's name for a value, or nullptr when the value is not one of the choices; and the value of a
// name.
template <class S>
const char* choice_name(const Field<S>& row, double value) {
  if (!(value >= 0) || value >= double(row.choices.size()) || std::floor(value) != value) return nullptr;
  return row.choices[static_cast<std::size_t>(value)];
}
template <class S>
std::optional<double> choice_value(const Field<S>& row, std::string_view name) {
  for (std::size_t i = 0; i < row.choices.size(); ++i) {
    if (name == row.choices[i]) return double(i);
  }
  return std::nullopt;
}

// ---- the tables ----

namespace field_detail {
inline double leg_length_of(const Body& body) { return body.leg_length(); }
}  // namespace field_detail

// Body (body.hpp), by group. Joint ranges: each contains 0 (standing straight) and has min < max; the knee
// does not bend backwards (min 0); no range beyond what a human joint does (170 deg; the ankle 90 deg).
inline constexpr Field<Body> body_fields[] = {
    // BodyGeometry, m
    {.name = "thigh",
     .attribute = "thigh",
     .member = member<&Body::geometry, &BodyGeometry::thigh>,
     .unit = Unit::metre,
     .min = closed_bound(0.1),
     .max = closed_bound(2),
     .doc = "hip to knee"},
    {.name = "shank",
     .attribute = "shank",
     .member = member<&Body::geometry, &BodyGeometry::shank>,
     .unit = Unit::metre,
     .min = closed_bound(0.1),
     .max = closed_bound(2),
     .doc = "knee to ankle"},
    {.name = "ankle_height",
     .attribute = "ankleHeight",
     .member = member<&Body::geometry, &BodyGeometry::ankle_height>,
     .unit = Unit::metre,
     .min = closed_bound(0.01),
     .max = closed_bound(0.5),
     .doc = "ankle above the sole"},
    {.name = "heel_length",
     .attribute = "heelLength",
     .member = member<&Body::geometry, &BodyGeometry::heel_length>,
     .unit = Unit::metre,
     .min = closed_bound(0),
     .max = closed_bound(0.5),
     .doc = "heel behind the ankle"},
    {.name = "toe_length",
     .attribute = "toeLength",
     .member = member<&Body::geometry, &BodyGeometry::toe_length>,
     .unit = Unit::metre,
     .min = open_bound(0),
     .max = closed_bound(0.6),
     .doc = "toe tip ahead of the ankle"},
    {.name = "hip_width",
     .attribute = "hipWidth",
     .member = member<&Body::geometry, &BodyGeometry::hip_width>,
     .unit = Unit::metre,
     .min = closed_bound(0),
     .max = closed_bound(1),
     .doc = "between the hip joint centres (scene only)"},
    // JointLimits, rad (deg in files)
    {.name = "hip_min",
     .attribute = "hipMin",
     .member = member<&Body::limits, &JointLimits::hip, &JointRange::min>,
     .unit = Unit::radian,
     .min = closed_bound(-170 * degrees),
     .max = closed_bound(0),
     .doc = "hip extension limit"},
    {.name = "hip_max",
     .attribute = "hipMax",
     .member = member<&Body::limits, &JointLimits::hip, &JointRange::max>,
     .unit = Unit::radian,
     .min = closed_bound(0),
     .max = closed_bound(170 * degrees),
     .rule = {.side = Rule<Body>::Side::min,
              .closed = false,
              .of = member<&Body::limits, &JointLimits::hip, &JointRange::min>.get,
              .text = "the hip minimum"},
     .doc = "hip flexion limit"},
    {.name = "knee_min",
     .attribute = "kneeMin",
     .member = member<&Body::limits, &JointLimits::knee, &JointRange::min>,
     .unit = Unit::radian,
     .min = closed_bound(0),
     .max = closed_bound(0),
     .doc = "knee limit (a knee does not bend backwards)"},
    {.name = "knee_max",
     .attribute = "kneeMax",
     .member = member<&Body::limits, &JointLimits::knee, &JointRange::max>,
     .unit = Unit::radian,
     .min = open_bound(0),
     .max = closed_bound(170 * degrees),
     .doc = "knee flexion limit"},
    {.name = "ankle_min",
     .attribute = "ankleMin",
     .member = member<&Body::limits, &JointLimits::ankle, &JointRange::min>,
     .unit = Unit::radian,
     .min = closed_bound(-90 * degrees),
     .max = closed_bound(0),
     .doc = "plantarflexion limit"},
    {.name = "ankle_max",
     .attribute = "ankleMax",
     .member = member<&Body::limits, &JointLimits::ankle, &JointRange::max>,
     .unit = Unit::radian,
     .min = closed_bound(0),
     .max = closed_bound(90 * degrees),
     .rule = {.side = Rule<Body>::Side::min,
              .closed = false,
              .of = member<&Body::limits, &JointLimits::ankle, &JointRange::min>.get,
              .text = "the ankle minimum"},
     .doc = "dorsiflexion limit"},
    {.name = "max_heel_rise",
     .attribute = "maxHeelRise",
     .member = member<&Body::limits, &JointLimits::max_heel_rise>,
     .unit = Unit::radian,
     .min = open_bound(0),
     .max = closed_bound(80 * degrees),
     .doc = "how far the heel may rise about the toe"},
    {.name = "max_joint_speed",
     .attribute = "maxJointSpeed",
     .member = member<&Body::limits, &JointLimits::max_joint_speed>,
     .unit = Unit::radian_per_second,
     .min = closed_bound(30 * degrees),
     .max = closed_bound(2000 * degrees),
     .doc = "fastest any joint turns; a step that would turn faster takes longer"},
    // GaitPreferences
    {.name = "step_length",
     .attribute = "stepLength",
     .member = member<&Body::gait, &GaitPreferences::step_length>,
     .unit = Unit::metre,
     .min = closed_bound(0.1),
     .rule = {.side = Rule<Body>::Side::max,
              .factor = 1.6,
              .of = field_detail::leg_length_of,
              .text = "1.6 leg length"},
     .doc = "preferred step on level ground; auto (0): the gait's, in the human gait following the speed "
            "(~ sqrt(speed), 0.65 m at 1.25 m/s), in the paper gait 0.65 m",
     .zero_name = "auto"},
    {.name = "lift_height",
     .attribute = "liftHeight",
     .member = member<&Body::gait, &GaitPreferences::lift_height>,
     .unit = Unit::metre,
     .min = closed_bound(0),
     .rule = {.side = Rule<Body>::Side::max,
              .factor = 0.5,
              .of = field_detail::leg_length_of,
              .text = "leg length / 2"},
     .doc = "swing sole above the ground as it passes the stance foot"},
    {.name = "speed",
     .attribute = "speed",
     .member = member<&Body::gait, &GaitPreferences::speed>,
     .unit = Unit::metre_per_second,
     .min = closed_bound(0.1),
     .max = closed_bound(5),
     .doc = "preferred speed on level ground"},
    {.name = "clearance",
     .attribute = "clearance",
     .member = member<&Body::gait, &GaitPreferences::clearance>,
     .unit = Unit::metre,
     .min = closed_bound(0),
     .max = closed_bound(0.2),
     .doc = "least gap between the swing sole and the terrain"},
    {.name = "edge_margin",
     .attribute = "edgeMargin",
     .member = member<&Body::gait, &GaitPreferences::edge_margin>,
     .unit = Unit::metre,
     .min = closed_bound(0),
     .max = closed_bound(0.1),
     .doc = "a foot keeps this far from the edge of its surface"},
    {.name = "stair_step_time_up",
     .attribute = "stairStepTimeUp",
     .member = member<&Body::gait, &GaitPreferences::stair_step_time_up>,
     .unit = Unit::second,
     .min = closed_bound(0.5),
     .max = closed_bound(2),
     .doc = "preferred time of a short step up a 0.17 m riser; other steps up in proportion"},
    {.name = "stair_step_time_down",
     .attribute = "stairStepTimeDown",
     .member = member<&Body::gait, &GaitPreferences::stair_step_time_down>,
     .unit = Unit::second,
     .min = closed_bound(0.5),
     .max = closed_bound(2),
     .doc = "preferred time of a short step down a 0.17 m riser; other steps down in proportion"},
};

inline constexpr const char* search_names[] = {"paper", "optimal"};  // Search's values, in order
inline constexpr const char* gait_names[] = {"human", "paper"};      // Gait's values, in order

// PlannerSettings (planner.hpp), its weights aside (cost_weight_fields).
inline constexpr Field<PlannerSettings> planner_fields[] = {
    {.name = "search",
     .attribute = "search",
     .member = member<&PlannerSettings::search>,
     .kind = FieldKind::choice,
     .doc = "paper (the paper's depth-first look-ahead) or optimal (least cost over the route)",
     .choices = search_names},
    {.name = "lookahead",
     .attribute = "lookahead",
     .member = member<&PlannerSettings::lookahead>,
     .kind = FieldKind::integer,
     .unit = Unit::count,
     .min = closed_bound(0),
     .max = closed_bound(6),
     .doc = "steps planned ahead; auto (0): chosen before each step from the terrain ahead",
     .zero_name = "auto"},
    {.name = "resolution",
     .attribute = "resolution",
     .member = member<&PlannerSettings::resolution>,
     .unit = Unit::metre,
     .min = closed_bound(0.005),
     .max = closed_bound(0.2),
     .doc = "spacing of candidate footholds along x"},
    {.name = "node_budget",
     .attribute = "nodeBudget",
     .member = member<&PlannerSettings::node_budget>,
     .kind = FieldKind::integer,
     .unit = Unit::count,
     .min = closed_bound(1),
     .doc = "search nodes per planning call"},
    {.name = "time_budget",
     .attribute = "timeBudget",
     .member = member<&PlannerSettings::time_budget>,
     .unit = Unit::second,
     .min = open_bound(0),
     .max = closed_bound(3600),
     .doc = "planning time per call"},
    {.name = "reuse_feasibility",
     .attribute = "reuseFeasibility",
     .member = member<&PlannerSettings::reuse_feasibility>,
     .kind = FieldKind::flag,
     .doc = "keep each step's feasibility once computed (false: the paper's plain search; same plans)"},
    {.name = "stair_stride",
     .attribute = "stairStride",
     .member = member<&PlannerSettings::stair_stride>,
     .kind = FieldKind::integer,
     .unit = Unit::count,
     .min = closed_bound(1),
     .max = closed_bound(2),
     .doc = "risers a step on stairs should climb or descend"},
};

// CostWeights (planner.hpp): <planner><weights .../></planner> in world files, "weights.<name>" in messages.
inline constexpr Field<CostWeights> cost_weight_fields[] = {
    {.name = "per_step",
     .attribute = "perStep",
     .member = member<&CostWeights::per_step>,
     .unit = Unit::weight,
     .min = closed_bound(0),
     .doc = "per step"},
    {.name = "length_deviation",
     .attribute = "lengthDeviation",
     .member = member<&CostWeights::length_deviation>,
     .unit = Unit::weight,
     .min = closed_bound(0),
     .doc = "per m of |step length - preferred step length|"},
    {.name = "climb",
     .attribute = "climb",
     .member = member<&CostWeights::climb>,
     .unit = Unit::weight,
     .min = closed_bound(0),
     .doc = "per m climbed"},
    {.name = "drop",
     .attribute = "drop",
     .member = member<&CostWeights::drop>,
     .unit = Unit::weight,
     .min = closed_bound(0),
     .doc = "per m dropped"},
    {.name = "stair_stride",
     .attribute = "stairStride",
     .member = member<&CostWeights::stair_stride>,
     .unit = Unit::weight,
     .min = closed_bound(0),
     .doc = "per riser a stair step is off the planner's stairStride"},
    {.name = "length_change",
     .attribute = "lengthChange",
     .member = member<&CostWeights::length_change>,
     .unit = Unit::weight,
     .min = closed_bound(0),
     .doc = "per 0.15 m of length change between two level steps that differ by more than that"},
};

// WalkOptions (motion.hpp): <motion> in world files.
inline constexpr Field<WalkOptions> walk_fields[] = {
    {.name = "fps",
     .attribute = "fps",
     .member = member<&WalkOptions::fps>,
     .unit = Unit::frames_per_second,
     .min = closed_bound(1),
     .max = closed_bound(1000),
     .doc = "frames per second of the motion"},
    {.name = "gait",
     .attribute = "gait",
     .member = member<&WalkOptions::gait>,
     .kind = FieldKind::choice,
     .doc = "human (a bent stance knee, heel strike and toe roll, pelvis rotation, list and shift) or paper "
            "(the paper's keyframes)",
     .choices = gait_names},
};

}  // namespace stride
