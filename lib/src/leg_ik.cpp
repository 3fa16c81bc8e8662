#include "stride/leg_ik.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace stride {

namespace {
// v turned by the angle whose cosine and sine are c and s.
glm::dvec2 rotate(glm::dvec2 v, double c, double s) { return {c * v.x - s * v.y, s * v.x + c * v.y}; }
glm::dvec2 rotate(glm::dvec2 v, double angle) { return rotate(v, std::cos(angle), std::sin(angle)); }
// Unit vector pointing down the limb at `angle` from the downward vertical, positive forward.
glm::dvec2 down_along(double angle) { return {std::sin(angle), -std::cos(angle)}; }
bool finite(glm::dvec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); }
}  // namespace

glm::dvec2 heel_point(const Body& body, glm::dvec2 ankle, double pitch) {
  return ankle + rotate({-body.geometry.heel_length, -body.geometry.ankle_height}, pitch);
}
glm::dvec2 toe_point(const Body& body, glm::dvec2 ankle, double pitch) {
  return ankle + rotate({body.geometry.toe_length, -body.geometry.ankle_height}, pitch);
}
SolePoints sole_points(const Body& body, glm::dvec2 ankle, double pitch) {
  const double c = std::cos(pitch), s = std::sin(pitch);
  return {ankle + rotate({-body.geometry.heel_length, -body.geometry.ankle_height}, c, s),
          ankle + rotate({body.geometry.toe_length, -body.geometry.ankle_height}, c, s)};
}
glm::dvec2 ankle_from_toe(const Body& body, glm::dvec2 toe, double pitch) {
  return toe - rotate({body.geometry.toe_length, -body.geometry.ankle_height}, pitch);
}

Result<LegAngles> solve_leg(const Body& body, glm::dvec2 hip, glm::dvec2 ankle, double pitch) {
  if (!finite(hip) || !finite(ankle) || !std::isfinite(pitch)) {
    return Error::unreachable("leg target is not finite");
  }
  const double l1 = body.geometry.thigh, l2 = body.geometry.shank;
  const glm::dvec2 d = ankle - hip;
  const double r = std::hypot(d.x, d.y);
  if (r > l1 + l2 + reach_tolerance) {
    char text[96];
    std::snprintf(text, sizeof text, "ankle %.3f m from the hip, beyond the leg's %.3f m", r, l1 + l2);
    return Error::unreachable(text).at_x(ankle.x);
  }
  if (r < std::abs(l1 - l2) - reach_tolerance || r == 0) {
    return Error::unreachable("ankle too close to the hip").at_x(ankle.x);
  }
  const double cos_knee = std::clamp((r * r - l1 * l1 - l2 * l2) / (2 * l1 * l2), -1.0, 1.0);
  const double knee = std::acos(cos_knee);
  const double gamma = std::atan2(d.x, -d.y);  // hip→ankle line from the downward vertical, positive forward
  const double beta = std::atan2(l2 * std::sin(knee), l1 + l2 * std::cos(knee));
  LegAngles a;
  a.knee = knee;
  a.hip = gamma + beta;  // the thigh turns forward of the hip→ankle line so the knee bends forward
  a.ankle = pitch - (a.hip - a.knee);
  return a;
}

LegPoints leg_points(const Body& body, glm::dvec2 hip, const LegAngles& a) {
  LegPoints p;
  p.hip = hip;
  p.knee = hip + body.geometry.thigh * down_along(a.hip);
  p.ankle = p.knee + body.geometry.shank * down_along(a.hip - a.knee);
  const SolePoints sole = sole_points(body, p.ankle, foot_pitch(a));
  p.heel = sole.heel;
  p.toe = sole.toe;
  return p;
}

bool within_limits(const Body& body, const LegAngles& a) { return limit_violation(body, a).empty(); }

std::string limit_violation(const Body& body, const LegAngles& a) {
  auto check = [](const char* name, double angle, const JointRange& range) -> std::string {
    if (range.contains(angle)) return {};
    char text[96];
    const bool low = angle < range.min;
    std::snprintf(text, sizeof text, "%s %.1f deg %s %.1f deg", name, angle / degrees, low ? "<" : ">",
                  (low ? range.min : range.max) / degrees);
    return text;
  };
  if (auto v = check("hip", a.hip, body.limits.hip); !v.empty()) return v;
  if (auto v = check("knee", a.knee, body.limits.knee); !v.empty()) return v;
  return check("ankle", a.ankle, body.limits.ankle);
}

}  // namespace stride
