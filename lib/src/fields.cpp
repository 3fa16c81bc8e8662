// The field tables' words: unit names, unit conversion, ranges and what is wrong with a value.
#include "stride/fields.hpp"

#include <cmath>
#include <cstdio>

namespace stride {

const char* engine_unit_name(Unit unit) {
  switch (unit) {
    case Unit::metre:
      return "m";
    case Unit::second:
      return "s";
    case Unit::metre_per_second:
      return "m/s";
    case Unit::radian:
      return "rad";
    case Unit::radian_per_second:
      return "rad/s";
    case Unit::degree:
      return "deg";
    case Unit::frames_per_second:
      return "frames/s";
    case Unit::count:
    case Unit::weight:
    case Unit::ratio:
    case Unit::none:
      return "";
  }
  return "";
}

const char* file_unit_name(Unit unit) {
  if (unit == Unit::radian) return "deg";
  if (unit == Unit::radian_per_second) return "deg/s";
  return engine_unit_name(unit);
}

double to_file_units(Unit unit, double engine_value) {
  const bool angle = unit == Unit::radian || unit == Unit::radian_per_second;
  return angle ? engine_value / degrees : engine_value;
}

double from_file_units(Unit unit, double file_value) {
  const bool angle = unit == Unit::radian || unit == Unit::radian_per_second;
  return angle ? file_value * degrees : file_value;
}

std::string choices_text(std::span<const char* const> choices, const char* separator) {
  std::string text;
  for (std::size_t i = 0; i < choices.size(); ++i) text += (i ? separator : "") + std::string(choices[i]);
  return text;
}

std::string message_number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

namespace {

// " m", " deg", or nothing for a unit without a name.
std::string unit_suffix(Unit unit, bool in_file_units) {
  const std::string name = in_file_units ? file_unit_name(unit) : engine_unit_name(unit);
  return name.empty() ? name : " " + name;
}

}  // namespace

std::string range_text(const Range& range, Unit unit, bool in_file_units) {
  const auto shown = [&](double v) { return message_number(in_file_units ? to_file_units(unit, v) : v); };
  const std::string suffix = unit_suffix(unit, in_file_units);
  const bool has_min = std::isfinite(range.min.value), has_max = std::isfinite(range.max.value);
  std::string text;
  if (has_min && has_max && range.min.value == range.max.value) {
    text = shown(range.min.value) + suffix;
  } else if (has_min && has_max) {
    text = std::string("in ") + (range.min.closed ? "[" : "(") + shown(range.min.value) + ", " +
           shown(range.max.value) + (range.max.closed ? "]" : ")") + suffix;
  } else if (has_min) {
    text = (range.min.closed ? "at least " : "greater than ") + shown(range.min.value) + suffix;
  } else if (has_max) {
    text = (range.max.closed ? "at most " : "less than ") + shown(range.max.value) + suffix;
  } else {
    text = "finite";
  }
  if (range.rule_text) {
    text +=
        std::string(", the ") + (range.rule_is_max ? "upper" : "lower") + " bound being " + range.rule_text;
  }
  return text;
}

std::string what_is_wrong(FieldKind kind, Unit unit, std::span<const char* const> choices, double value,
                          const Range& range, bool in_file_units) {
  if (!std::isfinite(value)) return "must be a finite number";
  if (kind == FieldKind::choice)
    return "is " + message_number(value) + "; it must be one of " + choices_text(choices);
  const double shown = in_file_units ? to_file_units(unit, value) : value;
  const std::string is = "is " + message_number(shown) + unit_suffix(unit, in_file_units) + "; it must be ";
  if (kind == FieldKind::integer) return is + "a whole number " + range_text(range, unit, in_file_units);
  return is + range_text(range, unit, in_file_units);
}

}  // namespace stride
