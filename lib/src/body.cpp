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

// Step length against speed: Grieve (1968) measured how step length and cadence share a change of walking
// speed; the power law s ~ v^0.42 that Kuo (2001, J Biomech Eng 123:264) fits to it (and predicts from the
// work of a walking model) holds over about 0.8-1.8 m/s, close to DESIGN.md's "roughly with its square root".
// Made dimensionless (s / L against the Froude speed v / sqrt(g L), L the leg length), so a longer-legged body
// takes longer steps at the same speed. Anchored at the default body's 0.65 m at 1.25 m/s (cadence 115 steps
// a minute, Winter's natural cadence), so the default body at its default speed keeps its old steps exactly.
// Above the engine's cadence ceiling (step.hpp: a step takes at least 0.5 s) the step lengthens instead: from
// 1.33 m/s on, 120 steps a minute (people: 120-135 at 1.6 m/s).
double step_length_for_speed(const Body& body, double speed) {
  constexpr double reference_step = 0.65, reference_speed = 1.25, exponent = 0.42;
  constexpr double least_step_time = 0.5;  // s, step.cpp's min_step_time
  const BodyGeometry reference_body;
  const double reference_leg = reference_body.thigh + reference_body.shank;
  if (!std::isfinite(speed) || speed <= 0) speed = reference_speed;
  const double leg = body.leg_length();
  // s / L = k (v / sqrt(g L))^0.42: relative to the reference, (L / L0) ((v / v0) sqrt(L0 / L))^0.42.
  const double froude_ratio = (speed / reference_speed) * std::sqrt(reference_leg / leg);
  const double length = reference_step * (leg / reference_leg) * std::pow(froude_ratio, exponent);
  return std::clamp(std::max(length, speed * least_step_time), 0.1, 1.6 * leg);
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
