#include "stride/swing_curve.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <optional>
#include <utility>

#include "stride/leg_ik.hpp"

namespace stride {

glm::dvec2 CubicBezier::at(double t) const {
  const double u = 1 - t;
  return u * u * u * p0 + 3 * u * u * t * p1 + 3 * u * t * t * p2 + t * t * t * p3;
}

CubicBezier raised_curve(glm::dvec2 start, glm::dvec2 end, double raise, double widen, double level) {
  glm::dvec2 mid = 0.5 * (start + end);
  mid.y += level * (std::max(start.y, end.y) - mid.y);
  const double half = 0.5 * (end.x - start.x);
  CubicBezier c;
  c.p0 = start;
  c.p3 = end;
  c.p1 = {mid.x - widen * half, mid.y + raise};
  c.p2 = {mid.x + widen * half, mid.y + raise};
  return c;
}

double required_clearance(const Body& body, double s) {
  constexpr double ramp = 0.3;
  return body.gait.clearance * std::clamp(std::min(s, 1 - s) / ramp, 0.0, 1.0);
}

double sole_clearance(const Terrain& terrain, const Body& body, glm::dvec2 ankle, double pitch) {
  return terrain.lowest_clearance(heel_point(body, ankle, pitch), toe_point(body, ankle, pitch));
}

namespace {
glm::dvec2 at_x(glm::dvec2 a, glm::dvec2 b, double x) {
  return b.x == a.x ? a : a + (x - a.x) / (b.x - a.x) * (b - a);
}
}  // namespace

double clearance_shortfall(const Terrain& terrain, const Body& body, const SwingProblem& problem, double s,
                           glm::dvec2 heel, glm::dvec2 toe) {
  if (toe.x < heel.x) std::swap(heel, toe);
  const double ramped = required_clearance(body, s);
  auto over_support = [&](double x) {
    return (x >= problem.leave_from && x <= problem.leave_to) ||
           (x >= problem.land_from && x <= problem.land_to);
  };
  // Mostly no edge of a support surface lies under the sole: one requirement for all of it.
  const std::array<double, 4> edges{problem.leave_from, problem.leave_to, problem.land_from, problem.land_to};
  if (std::none_of(edges.begin(), edges.end(), [&](double e) { return e >= heel.x && e <= toe.x; })) {
    return (over_support(0.5 * (heel.x + toe.x)) ? ramped : body.gait.clearance) -
           terrain.lowest_clearance(heel, toe);
  }
  // Otherwise cut the sole at those edges and hold each piece to its own requirement.
  std::array<double, 6> cuts{heel.x, problem.leave_from, problem.leave_to, problem.land_from, problem.land_to,
                             toe.x};
  std::sort(cuts.begin(), cuts.end());
  double worst = -1e9;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    const double x0 = std::max(cuts[i], heel.x), x1 = std::min(cuts[i + 1], toe.x);
    if (x1 < x0) continue;
    const double need = over_support(0.5 * (x0 + x1)) ? ramped : body.gait.clearance;
    worst = std::max(worst, need - terrain.lowest_clearance(at_x(heel, toe, x0), at_x(heel, toe, x1)));
  }
  return worst;
}

namespace {
// How far apart the control points are tried at each height, in order: the paper's midpoint first, then
// apart.
constexpr std::array<double, 7> widen_steps{0.0, 0.25, 0.5, 0.75, 1.0, 1.25, 1.5};
constexpr double raise_step = 0.01;  // m
}  // namespace

namespace {

// What trying one height of the search found.
struct LevelResult {
  std::optional<CubicBezier> curve;  // the first clear curve the leg can follow, in widening order
  bool any_followable = false;       // the middle of some curve at this height is within the leg's reach
};

// Whether a curve's sole clears the terrain at every sample, and the first reason the leg cannot follow it
// (empty when it can follow it all the way).
struct CurveCheck {
  bool clear = true;
  std::string reach_problem;
};

CurveCheck check_curve(const Terrain& terrain, const Body& body, const SwingProblem& problem,
                       const CubicBezier& curve, double& hit_x) {
  // Each sample's sole, and the paths of heel and toe from the sample before (so a corner passed between two
  // samples is still seen).
  const int samples = std::max(problem.samples, 2);
  const double step = 1.0 / samples;
  CurveCheck check;
  glm::dvec2 last_heel{0}, last_toe{0};
  for (int i = 0; i <= samples; ++i) {
    const double s = static_cast<double>(i) / samples;
    const glm::dvec2 ankle = problem.ankle_at(s, curve);
    SwingFoot foot = problem.foot(s, ankle);
    if (check.reach_problem.empty()) check.reach_problem = std::move(foot.problem);
    const glm::dvec2 heel = heel_point(body, ankle, foot.pitch), toe = toe_point(body, ankle, foot.pitch);
    double shortfall = clearance_shortfall(terrain, body, problem, s, heel, toe);
    if (i > 0) {
      // Along a path the ramped requirement is the smaller of its two ends'.
      const double s_path = std::min(s, 1 - s) < std::min(s - step, 1 - s + step) ? s : s - step;
      shortfall = std::max({shortfall, clearance_shortfall(terrain, body, problem, s_path, last_heel, heel),
                            clearance_shortfall(terrain, body, problem, s_path, last_toe, toe)});
    }
    last_heel = heel;
    last_toe = toe;
    if (!(shortfall <= 1e-9)) {  // NaN (a non-finite point) is not clear either
      if (std::isnan(hit_x)) hit_x = ankle.x;
      check.clear = false;
      return check;
    }
  }
  return check;
}

LevelResult try_height(const Terrain& terrain, const Body& body, const SwingProblem& problem, double raise,
                       double& hit_x, std::string& reach_reason) {
  LevelResult result;
  for (double level : {0.0, 1.0}) {
    for (double widen : widen_steps) {
      const CubicBezier curve = problem.candidate(raise, widen, level);
      // The base makes no difference when the endpoints are level: the second family is tried only otherwise.
      if (level > 0 && std::abs(curve.p0.y - curve.p3.y) < 0.01) return result;
      // The middle of the curve is where raising takes it out of reach first: it tells whether raising
      // further can still help.
      std::string reason = problem.foot(0.5, problem.ankle_at(0.5, curve)).problem;
      if (reason.empty()) result.any_followable = true;
      const CurveCheck check = check_curve(terrain, body, problem, curve, hit_x);
      const bool clear = check.clear;
      if (reason.empty()) reason = check.reach_problem;
      if (clear && reason.empty()) {
        result.curve = curve;
        return result;
      }
      if (!reason.empty() && (reach_reason.empty() || clear)) reach_reason = reason;
    }
  }
  return result;
}

constexpr double coarse_raise_step =
    0.04;  // m: heights tried first; the 1 cm ones below the first that clears

}  // namespace

Result<CubicBezier> find_swing_curve(const Terrain& terrain, const Body& body, const SwingProblem& problem) {
  if (!problem.candidate || !problem.ankle_at || !problem.foot) {
    return Error::invalid_argument("problem", "the swing problem needs candidate, ankle_at and foot");
  }
  const double max_raise = body.leg_length();
  double hit_x = std::nan("");
  std::string reach_reason;
  bool ever_followable = false;
  // Coarse heights first; at the first that clears, the finer heights just below it are tried lowest first,
  // so the curve kept is the lowest of the 1 cm grid as long as clearing does not come and go within 4 cm.
  for (double coarse = 0; coarse <= max_raise + 1e-12; coarse += coarse_raise_step) {
    const LevelResult level = try_height(terrain, body, problem, coarse, hit_x, reach_reason);
    if (level.curve) {
      for (double raise = std::max(0.0, coarse - coarse_raise_step + raise_step); raise < coarse - 1e-12;
           raise += raise_step) {
        if (LevelResult finer = try_height(terrain, body, problem, raise, hit_x, reach_reason); finer.curve) {
          return *finer.curve;
        }
      }
      return *level.curve;
    }
    // Raising further only takes the curve further from the hip's reach once, after heights the leg could
    // follow, no widening can be followed any more.
    if (level.any_followable) ever_followable = true;
    if (ever_followable && !level.any_followable) break;
  }
  char text[256];
  if (std::isnan(hit_x)) {
    std::snprintf(text, sizeof text, "the swing leg cannot follow any swing curve (%s)",
                  reach_reason.c_str());
  } else {
    std::snprintf(text, sizeof text,
                  "no swing curve clears the terrain at x = %.3f m within the leg's reach (%s)", hit_x,
                  reach_reason.empty() ? "curve too high" : reach_reason.c_str());
  }
  return Error::infeasible(text).at_x(hit_x);
}

}  // namespace stride
