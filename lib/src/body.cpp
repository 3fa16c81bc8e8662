#include "stride/body.hpp"

#include <cmath>
#include <cstdio>

namespace stride {

std::vector<Error> Body::broken_rules() const {
  std::vector<Error> errors;
  auto fail = [&](const char* field, const std::string& what) {
    errors.push_back(
        Error::invalid_argument(std::string("body.") + field, std::string("body ") + field + " " + what));
  };
  auto range = [&](const char* field, double v, double lo, double hi, bool open_low = false) {
    char text[128];
    if (!std::isfinite(v)) {
      fail(field, "must be a finite number");
    } else if (v < lo || v > hi || (open_low && v == lo)) {
      std::snprintf(text, sizeof text, "is %g; it must be in %s%g, %g]", v, open_low ? "(" : "[", lo, hi);
      fail(field, text);
    }
  };
  const BodyGeometry& g = geometry;
  range("thigh", g.thigh, 0.1, 2.0);
  range("shank", g.shank, 0.1, 2.0);
  range("ankle_height", g.ankle_height, 0.01, 0.5);
  range("heel_length", g.heel_length, 0.0, 0.5);
  range("toe_length", g.toe_length, 0.0, 0.6, true);
  range("hip_width", g.hip_width, 0.0, 1.0);
  auto joint = [&](const char* name, const JointRange& r, bool must_start_at_zero, double max_hi) {
    const std::string min_field = std::string(name) + "_min", max_field = std::string(name) + "_max";
    if (!std::isfinite(r.min)) fail(min_field.c_str(), "must be a finite number");
    if (!std::isfinite(r.max)) fail(max_field.c_str(), "must be a finite number");
    if (!std::isfinite(r.min) || !std::isfinite(r.max)) return;
    if (must_start_at_zero && r.min != 0)
      fail(min_field.c_str(), "must be 0 (a knee does not bend backwards)");
    if (r.min > 0 || r.max < 0) fail(name, "range must contain 0 (standing straight)");
    if (r.min >= r.max) fail(name, "range must have min < max");
    if (r.max > max_hi || r.min < -max_hi) fail(name, "range is beyond what a human joint does");
  };
  const JointLimits& l = limits;
  joint("hip", l.hip, false, 170 * degrees);
  joint("knee", l.knee, true, 170 * degrees);
  joint("ankle", l.ankle, false, 90 * degrees);
  if (std::isfinite(l.knee.max) && l.knee.max <= 0) fail("knee_max", "must be greater than 0");
  range("max_heel_rise", l.max_heel_rise, 0.0, 80 * degrees, true);
  range("max_joint_speed", l.max_joint_speed, 30 * degrees, 2000 * degrees);
  const double leg = leg_length();
  range("step_length", gait.step_length, 0.1, std::isfinite(leg) ? 1.6 * leg : 0.1);
  range("lift_height", gait.lift_height, 0.0, std::isfinite(leg) ? leg / 2 : 0.0);
  range("speed", gait.speed, 0.1, 5.0);
  range("clearance", gait.clearance, 0.0, 0.2);
  range("edge_margin", gait.edge_margin, 0.0, 0.1);
  return errors;
}

Status Body::validate() const {
  const std::vector<Error> errors = broken_rules();
  if (errors.empty()) return Ok{};
  Error all = errors.front();
  for (std::size_t i = 1; i < errors.size(); ++i) all.message += "\n" + errors[i].message;
  return all;
}

}  // namespace stride
