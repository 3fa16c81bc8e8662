#pragma once
// Swing curves (paper §4.5): the swing ankle follows a cubic Bezier from its start to its end position. To clear
// the terrain, the two control points start at the midpoint of the endpoints, are raised, and when raising alone
// does not clear they are moved apart toward the endpoints (widened); when the curve leaves the leg's reach the
// step is infeasible.
//
// Going further than the paper (its §6 names the narrow search as a cause of failed plans): the control points
// are raised in 1 cm steps up to a full leg length above the higher endpoint and widened up to and past the
// endpoints' x (a near-vertical lift and set-down), and the lowest clear curve is kept. The search is a fixed,
// finite grid, so it always ends.

#include <functional>
#include <glm/vec2.hpp>
#include <string>

#include "stride/body.hpp"
#include "stride/result.hpp"
#include "stride/terrain.hpp"

namespace stride {

struct CubicBezier {
  glm::dvec2 p0, p1, p2, p3;  // engine frame, m
  glm::dvec2 at(double t) const;  // t in [0, 1]
};

// The control points of the paper's search: both at the endpoints' midpoint raised by `raise`, then moved apart
// by `widen` (0: at the midpoint; 1: above the endpoints; up to 1.5: beyond them).
CubicBezier raised_curve(glm::dvec2 start, glm::dvec2 end, double raise, double widen);

// What the search needs to know about the swing, all as functions of the phase's progress s in [0, 1]: which
// curve parameter t the foot is at (the timing along the curve), the foot's pitch (rad), and a check that the leg
// can follow the curve there (IK reachable and within joint limits), returning an empty string when it can or the
// reason when not.
struct SwingProblem {
  glm::dvec2 start, end;  // ankle at take-off and at set-down
  std::function<double(double s)> curve_parameter;
  std::function<double(double s, glm::dvec2 ankle)> foot_pitch;
  std::function<std::string(double s, glm::dvec2 ankle)> leg_can_follow;
  int samples = 48;  // points checked along the phase (the ends included)
};

// Timing along a swing curve: how the curve parameter t follows the phase's progress s. The foot leaves the ground
// slowly and is fastest at mid-swing (keyframe 1), then slows again to land: ease_in starts at a third of the mean
// speed and ends at 1.67 times it, ease_out the reverse.
double ease_in(double s);
double ease_out(double s);

// The least the sole must clear the terrain at curve parameter t: the body's clearance, ramped linearly from 0
// over the first and last 20% of the curve, where the foot leaves or meets the ground.
double required_clearance(const Body& body, double t);

// Least clearance of the foot's sole over the terrain for an ankle position and foot pitch, m.
double sole_clearance(const Terrain& terrain, const Body& body, glm::dvec2 ankle, double foot_pitch);

// Finds the lowest swing curve whose sole clears the terrain (required_clearance) at every sample and that the leg
// can follow. Fails with ErrorKind::infeasible naming the x where the curve hit and what stopped it.
Result<CubicBezier> find_swing_curve(const Terrain& terrain, const Body& body, const SwingProblem& problem);

}  // namespace stride
