#include "stride/step.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <tuple>
#include <utility>
#include <vector>

#include "human_gait.hpp"

namespace stride {

const char* to_string(StepCase c) {
  switch (c) {
    case StepCase::flat:
      return "flat";
    case StepCase::up:
      return "up";
    case StepCase::down:
      return "down";
  }
  return "?";
}

const char* to_string(Phase p) {
  switch (p) {
    case Phase::start:
      return "start";
    case Phase::land:
      return "land";
    case Phase::double_support:
      return "double_support";
    case Phase::pass:
      return "pass";
    case Phase::stop:
      return "stop";
  }
  return "?";
}

StepCase classify_step(Foothold from, Foothold to) {
  const double rise = to.height - from.height;
  if (rise > level_tolerance) return StepCase::up;
  if (rise < -level_tolerance) return StepCase::down;
  return StepCase::flat;
}

namespace {

double double_support_share(StepCase c) {
  switch (c) {
    case StepCase::flat:
      return 0.20;
    case StepCase::up:
      return 0.25;
    case StepCase::down:
      return 0.30;
  }
  return 0.2;
}

constexpr double min_step_time = 0.5;   // s: at most 120 steps per minute
constexpr double climb_slowdown = 1.5;  // extra share of step time per metre of height change
// The riser the body's stair step times are given for (DESIGN.md's 17/29 reference stairs), m, and the time
// the rule above gives a short step over it, s (GaitPreferences::stair_step_time_up's default).
constexpr double reference_riser = 0.17;
constexpr double reference_stair_time = min_step_time * (1 + climb_slowdown * reference_riser);

// How the body's stair step time for a step's direction scales the rule's time: fully from a reference
// riser on, in proportion to the rise below it (so a small height change is timed nearly as a level step),
// not at all on level ground. Exactly 1 with the default stair times.
double stair_time_scale(const Body& body, double rise) {
  if (!(std::abs(rise) > 0)) return 1.0;
  const double stair_time = rise > 0 ? body.gait.stair_step_time_up : body.gait.stair_step_time_down;
  return 1 + (stair_time / reference_stair_time - 1) * std::min(1.0, std::abs(rise) / reference_riser);
}
// The landing phase takes a little more of the swing than the passing one: the knee has to straighten fully
// before the foot lands, and must not snap straight in the last frame.
constexpr double land_share_of_swing = 0.55;

glm::dvec2 lerp(glm::dvec2 a, glm::dvec2 b, double s) { return a + s * (b - a); }
double lerp(double a, double b, double s) { return a + s * (b - a); }
glm::dvec2 down_along(double angle) { return {std::sin(angle), -std::cos(angle)}; }

Error infeasible(const std::string& what, double x) { return Error::infeasible(what).at_x(x); }

// The value last computed from a few numbers, kept per thread and given again while the numbers are the same
// bit for bit: for parts of a step check that depend on the step only and would otherwise be computed afresh
// at each of hundreds of samples. What it gives is always what computing it anew would give.
template <std::size_t N, typename Value>
class LastComputed {
 public:
  template <typename Compute>
  const Value& get(const std::array<double, N>& key, Compute compute) {
    if (!known_ || std::memcmp(key.data(), key_.data(), sizeof key) != 0) {
      value_ = compute();
      key_ = key;
      known_ = true;
    }
    return value_;
  }

 private:
  std::array<double, N> key_{};
  Value value_{};
  bool known_ = false;
};

// The trailing foot rolls about its toe tip: its ankle for a pitch (absolute; from.pitch is the foot flat on
// its surface, lower pitches raise the heel).
glm::dvec2 rolled_ankle(const Body& body, const StepGeometry& g, double pitch) {
  return ankle_from_toe(body, toe_point(body, g.trailing_ankle, g.from.pitch), pitch);
}

// At toe-off the trailing knee is already bent this much (it starts to fold before the toe leaves the ground,
// and a straight leg could not follow the pelvis forward as the swing starts).
constexpr double knee_at_toe_off = 25 * degrees;

// Hip-to-ankle distance of a leg with the knee bent by `knee`.
double reach_with_knee(const Body& body, double knee) {
  return std::sqrt(body.geometry.thigh * body.geometry.thigh + body.geometry.shank * body.geometry.shank +
                   2 * body.geometry.thigh * body.geometry.shank * std::cos(knee));
}

// The least heel rise (pitch closest to 0, never below -max_heel_rise) with which the trailing ankle comes
// within `reach` of the pelvis. Rolling about the toe tip moves the ankle on a circle around it, so the pitch
// where that circle meets the circle of radius `reach` around the pelvis is found in closed form (this runs
// at every sample and frame of double support).
Result<double> heel_rise_needed(const Body& body, const StepGeometry& g, glm::dvec2 pelvis,
                                double reach_limit) {
  const double flat = g.from.pitch, highest_heel = flat - body.limits.max_heel_rise;
  // What does not depend on the pelvis (the same at every sample of the step's double support).
  struct Roll {
    glm::dvec2 flat_ankle{0}, highest_ankle{0}, toe{0};
    double rho = 0, phi0 = 0;
  };
  thread_local LastComputed<6, Roll> last;
  const Roll& roll =
      last.get({g.trailing_ankle.x, g.trailing_ankle.y, flat, body.limits.max_heel_rise,
                body.geometry.toe_length, body.geometry.ankle_height},
               [&] {
                 return Roll{rolled_ankle(body, g, flat), rolled_ankle(body, g, highest_heel),
                             toe_point(body, g.trailing_ankle, flat),
                             std::hypot(body.geometry.toe_length, body.geometry.ankle_height),
                             std::atan2(-body.geometry.ankle_height, body.geometry.toe_length)};
               });
  auto too_far = [&](glm::dvec2 ankle) {
    return glm::length(pelvis - ankle) > reach_limit + reach_tolerance;
  };
  if (!too_far(roll.flat_ankle)) return flat;
  if (too_far(roll.highest_ankle)) {
    return infeasible("the trailing leg cannot reach the pelvis even with the heel raised", g.from.x);
  }
  // ankle(p) = toe - rho (cos(p + phi0), sin(p + phi0)); |ankle(p) - pelvis| = reach gives
  // cos(p + phi0 - psi) = k with psi the direction from the pelvis to the toe.
  const glm::dvec2 d = roll.toe - pelvis;
  const double rho = roll.rho, distance = glm::length(d);
  const double phi0 = roll.phi0, psi = std::atan2(d.y, d.x);
  const double k = std::clamp(
      (distance * distance + rho * rho - reach_limit * reach_limit) / (2 * rho * distance), -1.0, 1.0);
  constexpr double pi = 3.14159265358979323846;
  double best = highest_heel;  // reaches, as checked above
  for (double sign : {1.0, -1.0}) {
    const double p = std::remainder(psi + sign * std::acos(k) - phi0, 2 * pi);
    if (p <= flat && p > best) best = p;
  }
  return best;
}

// The least heel rise that keeps the trailing ankle's dorsiflexion within `share` of its range with the
// pelvis at `pelvis` (raising the heel plantarflexes the ankle), for a keyframe. How far the ankle bends need
// not fall steadily as the heel rises (near a straight leg the knee folds fast as the ankle nears the hip),
// so the rises are scanned in 2 degree steps and the first that is not too bent is refined by bisection.
// Between keyframes the heel moves by interpolation, never by this search: its answer can jump as the pelvis
// moves.
double heel_rise_for_ankle(const Body& body, const StepGeometry& g, glm::dvec2 pelvis, double share) {
  auto too_bent = [&](double pitch) {
    const Result<LegAngles> leg = solve_leg(body, pelvis, rolled_ankle(body, g, pitch), pitch);
    return leg && leg->ankle > share * body.limits.ankle.max;
  };
  const double flat = g.from.pitch, highest_heel = flat - body.limits.max_heel_rise;
  if (!too_bent(flat)) return flat;
  constexpr double scan_step = 2 * degrees;
  double bent = flat, ok = flat;
  do {
    bent = ok;
    ok = std::max(ok - scan_step, highest_heel);
  } while (too_bent(ok) && ok > highest_heel);
  if (too_bent(ok)) return ok;
  for (int i = 0; i < 40; ++i) {
    const double mid = 0.5 * (ok + bent);
    (too_bent(mid) ? bent : ok) = mid;
  }
  return ok;
}

// How much of its range the trailing ankle may use at KF2 before the heel must rise, and at KF3 (toe-off,
// where the foot is about to push off and swing, a margin is kept).
constexpr double ankle_share_at_kf2 = 0.95, ankle_share_at_kf3 = 0.8;

// Phase 1: the standing trailing heel rises evenly toward its KF2 pitch, which is 0 unless the ankle would
// pass 95% of its dorsiflexion at KF2 (a long step, or going down, where the pelvis sinks far ahead of it).
double land_trailing_pitch(const StepGeometry& g, double s) {
  return g.from.pitch + (g.trailing_pitch_kf2 - g.from.pitch) * s;
}

// Phase 1 pelvis: on the arc around the trailing ankle (radius and angle interpolated, an exact arc when both
// keyframes are at the same distance), or on the line between the keyframes when going down.
// The arc's ends (angle from the vertical and radius at KF1 and KF2) depend only on three points of the step,
// and land_pelvis runs a few hundred times a step check (the swing search's samples, two per landing curve
// tried, the landing phase's checks): the last step's ends are kept, per thread, and used again while the
// three points are the same bit for bit (LastComputed), so every pelvis is the one computed afresh.
struct LandArcEnds {
  double angle1 = 0, angle2 = 0, radius1 = 0, radius2 = 0;
};
const LandArcEnds& land_arc_ends(const StepGeometry& g) {
  thread_local LastComputed<6, LandArcEnds> last;
  return last.get(
      {g.trailing_ankle.x, g.trailing_ankle.y, g.pelvis_kf1.x, g.pelvis_kf1.y, g.pelvis_kf2.x,
       g.pelvis_kf2.y},
      [&] {
        const glm::dvec2 a = g.pelvis_kf1 - g.trailing_ankle, b = g.pelvis_kf2 - g.trailing_ankle;
        return LandArcEnds{std::atan2(a.x, a.y), std::atan2(b.x, b.y), glm::length(a), glm::length(b)};
      });
}
glm::dvec2 land_pelvis(const StepGeometry& g, double s) {
  if (g.kind == StepCase::down) return lerp(g.pelvis_kf1, g.pelvis_kf2, s);
  const LandArcEnds& ends = land_arc_ends(g);
  const double angle = lerp(ends.angle1, ends.angle2, s);
  const double radius = lerp(ends.radius1, ends.radius2, s);
  return g.trailing_ankle + radius * glm::dvec2{std::sin(angle), std::cos(angle)};
}

// Phase 3: the standing leg's angles interpolated, and the pelvis found from them by forward kinematics
// upward from the flat leading foot.
LegAngles pass_leading_angles(const StepGeometry& g, double s) {
  return {lerp(g.leading_kf3.hip, g.leading_next_kf1.hip, s),
          lerp(g.leading_kf3.knee, g.leading_next_kf1.knee, s),
          lerp(g.leading_kf3.ankle, g.leading_next_kf1.ankle, s)};
}
glm::dvec2 pass_pelvis(const Body& body, const StepGeometry& g, double s) {
  const LegAngles a = pass_leading_angles(g, s);
  const double shank = g.to.pitch - a.ankle;  // foot flat on its surface: pitch = shank + ankle
  const double thigh = shank + a.knee;        // thigh = shank + knee
  return g.leading_ankle - body.geometry.shank * down_along(shank) - body.geometry.thigh * down_along(thigh);
}

// Phase 3's swing curve is also laid in the pelvis's frame: the foot's path relative to the hip is what the
// knee follows, so this keeps the knee's folding and unfolding even.
glm::dvec2 pass_ankle(glm::dvec2 pelvis, const CubicBezier& curve, double s) { return pelvis + curve.at(s); }

// Phase 3: the swinging foot's pitch from its ankle joint angle, interpolated between the keyframes, and the
// shank's direction (from the leg solved with the foot flat: the foot's pitch does not move the shank).
double pass_pitch_for(const Body& body, const StepGeometry& g, double s, const LegAngles& flat) {
  // Between the keyframes the ankle dorsiflexes toward 80% of its range (a real foot pulls its toe up in
  // swing to clear the ground), most in mid-swing, and never beyond the range.
  const double between = lerp(g.trailing_ankle_kf3, g.trailing_ankle_next_kf1, s);
  const double toe_up =
      std::max(0.0, 0.8 * body.limits.ankle.max - between) * std::sin(3.14159265358979323846 * s);
  return (flat.hip - flat.knee) + between + toe_up;
}

// A raised foot held at `pitch` (0: level; on a slope the slope's) unless that would take the ankle out of its
// range; then tilted just enough to keep the ankle at the range's edge (from the leg solved with the foot
// flat).
double pitched_as_the_ankle_allows_for(const Body& body, const LegAngles& flat, double pitch) {
  const double shank = flat.hip - flat.knee;
  return shank + std::clamp(pitch - shank, body.limits.ankle.min, body.limits.ankle.max);
}
// The pitch the landing swing holds its foot at (as the ankle allows) at progress s: the trailing foot's slope
// at keyframe 1 turning evenly into the landing foot's slope (both 0 on level ground).
double landing_swing_pitch(const StepGeometry& g, double s) {
  return g.from.pitch + (g.to.pitch - g.from.pitch) * s;
}

// The swinging foot at a sample of a swing search: the leg is solved once with the foot flat, `pitch_for`
// turns that into the foot's pitch, and the ankle joint follows from the pitch without solving again.
template <typename PitchFor>
SwingFoot swing_foot(const Body& body, glm::dvec2 pelvis, glm::dvec2 ankle, PitchFor pitch_for) {
  const Result<LegAngles> flat = solve_leg(body, pelvis, ankle, 0.0);
  if (!flat) return {0.0, flat.error().message};
  LegAngles angles = *flat;
  const double pitch = pitch_for(angles);
  angles.ankle = pitch - (angles.hip - angles.knee);
  return {pitch, limit_violation(body, angles)};
}

// Phase 1's swing curve is laid in the pelvis's frame (engine axes, origin at the moving pelvis), from the
// raised foot at KF1 to the landed foot at KF2. The paper's search moves the first control point (raised and
// widened); the second is set by how the foot lands: on the tangent of the leg's reach circle at KF2, on
// the side that swings the leg back (terminal-swing retraction), as far as makes the foot's horizontal speed
// zero at contact, and lifted with the widening. So the foot comes down without skidding, and where the leg
// lands straight its length approaches the straight leg smoothly (no sudden knee snap in the last frames).
glm::dvec2 land_pelvis(const StepGeometry& g, double s);
CubicBezier land_curve_candidate(const StepGeometry& g, double raise, double widen, double level) {
  // Going down, the pelvis falls along a line while the foot must first clear the upper edge: there the curve
  // is the paper's, in the world frame (land_ankle then ignores the pelvis).
  if (g.kind == StepCase::down) {
    return raised_curve(g.raised_beside_trailing, g.leading_ankle, raise, widen, level);
  }
  const glm::dvec2 start = g.raised_beside_trailing - g.pelvis_kf1, end = g.leading_ankle - g.pelvis_kf2;
  const glm::dvec2 pelvis_velocity = (land_pelvis(g, 1.0) - land_pelvis(g, 1.0 - 1e-6)) / 1e-6;
  const glm::dvec2 forward_tangent = glm::dvec2{-end.y, end.x} / glm::length(end);
  const double retraction = forward_tangent.x > 0.1 ? pelvis_velocity.x / (3 * forward_tangent.x) : 0.0;
  CubicBezier c = raised_curve(start, end, raise, widen, level);
  // Widening also lifts the second control point, by half the raise at most, so a curve can stay high until
  // late (a block just before the landing foot). Its horizontal offset is kept: the foot still meets the
  // ground with no horizontal speed, only coming down more steeply.
  c.p2 = end + retraction * forward_tangent + glm::dvec2{0.0, 0.5 * std::min(widen, 1.0) * raise};
  return c;
}
// Phase 1's ankle: on the landing curve, in the world frame going down, else in the pelvis's frame.
glm::dvec2 land_ankle(const StepGeometry& g, glm::dvec2 pelvis, double s) {
  return g.kind == StepCase::down ? g.land_curve.at(s) : pelvis + g.land_curve.at(s);
}
// KF3's pelvis x as a share of the step: the pelvis covers the second half of the step at an even mean speed
// through double support (d of the step's time) and the pass phase.
double kf3_share(double d) { return 0.5 + 0.5 * d / (d + (1 - land_share_of_swing) * (1 - d)); }

// The largest turn of any joint of either leg from one pose to the next, rad.
double largest_turn(const StepPose& a, const StepPose& b) {
  return std::max(largest_turn(a.trailing_leg, b.trailing_leg), largest_turn(a.leading_leg, b.leading_leg));
}

// The turn the clock times piece i (from edge i - 1 to edge i, poses a and b) by, rad: twice the larger of the
// turns over its two halves, so a joint that turns unevenly within the piece (a knee straightening toward the
// leg's full length turns fastest at the end) is timed for its faster half, not for the piece's mean.
double piece_turn(const Body& body, const StepGeometry& g, Phase phase, int i, const StepPose& a,
                  const StepPose& b) {
  const Result<StepPose> middle = step_pose(body, g, phase, 0.5 * (piece_edge(i - 1) + piece_edge(i)));
  if (!middle) return largest_turn(a, b);
  return 2 * std::max(largest_turn(a, *middle), largest_turn(*middle, b));
}

// Which legs a phase check looks at: both (the poses step_pose makes), or in the landing phase only the
// standing (trailing) leg, which needs no swing curve, or only the swinging (leading) one, for a step whose
// standing leg was checked already (check_step: the same poses, so the same verdict and the same error).
enum class Legs { both, landing_stance, landing_swing };

// The landing phase's swinging leg at s as step_pose makes it (the pelvis's x, and what is wrong with the
// leg: empty when nothing is).
std::string landing_swing_problem(const Body& body, const StepGeometry& g, double s, double& x) {
  const glm::dvec2 pelvis = land_pelvis(g, s), ankle = land_ankle(g, pelvis, s);
  x = pelvis.x;
  const Result<LegAngles> flat = solve_leg(body, pelvis, ankle, 0.0);
  if (!flat) return flat.error().message;
  LegAngles leg = *flat;
  leg.ankle = (s < 1 ? pitched_as_the_ankle_allows_for(body, *flat, landing_swing_pitch(g, s)) : g.to.pitch) -
              (leg.hip - leg.knee);
  if (auto v = limit_violation(body, leg); !v.empty()) return "leading leg " + v;
  return {};
}

// The first point of a phase (checked at the pieces_per_phase + 1 piece edges) where a leg is out of
// reach or out of its joint range, among the legs named. With both legs, `turns`, when given, receives each
// piece's largest joint turn.
std::optional<Error> phase_violation(const Body& body, const StepGeometry& g, Phase phase, Legs legs,
                                     std::vector<double>* turns = nullptr) {
  std::optional<StepPose> last;
  if (turns) turns->clear();
  for (int i = 0; i <= pieces_per_phase; ++i) {
    const double s = piece_edge(i);
    std::string problem;
    double x = g.from.x;
    if (legs == Legs::landing_stance) {
      const glm::dvec2 pelvis = land_pelvis(g, s);
      const double heel = land_trailing_pitch(g, s);
      const Result<LegAngles> leg = solve_leg(body, pelvis, rolled_ankle(body, g, heel), heel);
      x = pelvis.x;
      if (!leg) {
        problem = "trailing leg " + leg.error().message;
      } else if (auto v = limit_violation(body, *leg); !v.empty()) {
        problem = "trailing leg " + v;
      }
    } else if (legs == Legs::landing_swing) {
      problem = landing_swing_problem(body, g, s, x);
    } else {
      const Result<StepPose> pose = step_pose(body, g, phase, s);
      if (!pose) {
        problem = pose.error().message;
      } else if (auto v = limit_violation(body, pose->trailing_leg); !v.empty()) {
        problem = "trailing leg " + v;
      } else if (auto w = limit_violation(body, pose->leading_leg); !w.empty()) {
        problem = "leading leg " + w;
      }
      if (pose) x = pose->pelvis.x;
      if (pose && turns) {
        if (last) turns->push_back(piece_turn(body, g, phase, i, *last, *pose));
        last = *pose;
      }
    }
    if (!problem.empty()) {
      char text[256];
      std::snprintf(text, sizeof text, "%s phase at %.0f%%: %s", to_string(phase), 100.0 * s,
                    problem.c_str());
      return infeasible(text, x);
    }
  }
  return std::nullopt;
}

}  // namespace

StepTiming step_timing(const Body& body, Foothold from, Foothold to) {
  const StepCase kind = classify_step(from, to);
  const double rise = to.height - from.height;
  const double total = std::max(std::abs(to.x - from.x) / body.gait.speed, min_step_time) *
                       (1 + climb_slowdown * std::abs(rise)) * stair_time_scale(body, rise);
  StepTiming t;
  t.double_support = double_support_share(kind) * total;
  t.land = land_share_of_swing * (total - t.double_support);
  t.pass = total - t.land - t.double_support;
  return t;
}

double piece_edge(int i) {
  constexpr double pi = 3.14159265358979323846;
  if (i <= 0) return 0.0;
  if (i >= pieces_per_phase) return 1.0;
  return 0.5 - 0.5 * std::cos(pi * i / pieces_per_phase);
}

double PhaseClock::progress_at(double t) const {
  if (knots.size() != pieces_per_phase + 1) return 1.0;
  if (std::isnan(t)) return 0.0;
  t = std::clamp(t, 0.0, knots.back());
  const int i = std::clamp(static_cast<int>(std::upper_bound(knots.begin(), knots.end(), t) - knots.begin()),
                           1, pieces_per_phase);
  const double t0 = knots[static_cast<std::size_t>(i - 1)], t1 = knots[static_cast<std::size_t>(i)];
  const double within = t1 > t0 ? (t - t0) / (t1 - t0) : 1.0;
  return piece_edge(i - 1) + within * (piece_edge(i) - piece_edge(i - 1));
}

PhaseClock phase_clock(const Body& body, const std::vector<double>& turns, double preferred_duration) {
  PhaseClock clock;
  if (!std::isfinite(preferred_duration) || preferred_duration < 0) preferred_duration = 0;
  clock.knots.reserve(pieces_per_phase + 1);
  clock.knots.push_back(0.0);
  for (int i = 0; i < pieces_per_phase; ++i) {
    // Without turns (a phase that was not sampled), the preferred timing alone.
    const double turn = turns.size() == pieces_per_phase ? turns[static_cast<std::size_t>(i)] : 0.0;
    const double preferred = preferred_duration * (piece_edge(i + 1) - piece_edge(i));
    clock.knots.push_back(clock.knots.back() + std::max(preferred, turn / body.limits.max_joint_speed));
  }
  return clock;
}

namespace {
// The human gait's level steps keep their preferred step time (issue 11: the walk's measured speed is the
// speed asked). The pieces where a joint would pass max_joint_speed take the time they need, as in every
// step; the others give it back, the preferred durations of all three phases scaled by one factor k (a piece
// then lasts max(k x its preferred time, the time its joints need)), the largest k <= 1 with which the step
// takes no longer than preferred. k never goes below least_time_share: no piece runs more than 1 / 0.6 of
// its preferred rate (the swing's phases would otherwise give the stance phases' time away). Stair steps
// keep the stretched timing (their preferred time is already slower, step_timing).
constexpr double least_time_share = 0.6;
double time_share_for_preferred_total(const Body& body, const StepGeometry& step,
                                      const StepTiming& preferred) {
  // Each piece's preferred duration and the time its joints need at the limit, for all three phases.
  struct Piece {
    double preferred, needs;
  };
  std::array<Piece, 3 * pieces_per_phase> pieces{};
  std::size_t n = 0;
  for (const auto& [turns, duration] : {std::pair{&step.land_turns, preferred.land},
                                        std::pair{&step.double_support_turns, preferred.double_support},
                                        std::pair{&step.pass_turns, preferred.pass}}) {
    for (int i = 0; i < pieces_per_phase; ++i) {
      const double turn = turns->size() == pieces_per_phase ? (*turns)[static_cast<std::size_t>(i)] : 0.0;
      pieces[n++] = {duration * (piece_edge(i + 1) - piece_edge(i)), turn / body.limits.max_joint_speed};
    }
  }
  // The step's duration with the preferred durations scaled by k (phase_clock's pieces, summed).
  auto total_at = [&](double k) {
    double total = 0;
    for (const Piece& p : pieces) total += std::max(k * p.preferred, p.needs);
    return total;
  };
  const double want = preferred.total();
  if (total_at(1.0) <= want) return 1.0;
  if (total_at(least_time_share) >= want) return least_time_share;
  double fits = least_time_share, too_long = 1.0;  // bisection: total_at grows with k
  for (int i = 0; i < 30; ++i) {
    const double mid = 0.5 * (fits + too_long);
    (total_at(mid) <= want ? fits : too_long) = mid;
  }
  return fits;
}
}  // namespace

// The human gait's level step may be as short as human_least_level_step_time (body.hpp: people's step time
// at the speed asked, 0.43 s at 1.8 m/s) where step_timing's rule stops at 0.5 s (120 steps a minute): its
// preferred timing scaled to that shorter floor. Every factor of step_timing's multiplies the floored time,
// so scaling the phases is exact (and the scale is exactly 1 for a step the floor does not shorten).
StepTiming preferred_step_timing(const Body& body, const StepGeometry& step) {
  StepTiming t = step_timing(body, step.from, step.to);
  if (!(step.human.on && step.kind == StepCase::flat)) return t;
  const double at_speed = std::abs(step.to.x - step.from.x) / body.gait.speed;
  const double scale =
      std::max(at_speed, human_least_level_step_time(body)) / std::max(at_speed, min_step_time);
  t.land *= scale;
  t.double_support *= scale;
  t.pass *= scale;
  return t;
}

StepClocks step_clocks(const Body& body, const StepGeometry& step) {
  const StepTiming preferred = preferred_step_timing(body, step);
  const double k = step.human.on && step.kind == StepCase::flat
                       ? time_share_for_preferred_total(body, step, preferred)
                       : 1.0;
  return {phase_clock(body, step.land_turns, k * preferred.land),
          phase_clock(body, step.double_support_turns, k * preferred.double_support),
          phase_clock(body, step.pass_turns, k * preferred.pass)};
}

double flat_as_the_ankle_allows(const Body& body, glm::dvec2 hip, glm::dvec2 ankle) {
  return pitched_as_the_ankle_allows(body, hip, ankle, 0.0);
}

double pitched_as_the_ankle_allows(const Body& body, glm::dvec2 hip, glm::dvec2 ankle, double pitch) {
  const Result<LegAngles> leg = solve_leg(body, hip, ankle, 0.0);
  if (!leg) return pitch;  // out of reach: the caller's leg check reports it
  return pitched_as_the_ankle_allows_for(body, *leg, pitch);
}

glm::dvec2 standing_ankle(const Body& body, Foothold hold) {
  return {hold.x, hold.height + body.geometry.ankle_height / std::cos(hold.pitch)};
}

double keyframe1_lift(const Terrain& terrain, const Body& body, Foothold stance) {
  // The highest terrain from half a foot length behind the heel to half a foot length ahead of the toe (a
  // horizontal segment at height 0 clears the terrain by minus that height). Ahead: a riser or block just in
  // front of the stance foot is passed high. Behind: where the stance foot has just stepped down past a stair
  // nose, the swing foot passes above the nose it comes from instead of having to drop right behind it.
  const double ahead = stance.x + body.geometry.toe_length + 0.5 * body.foot_length();
  const double behind = stance.x - body.geometry.heel_length - 0.5 * body.foot_length();
  // On a slope heights count from the stance foot's surface line, which the raised foot is parallel to.
  const double slope = std::tan(stance.pitch);
  const double line_behind = stance.height + slope * (behind - stance.x),
               line_ahead = stance.height + slope * (ahead - stance.x);
  // Over terrain higher than the stance surface (a riser, a block) the sole passes by the lift height plus
  // the swing clearance: the swing curve leaves keyframe 1 sagging a little before it rises.
  const double above = std::max(0.0, -terrain.lowest_clearance({behind, line_behind}, {ahead, line_ahead}));
  return body.gait.lift_height + above + (above > level_tolerance ? body.gait.clearance : 0.0);
}

std::optional<Foothold> foothold_at(const Terrain& terrain, const Body& body, double x) {
  // The run under the ankle gives the pitch; a foot pitched to it covers [x + a sin p - heel cos p, x + a sin p
  // + toe cos p] (a the ankle height), which must lie on that same run.
  const std::optional<SupportLine> under = terrain.support_surface_at(x);
  if (!under) return std::nullopt;
  const double pitch = under->level() ? 0.0 : under->pitch();
  const double c = std::cos(pitch), shift = body.geometry.ankle_height * std::sin(pitch);
  const std::optional<SupportLine> line =
      terrain.support_line(x + shift - c * body.geometry.heel_length,
                           x + shift + c * body.geometry.toe_length, body.gait.edge_margin);
  if (!line || line->x0 != under->x0) return std::nullopt;
  return Foothold{x, line->height_at(x), pitch};
}

Result<StepPose> step_pose(const Body& body, const StepGeometry& g, Phase phase, double s) {
  s = std::clamp(s, 0.0, 1.0);
  StepPose p;
  // The swinging leg solved with its foot flat, where its pitch was found from that: its hip and knee do not
  // depend on the pitch, so the paper gait's pose takes them from it instead of solving the leg again.
  std::optional<LegAngles> swing_flat;
  switch (phase) {
    case Phase::land: {
      p.pelvis = land_pelvis(g, s);
      const double heel = land_trailing_pitch(g, s);
      p.trailing = {rolled_ankle(body, g, heel), heel, heel < g.from.pitch ? Contact::toe : Contact::flat};
      const glm::dvec2 ankle = land_ankle(g, p.pelvis, s);
      if (Result<LegAngles> flat = solve_leg(body, p.pelvis, ankle, 0.0)) swing_flat = *flat;
      // The swinging foot is held flat, ready to land, unless that would take the ankle out of its range
      // (flat_as_the_ankle_allows; out of reach: 0, and the leg's solution below reports it).
      const double pitch = s < 1 && swing_flat
                               ? pitched_as_the_ankle_allows_for(body, *swing_flat, landing_swing_pitch(g, s))
                               : g.to.pitch;
      p.leading = {ankle, pitch, s < 1 ? Contact::none : Contact::flat};
      break;
    }
    case Phase::double_support: {
      p.pelvis = lerp(g.pelvis_kf2, g.pelvis_kf3, s);
      // The trailing knee's least flexion grows evenly from straight (KF2) to that of toe-off (KF3).
      const double reach = reach_with_knee(body, lerp(0.0, knee_at_toe_off, s));
      const Result<double> needed = heel_rise_needed(body, g, p.pelvis, reach);
      if (!needed) return needed.error();
      // The heel goes from its KF2 pitch toward its KF3 pitch (late: s squared), and rises more where the
      // leg needs it to reach. (No search for the ankle here: how far the ankle bends need not fall steadily
      // as the heel rises, so such a search can jump between answers from one frame to the next; the
      // keyframes hold the ankle's rule, and the checks its range.)
      const double pitch = std::min(*needed, lerp(g.trailing_pitch_kf2, g.trailing_pitch_kf3, s * s));
      p.trailing = {rolled_ankle(body, g, pitch), pitch, pitch < g.from.pitch ? Contact::toe : Contact::flat};
      p.leading = {g.leading_ankle, g.to.pitch, Contact::flat};
      break;
    }
    case Phase::pass: {
      p.pelvis = pass_pelvis(body, g, s);
      const glm::dvec2 ankle = pass_ankle(p.pelvis, g.pass_curve, s);
      if (Result<LegAngles> flat = solve_leg(body, p.pelvis, ankle, 0.0)) swing_flat = *flat;
      // Out of reach: the pitch goes evenly from toe-off to flat, and the leg's solution below reports it.
      const double pitch =
          swing_flat ? pass_pitch_for(body, g, s, *swing_flat) : lerp(g.trailing_pitch_kf3, 0.0, s);
      p.trailing = {ankle, pitch, s > 0 ? Contact::none : Contact::toe};
      p.leading = {g.leading_ankle, g.to.pitch, Contact::flat};
      break;
    }
    case Phase::start:
    case Phase::stop:
      return Error::invalid_argument("phase", "step_pose takes the land, double_support or pass phase");
  }
  if (g.human.on) {
    if (Status st = detail::apply_human_overlay(body, g, phase, s, p); !st) return st.error();
  }
  // solve_leg's angles for the swinging foot at its pitch: the flat solution's hip and knee, the ankle from
  // the pitch (the same numbers; the human overlay moves the feet, so its legs are solved anew).
  const bool reuse_swing = swing_flat && !g.human.on;
  auto swing_at = [&](double pitch) -> Result<LegAngles> {
    LegAngles a = *swing_flat;
    a.ankle = pitch - (a.hip - a.knee);
    return a;
  };
  const Result<LegAngles> trailing = reuse_swing && phase == Phase::pass
                                         ? swing_at(p.trailing.pitch)
                                         : solve_leg(body, p.pelvis, p.trailing.ankle, p.trailing.pitch);
  if (!trailing) return trailing.error();
  const Result<LegAngles> leading = reuse_swing && phase == Phase::land
                                        ? swing_at(p.leading.pitch)
                                        : solve_leg(body, p.pelvis, p.leading.ankle, p.leading.pitch);
  if (!leading) return leading.error();
  p.trailing_leg = *trailing;
  p.leading_leg = *leading;
  return p;
}

namespace {

// The step's footholds: finite, going forward, and each fully supported on one level surface.
std::optional<Error> foothold_problem(const Terrain& terrain, const Body& body, Foothold from, Foothold to) {
  const double dx = to.x - from.x;
  if (!std::isfinite(dx) || !std::isfinite(from.height) || !std::isfinite(to.height)) {
    return infeasible("foothold is not finite", from.x);
  }
  if (dx <= 0) return infeasible("a step must go forward", to.x);
  for (const Foothold* f : {&from, &to}) {
    const std::optional<Foothold> standing = foothold_at(terrain, body, f->x);
    if (!standing || std::abs(standing->height - f->height) > 1e-9 ||
        std::abs(standing->pitch - f->pitch) > 1e-9) {
      char text[256];
      std::snprintf(text, sizeof text,
                    "the foot at x = %.3f m is not fully supported on one straight surface", f->x);
      return infeasible(text, f->x);
    }
  }
  return std::nullopt;
}

// KF1 (both ends of the step) and KF2: the feet's places, the raised swing feet, the pelvis over the standing
// ankle, and KF2's pelvis halfway with the lower foot's leg straight, its trailing heel raised only if the
// ankle needs it.
Result<StepGeometry> keyframes_1_and_2(const Terrain& terrain, const Body& body, Foothold from, Foothold to) {
  const double leg = body.leg_length();
  StepGeometry g;
  g.from = from;
  g.to = to;
  g.kind = classify_step(from, to);
  g.double_support_share = double_support_share(g.kind);
  g.trailing_ankle = standing_ankle(body, from);
  g.leading_ankle = standing_ankle(body, to);
  g.raised_beside_trailing = g.trailing_ankle + glm::dvec2{0, keyframe1_lift(terrain, body, from)};
  g.raised_beside_leading = g.leading_ankle + glm::dvec2{0, keyframe1_lift(terrain, body, to)};
  g.pelvis_kf1 = g.trailing_ankle + glm::dvec2{0, leg};
  g.pelvis_next_kf1 = g.leading_ankle + glm::dvec2{0, leg};

  // KF2: pelvis halfway, the lower foot's leg straight (flat: the lower of the two, so the other one
  // reaches).
  const double half = 0.5 * (to.x - from.x);
  if (half >= leg) return infeasible("the step is longer than two legs can span", to.x);
  const glm::dvec2 lower =
      g.kind == StepCase::up ? g.trailing_ankle
      : g.kind == StepCase::down
          ? g.leading_ankle
          : (g.trailing_ankle.y <= g.leading_ankle.y ? g.trailing_ankle : g.leading_ankle);
  g.pelvis_kf2 = {from.x + half, lower.y + std::sqrt(leg * leg - half * half)};

  // The trailing heel at KF2 (raised only if the ankle needs it).
  g.trailing_pitch_kf2 = heel_rise_for_ankle(body, g, g.pelvis_kf2, ankle_share_at_kf2);
  return g;
}

// KF3's pelvis and trailing heel (step.hpp's rules for up, and for flat and down).
Status place_keyframe_3(const Body& body, StepGeometry& g) {
  const double leg = body.leg_length();
  const double x3 = g.from.x + kf3_share(g.double_support_share) * (g.to.x - g.from.x);
  const double behind_leading = g.to.x - x3;
  const glm::dvec2 on_leading_arc{x3,
                                  g.leading_ankle.y + std::sqrt(leg * leg - behind_leading * behind_leading)};
  if (g.kind == StepCase::up) {
    g.trailing_pitch_kf3 = g.from.pitch - body.limits.max_heel_rise;
    const glm::dvec2 heel_up = rolled_ankle(body, g, g.trailing_pitch_kf3);
    const double ahead = x3 - heel_up.x, reach = reach_with_knee(body, knee_at_toe_off);
    if (std::abs(ahead) >= reach)
      return infeasible("the trailing leg cannot reach the pelvis at toe-off", g.from.x);
    g.pelvis_kf3 = {x3, std::min(heel_up.y + std::sqrt(reach * reach - ahead * ahead), on_leading_arc.y)};
    // Where the leading leg held the pelvis lower, the heel need not rise as far.
    const Result<double> pitch = heel_rise_needed(body, g, g.pelvis_kf3, reach);
    if (!pitch) return pitch.error();
    g.trailing_pitch_kf3 = *pitch;
  } else {
    g.pelvis_kf3 = on_leading_arc;
    const Result<double> pitch =
        heel_rise_needed(body, g, g.pelvis_kf3, reach_with_knee(body, knee_at_toe_off));
    if (!pitch) return pitch.error();
    // Going down the trailing shank leans far forward over its foot: the heel rises further if the ankle
    // would otherwise pass 80% of its dorsiflexion.
    g.trailing_pitch_kf3 = std::min(*pitch, heel_rise_for_ankle(body, g, g.pelvis_kf3, ankle_share_at_kf3));
  }
  return Ok{};
}

// The legs' angles at KF3 and at the next KF1, which phase 3 interpolates between.
Status keyframe_3_angles(const Body& body, StepGeometry& g) {
  const Result<LegAngles> leading_kf3 = solve_leg(body, g.pelvis_kf3, g.leading_ankle, g.to.pitch);
  if (!leading_kf3) return infeasible("keyframe 3: leading leg " + leading_kf3.error().message, g.to.x);
  g.leading_kf3 = *leading_kf3;
  g.leading_next_kf1 = LegAngles{0.0, 0.0, g.to.pitch};  // straight and upright over the foot on its slope
  const Result<LegAngles> trailing_kf3 =
      solve_leg(body, g.pelvis_kf3, rolled_ankle(body, g, g.trailing_pitch_kf3), g.trailing_pitch_kf3);
  if (!trailing_kf3) return infeasible("keyframe 3: trailing leg " + trailing_kf3.error().message, g.from.x);
  g.trailing_ankle_kf3 = trailing_kf3->ankle;
  const Result<LegAngles> trailing_next_kf1 =
      solve_leg(body, g.pelvis_next_kf1, g.raised_beside_leading,
                pitched_as_the_ankle_allows(body, g.pelvis_next_kf1, g.raised_beside_leading, g.to.pitch));
  if (!trailing_next_kf1) {
    return infeasible("keyframe 1: raised leg " + trailing_next_kf1.error().message, g.to.x);
  }
  g.trailing_ankle_next_kf1 = trailing_next_kf1->ankle;
  return Ok{};
}

// The three keyframes of the step (step.hpp), with every leg reachable at each.
Result<StepGeometry> keyframes(const Terrain& terrain, const Body& body, Foothold from, Foothold to) {
  Result<StepGeometry> g = keyframes_1_and_2(terrain, body, from, to);
  if (!g) return g;
  if (Status s = place_keyframe_3(body, *g); !s) return s.error();
  if (Status s = keyframe_3_angles(body, *g); !s) return s.error();
  return g;
}

// A phase's pelvis at the swing search's sample points, computed once for all the candidate curves (and
// computed afresh between them).
class SampledPelvis {
 public:
  SampledPelvis(int samples, std::function<glm::dvec2(double)> pelvis_at)
      : samples_(samples), pelvis_at_(std::move(pelvis_at)) {
    at_.resize(static_cast<std::size_t>(samples) + 1);
    for (int i = 0; i <= samples; ++i)
      at_[static_cast<std::size_t>(i)] = pelvis_at_(static_cast<double>(i) / samples);
  }
  glm::dvec2 operator()(double s) const {
    const double k = s * samples_;
    const long i = std::lround(k);
    return std::abs(k - static_cast<double>(i)) < 1e-9 ? at_[static_cast<std::size_t>(i)] : pelvis_at_(s);
  }

 private:
  int samples_;
  std::function<glm::dvec2(double)> pelvis_at_;
  std::vector<glm::dvec2> at_;
};

// The x ranges of the surfaces a swinging foot leaves from and lands on (where the clearance may ramp down
// to touching).
void set_surfaces(const Terrain& terrain, const StepGeometry& g, SwingProblem& problem) {
  const std::vector<SupportLine> surfaces = terrain.support_surfaces();
  auto surface_around = [&](double x) {
    for (const SupportLine& s : surfaces) {
      if (s.x0 <= x && x <= s.x1) return std::pair{s.x0, s.x1};
    }
    return std::pair{x, x};
  };
  std::tie(problem.leave_from, problem.leave_to) = surface_around(g.from.x);
  std::tie(problem.land_from, problem.land_to) = surface_around(g.to.x);
}

Result<CubicBezier> named(Result<CubicBezier> curve, const char* which) {
  if (curve) return curve;
  Error e = curve.error();
  e.message = std::string(which) + ": " + e.message;
  return e;
}

// Phase 1 swing: the leading ankle from beside the trailing foot (raised) down to its foothold, on a curve
// laid in the pelvis's frame (see land_curve_candidate).
Result<CubicBezier> landing_curve(const Terrain& terrain, const Body& body, const StepGeometry& g) {
  SwingProblem land;
  land.candidate = [&](double raise, double widen, double level) {
    return land_curve_candidate(g, raise, widen, level);
  };
  set_surfaces(terrain, g, land);
  const SampledPelvis pelvis_at(land.samples, [&](double s) { return land_pelvis(g, s); });
  land.ankle_at = [&](double s, const CubicBezier& curve) {
    return g.kind == StepCase::down ? curve.at(s) : pelvis_at(s) + curve.at(s);  // as land_ankle
  };
  land.foot = [&](double s, glm::dvec2 ankle) {
    return swing_foot(body, pelvis_at(s), ankle, [&](const LegAngles& flat) {
      return pitched_as_the_ankle_allows_for(body, flat, landing_swing_pitch(g, s));
    });
  };
  return named(find_swing_curve(terrain, body, land), "landing swing");
}

// Phase 3 swing: the trailing ankle from toe-off to beside the leading foot (raised).
Result<CubicBezier> passing_curve(const Terrain& terrain, const Body& body, const StepGeometry& g) {
  SwingProblem pass;
  const glm::dvec2 toe_off = rolled_ankle(body, g, g.trailing_pitch_kf3);
  pass.candidate = [&](double raise, double widen, double level) {
    return raised_curve(toe_off - g.pelvis_kf3, g.raised_beside_leading - g.pelvis_next_kf1, raise, widen,
                        level);
  };
  const SampledPelvis pelvis_at(pass.samples, [&](double s) { return pass_pelvis(body, g, s); });
  pass.ankle_at = [&](double s, const CubicBezier& curve) { return pass_ankle(pelvis_at(s), curve, s); };
  set_surfaces(terrain, g, pass);
  pass.foot = [&](double s, glm::dvec2 ankle) {
    return swing_foot(body, pelvis_at(s), ankle,
                      [&](const LegAngles& flat) { return pass_pitch_for(body, g, s, flat); });
  };
  return named(find_swing_curve(terrain, body, pass), "passing swing");
}

}  // namespace

namespace {
// synthesise_step's checks, recording the joint turns where `turns` is true (check_step: not).
Result<StepGeometry> built_step(const Terrain& terrain, const Body& body, Foothold from, Foothold to,
                                bool turns) {
  if (std::optional<Error> e = foothold_problem(terrain, body, from, to)) return *e;
  Result<StepGeometry> keyed = keyframes(terrain, body, from, to);
  if (!keyed) return keyed;
  StepGeometry& g = *keyed;
  // What the swing curves do not change is checked first, so a step that fails there costs no curve search:
  // double support whole, and the standing leg of the landing phase.
  if (std::optional<Error> e = phase_violation(body, g, Phase::double_support, Legs::both,
                                               turns ? &g.double_support_turns : nullptr))
    return *e;
  if (std::optional<Error> e = phase_violation(body, g, Phase::land, Legs::landing_stance)) return *e;
  Result<CubicBezier> land_curve = landing_curve(terrain, body, g);
  if (!land_curve) return land_curve.error();
  g.land_curve = *land_curve;
  Result<CubicBezier> pass_curve = passing_curve(terrain, body, g);
  if (!pass_curve) return pass_curve.error();
  g.pass_curve = *pass_curve;
  // Every phase at its piece edges: both legs reachable and within their joint ranges.
  // (Without turns the landing phase's standing leg, checked above with the same poses, is not checked again.)
  if (std::optional<Error> e = phase_violation(body, g, Phase::land, turns ? Legs::both : Legs::landing_swing,
                                               turns ? &g.land_turns : nullptr))
    return *e;
  if (std::optional<Error> e =
          phase_violation(body, g, Phase::pass, Legs::both, turns ? &g.pass_turns : nullptr))
    return *e;
  return keyed;
}
}  // namespace

Result<StepGeometry> synthesise_step(const Terrain& terrain, const Body& body, Foothold from, Foothold to) {
  return built_step(terrain, body, from, to, true);
}

Result<StepGeometry> check_step(const Terrain& terrain, const Body& body, Foothold from, Foothold to) {
  return built_step(terrain, body, from, to, false);
}

StepGeometry with_joint_turns(const Body& body, StepGeometry step) {
  constexpr auto pieces = static_cast<std::size_t>(pieces_per_phase);
  if (step.land_turns.size() == pieces && step.double_support_turns.size() == pieces &&
      step.pass_turns.size() == pieces)
    return step;
  // The same poses synthesise_step times (a checked step has no violation, so each phase runs through).
  (void)phase_violation(body, step, Phase::double_support, Legs::both, &step.double_support_turns);
  (void)phase_violation(body, step, Phase::land, Legs::both, &step.land_turns);
  (void)phase_violation(body, step, Phase::pass, Legs::both, &step.pass_turns);
  return step;
}

}  // namespace stride
