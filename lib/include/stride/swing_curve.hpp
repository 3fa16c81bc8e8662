#pragma once
// Swing curves (paper §4.5): the swing ankle follows a cubic Bezier from its start to its end position. To
// clear the terrain the control points start at the midpoint of the endpoints, are raised, and when raising
// alone does not clear they are moved apart toward the endpoints (widened); when the curve leaves the leg's
// reach the step is infeasible.
//
// Going further than the paper (its §6 names the narrow control-point search as a cause of failed plans): the
// control points are raised in 1 cm steps up to a full leg length and widened up to and past the endpoints'
// x, and the lowest clear curve is kept. The search is a fixed, finite grid, so it always ends; it stops
// raising early once, after heights the leg could follow, no widening keeps the middle of the curve within
// the leg's reach.
//
// The search is generic over how a candidate curve is made and how it maps to the ankle's place at each
// moment of the phase (step.cpp lays the landing curve in the pelvis's frame, the passing curve in the world
// frame).

#include <functional>
#include <glm/vec2.hpp>
#include <string>

#include "stride/body.hpp"
#include "stride/result.hpp"
#include "stride/terrain.hpp"

namespace stride {

struct CubicBezier {
  glm::dvec2 p0{0}, p1{0}, p2{0}, p3{0};  // m
  glm::dvec2 at(double t) const;          // t in [0, 1] (outside it the cubic goes on: the caller clamps)
};

// The paper's control points: both at the endpoints' midpoint raised by `raise`, then moved apart by `widen`
// (0: at the midpoint; 1: above the endpoints; up to 1.5: beyond them). `level` lifts the base they are
// raised from between the midpoint's height (0, the paper) and the higher endpoint's height (1): a foot
// stepping down can then leave level and drop at the end, one stepping up rise first and move across after.
// Plain arithmetic: non-finite arguments give non-finite points, which the search's clearance checks refuse.
CubicBezier raised_curve(glm::dvec2 start, glm::dvec2 end, double raise, double widen, double level = 0.0);

// The swinging foot at one moment: its pitch (rad) and, when the leg cannot reach the ankle within its joint
// limits, the reason (empty when it can).
struct SwingFoot {
  double pitch = 0;
  std::string problem;
};

// What the search needs to know about one swing, as functions of the phase's progress s in [0, 1]:
//   candidate(raise, widen, level)  the curve to try for a point of the search grid (raised_curve's terms);
//   ankle_at(s, curve)        where the ankle is (engine frame) at s on that curve;
//   foot(s, ankle)            the foot's pitch there and whether the leg can follow (one leg solution serves
//                             both, so the search solves the leg once a sample).
struct SwingProblem {
  std::function<CubicBezier(double raise, double widen, double level)> candidate;
  std::function<glm::dvec2(double s, const CubicBezier& curve)> ankle_at;
  std::function<SwingFoot(double s, glm::dvec2 ankle)> foot;
  int samples = 32;  // points checked along the phase (the ends included)
  // The x ranges of the surfaces the foot leaves from and lands on. Over them the required clearance ramps
  // from 0 at the ends of the phase (the foot must be able to touch them); over any other terrain (a riser, a
  // block, a stair edge) the full clearance applies all the way.
  double leave_from = 0, leave_to = 0, land_from = 0, land_to = 0;
};

// The least the sole must clear the take-off and landing surfaces at phase progress s: the body's clearance,
// ramped linearly from 0 over the first and last 30% of the phase, where the foot leaves or meets the ground.
// s outside [0, 1] needs 0; NaN gives NaN.
double required_clearance(const Body& body, double s);

// Least clearance of the foot's sole over the terrain for an ankle position and foot pitch, m (NaN for a
// non-finite ankle or pitch, as Terrain::lowest_clearance).
double sole_clearance(const Terrain& terrain, const Body& body, glm::dvec2 ankle, double foot_pitch);

// How far the sole (heel to toe) is short of its required clearance at phase progress s (<= 0 when clear):
// the full clearance over terrain outside the take-off and landing surfaces, the ramped one over them. NaN
// when a point is not finite (a NaN shortfall never counts as clear).
double clearance_shortfall(const Terrain& terrain, const Body& body, const SwingProblem& problem, double s,
                           glm::dvec2 heel, glm::dvec2 toe);

// Finds the lowest curve of the grid whose sole clears the terrain (required_clearance) at every sample and
// that the leg can follow. Fails with ErrorKind::infeasible naming the x where the curve hit and what stopped
// it, and with ErrorKind::invalid_argument when one of the problem's functions is not set.
Result<CubicBezier> find_swing_curve(const Terrain& terrain, const Body& body, const SwingProblem& problem);

}  // namespace stride
