#include "stride/body.hpp"

#include <algorithm>
#include <cmath>

#include "stride/fields.hpp"

namespace stride {

// One Error per broken row of body_fields (fields.hpp), in the table's order.
std::vector<Error> Body::broken_rules() const {
  std::vector<Error> errors;
  for (const BrokenField<Body>& broken : check_fields<Body>(body_fields, *this)) {
    const std::string name = broken.row->name;
    errors.push_back(
        Error::invalid_argument("body." + name, "body " + name + " " + what_is_wrong(broken, false)));
  }
  return errors;
}

// Step length against speed: over ordinary walking speeds people share a change of speed about equally
// between step length and cadence, each growing roughly with the square root of the speed (Grieve 1968, Grieve
// and Gear 1966; Kuo 2001, J Biomech Eng 123:264, fits s ~ v^0.42 and predicts it from a walking model's work;
// DESIGN.md: "roughly with its square root, over 0.8-1.8 m/s"). Made dimensionless (s / L against the Froude
// speed v / sqrt(g L), L the leg length), so a longer-legged body takes longer steps at the same speed.
// Anchored at the default body's 0.65 m at 1.25 m/s (115 steps a minute, Winter's natural cadence), so the
// default body at its default speed takes the steps it always took; the default body then steps 0.52 m at
// 0.8 m/s (92 steps/min), 0.58 at 1.0 (103), 0.66 at 1.3 (118), 0.74 at 1.6 (131) and 0.78 at 1.8 (139):
// people's 85-95 steps/min at 0.8 m/s to 130-140 at 1.8.
double step_length_for_speed(const Body& body, double speed) {
  constexpr double reference_step = 0.65, reference_speed = 1.25, exponent = 0.5;
  const BodyGeometry reference_body;
  const double reference_leg = reference_body.thigh + reference_body.shank;
  if (!std::isfinite(speed) || speed <= 0) speed = reference_speed;
  const double leg = body.leg_length();
  // s / L = k (v / sqrt(g L))^0.5: relative to the reference, (L / L0) ((v / v0) sqrt(L0 / L))^0.5.
  const double froude_ratio = (speed / reference_speed) * std::sqrt(reference_leg / leg);
  const double length = reference_step * (leg / reference_leg) * std::pow(froude_ratio, exponent);
  return std::clamp(length, 0.1, 1.6 * leg);
}

double human_least_level_step_time(const Body& body) {
  constexpr double paper_least_step_time = 0.5;  // s, step.cpp's min_step_time: 120 steps a minute
  const double speed = body.gait.speed;
  // A given step length keeps the 120 a minute: people go faster by lengthening the step as well, and a walk
  // told to keep its step would otherwise reach cadences people do not take at that length.
  if (body.gait.step_length > 0 || !std::isfinite(speed) || speed <= 0) return paper_least_step_time;
  return std::min(paper_least_step_time, step_length_for_speed(body, speed) / speed);
}

double preferred_step_length(const Body& body) {
  return body.gait.step_length > 0 ? body.gait.step_length : step_length_for_speed(body, body.gait.speed);
}

Status Body::validate() const {
  const std::vector<Error> errors = broken_rules();
  if (errors.empty()) return Ok{};
  Error all = errors.front();
  for (std::size_t i = 1; i < errors.size(); ++i) all.message += "\n" + errors[i].message;
  return all;
}

}  // namespace stride
