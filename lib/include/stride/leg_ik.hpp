#pragma once
// Planar two-link leg inverse and forward kinematics (paper §4.2), engine frame (x forward, z up, m, rad).
//
// The paper gives cos θknee = (dx² + dz² − L1² − L2²) / (2 L1 L2), β = atan2(L2 sin θknee, L1 + L2 cos
// θknee), θhip = −α − β with α = atan2(zb − zf, xf). The horizontal term of α must be the pelvis-to-ankle
// offset, not xf alone (a typo); here α is the direction from hip to ankle. With this library's signs
// (body.hpp: flexion positive) the same relations read: hip = γ + β where γ is the angle of the hip→ankle
// line from the downward vertical, knee = acos(...), ankle = foot pitch − (hip − knee). The knee always bends
// forward (knee ahead of the hip–ankle line), as a human knee does.

#include <algorithm>
#include <cmath>
#include <glm/vec2.hpp>

#include "stride/body.hpp"
#include "stride/result.hpp"

namespace stride {

struct LegAngles {
  double hip = 0, knee = 0, ankle = 0;  // radians, conventions in body.hpp
};

// Where the leg's points are for given angles, engine frame, m.
struct LegPoints {
  glm::dvec2 hip, knee, ankle;
  glm::dvec2 heel, toe;  // back of the heel and toe tip, on the sole
};

// Reach tolerance: a target this far beyond the straight leg is still taken as reachable (the leg straight).
inline constexpr double reach_tolerance = 1e-9;  // m

// Solves the leg for a hip position, an ankle position and the foot's pitch (rad, positive toe up).
// Fails with ErrorKind::unreachable (never NaN) when the ankle is farther than thigh + shank (+ tolerance) or
// nearer than |thigh − shank| to the hip, or when any input is not finite. Joint limits are not checked here:
// see within_limits().
Result<LegAngles> solve_leg(const Body& body, glm::dvec2 hip, glm::dvec2 ankle, double foot_pitch);

// Forward kinematics: from the hip position and the angles to every point of the leg. Checks nothing: any
// angle is turned (limits are within_limits()'s business); a non-finite input gives non-finite points.
LegPoints leg_points(const Body& body, glm::dvec2 hip, const LegAngles& angles);

// The foot's heel and toe points (on the sole) for an ankle position and foot pitch. Like leg_points, they
// check nothing: a non-finite input gives a non-finite point.
glm::dvec2 heel_point(const Body& body, glm::dvec2 ankle, double foot_pitch);
glm::dvec2 toe_point(const Body& body, glm::dvec2 ankle, double foot_pitch);
// Both at once, the same points as heel_point and toe_point give (the pitch's sine and cosine taken once).
struct SolePoints {
  glm::dvec2 heel, toe;
};
SolePoints sole_points(const Body& body, glm::dvec2 ankle, double foot_pitch);
// The ankle position for a toe tip position and foot pitch (the foot rolling about its toe); no checks
// either.
glm::dvec2 ankle_from_toe(const Body& body, glm::dvec2 toe, double foot_pitch);

// Foot pitch (absolute, rad) of a leg: hip − knee + ankle (NaN in, NaN out).
inline double foot_pitch(const LegAngles& a) { return a.hip - a.knee + a.ankle; }

// The largest change of any of the three joint angles from one pose of a leg to another, rad (NaN in, NaN
// out).
inline double largest_turn(const LegAngles& a, const LegAngles& b) {
  return std::max({std::abs(a.hip - b.hip), std::abs(a.knee - b.knee), std::abs(a.ankle - b.ankle)});
}

// True when every angle lies in the body's ranges (with a tolerance of 1e-9 rad); a NaN angle never does.
bool within_limits(const Body& body, const LegAngles& angles);
// Names the first joint outside its range ("knee 131.2 deg > 130 deg"), empty when none; a NaN angle is
// named as above its maximum ("hip nan deg > ...").
std::string limit_violation(const Body& body, const LegAngles& angles);

}  // namespace stride
