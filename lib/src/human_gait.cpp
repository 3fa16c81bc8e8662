// The human gait (Gait::human): the paper's step (step.hpp) with the sagittal determinants of gait and the
// foot rockers, as an overlay on the paper's poses. The rules, and where their numbers come from:
//
// - Stance knee (Saunders, Inman and Eberhart 1953; Perry and Burnfield 2010, loading response): the pelvis
//   sits lower than the paper's straight-legged pelvis, so the stance knee takes 15-20 deg just after the
//   landing (keyframe 3, toe-off of the other foot) and extends toward mid-stance (keyframe 1), and higher at
//   landing, where the heel rocker gives the leg its length: the pelvis's vertical excursion shrinks toward
//   people's 2-5 cm. Offsets from the paper's pelvis height, by keyframe (pelvis_offset_*).
// - Heel rocker (Perry): on level steps the foot lands heel first, pitched toe up (landing_pitch_level, people
//   5-10 deg at initial contact), its heel exactly where the paper's lands, and lowers flat about the fixed heel
//   over the first part of double support (heel_rocker_share; foot flat at about 8 % of the cycle in Perry).
//   Going down stairs the forefoot lands first (Riener 2002, McFadyen and Winter 1988) and the heel lowers about
//   the fixed toe; going up the foot lands flat (the paper's).
// - Swing (Winter 1991: knee 60-70 deg at its peak in initial swing; minimum toe clearance 1-2 cm in mid-swing,
//   Winter, Moosabhoy and Gard 2006): the passing foot rises above the paper's path in initial swing (its ankle
//   raised by swing_lift_level at a third of the phase, the foot's pitch unchanged), so the knee folds further
//   and the toe leaves the ground upward; as it passes the stance foot it pitches toe-down by mid_swing_pitch
//   about its ankle, its toe then about 1.5 cm above the ground it clears by the body's lift height.
// Every change keeps the feet on or above the paper's paths (the paper checked those against the terrain): the
// landing foot turns toe up about the paper's heel (or heel up about its toe), the swing foot is lifted, and
// the toe-down pitch in mid-swing stays within the lift above the terrain under keyframe 1.

#include "human_gait.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "stride/skeleton.hpp"
#include "stride/terrain.hpp"

namespace stride {

namespace {

constexpr double pi = 3.14159265358979323846;

// Pelvis offsets from the paper's height, m: at keyframe 1 (every step's start and end, so steps join), and by
// step case at keyframe 2 (landing) and keyframe 3 (toe-off of the other foot).
constexpr double pelvis_offset_keyframe1 = -0.002;
struct PelvisOffsets {
  double kf2, kf3;
};
constexpr PelvisOffsets pelvis_offsets_level{0.012, -0.010};
constexpr PelvisOffsets pelvis_offsets_up{0.0, -0.006};
constexpr PelvisOffsets pelvis_offsets_down{0.006, -0.004};
constexpr double landing_pitch_level = 9.5 * degrees;  // heel first, toe up
constexpr double landing_pitch_down = -10 * degrees;   // forefoot first going down
constexpr double heel_rocker_share = 0.6;              // of double support until the foot is flat
constexpr double landing_pitch_start = 0.5;            // of the landing phase where the foot starts to pitch
constexpr double swing_lift_level = 0.08;              // m
constexpr double swing_lift_stairs = 0.03;             // m: the knee is folded far already
// The swing ankle dorsiflexes at most this share of its range (the lifted foot pitches toe-down for it).
constexpr double swing_ankle_share = 0.95;
constexpr double mid_swing_pitch = 4 * degrees;  // toe down (and 4 deg of margin for the ankle at KF1)
constexpr double mid_swing_window = 0.2;         // of the land / pass phase next to keyframe 1
constexpr double level_ground_ahead = 0.5;  // m ahead of the toe that must be level for the toe-down to carry
// The standing trailing knee never straightens past this (terminal stance, Perry: about 5 deg): the heel rises
// instead, so the knee never snaps straight (its turning speed grows without bound as a leg nears straight).
constexpr double stance_knee_least = 5 * degrees;
constexpr double stance_knee_ramp = 0.3;  // of the landing phase over which it comes in
constexpr double toe_off_window = 0.3;    // of the passing phase over which toe-off blends into the paper's
// The toes uncurl from their toe-off dorsiflexion over this share of the passing phase (longer than the foot's
// blend: 40 deg of toe in 30% of a brisk passing phase would turn the toe joint at 800 deg/s, and people's toes
// straighten over the early swing). A dorsiflexed toe only lifts the toe tip, so the swing stays clear.
constexpr double toe_uncurl_window = 0.8;
// Where the passing and the landing swing meet at keyframe 1 with other vertical velocities, the overlay
// cancels each side's rate at the join over this share of the phase next to it (set_join_rates,
// cancel_start_rate): the passing swing's last half and the landing swing's first 40 % (it must leave room for
// the landing), so the foot passes keyframe 1 level.
constexpr double kf1_window_pass = 0.5, kf1_window_land = 0.4;
// The shares tried for a step whose joints would leave their ranges at the full amplitudes.
constexpr double shares[] = {1.0, 0.5, 0.25, 0.0};

double smooth(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * (3 - 2 * u);
}
glm::dvec2 rotate(glm::dvec2 v, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * v.x - s * v.y, s * v.x + c * v.y};
}
// The shape that cancels a rate at a join: f(u) = u (1 - u)^2, so f(0) = 0, f'(0) = 1, f(1) = f'(1) = 0, its
// second derivative going evenly from -4 to 2. (A shape of two parabolas needs only 2.4, but its second
// derivative jumps inside the window, where the clocks' timing of each piece by its ends' rates misses the
// joint's speed peak.)
double rate_cancel_shape(double u) {
  if (!(u > 0 && u < 1)) return 0.0;
  return u * (1 - u) * (1 - u);
}
// The offset that cancels a path's rate `rate` (per unit of s) at the phase's start (at its end), over the
// share `window` of the phase next to it: 0 outside the window and at the join itself, its slope -rate there.
double cancel_start_rate(double rate, double s, double window) {
  return -rate * window * rate_cancel_shape(s / window);
}
double cancel_end_rate(double rate, double s, double window) {
  return rate * window * rate_cancel_shape((1 - s) / window);
}

// The swing lift's shape over the passing phase: 0 at both ends, 1 at s = 1/3, leaving steeply.
double lift_shape(double s) { return 6.75 * s * (1 - s) * (1 - s); }

double pelvis_offset(const HumanOverlay& h, Phase phase, double s) {
  switch (phase) {
    case Phase::land:
      return h.pelvis_start + (h.pelvis_kf2 - h.pelvis_start) * smooth(s);
    case Phase::double_support:
      return h.pelvis_kf2 + (h.pelvis_kf3 - h.pelvis_kf2) * smooth(s);
    case Phase::pass:
      return h.pelvis_kf3 + (h.pelvis_end - h.pelvis_kf3) * smooth(s);
    default:
      return 0.0;
  }
}

// A foot turned by `extra` pitch about its heel (extra > 0) or its toe tip (extra < 0), those points fixed.
FootState rock(const Body& body, FootState foot, double extra) {
  if (extra == 0) return foot;
  const double pitch = foot.pitch + extra;
  if (extra > 0) {
    const glm::dvec2 heel = heel_point(body, foot.ankle, foot.pitch);
    foot.ankle = heel - rotate({-body.geometry.heel_length, -body.geometry.ankle_height}, pitch);
  } else {
    foot.ankle = ankle_from_toe(body, toe_point(body, foot.ankle, foot.pitch), pitch);
  }
  foot.pitch = pitch;
  return foot;
}

// rock(), with as much of `extra` as keeps the swinging foot's ankle within its range (bisection: the ankle's
// bend grows steadily with the rocking over the small angles used).
FootState rock_within_range(const Body& body, glm::dvec2 pelvis, const FootState& foot, double extra) {
  auto fits = [&](double e) {
    const FootState f = rock(body, foot, e);
    const Result<LegAngles> leg = solve_leg(body, pelvis, f.ankle, f.pitch);
    return !leg || body.limits.ankle.contains(leg->ankle, 0.0);  // out of reach: the step's checks report it
  };
  if (extra == 0 || fits(extra)) return rock(body, foot, extra);
  double ok = 0, bad = extra;
  for (int i = 0; i < 20; ++i) {
    const double mid = 0.5 * (ok + bad);
    (fits(mid) ? ok : bad) = mid;
  }
  return rock(body, foot, ok);
}

// The least heel rise (pitch closest to `flat`, the foot flat on its surface: 0 on level ground, the slope on
// a slope; not below flat - max_heel_rise) with which a foot rolling about the sole point `toe` (`v` from the
// ankle to it with the foot level) brings its ankle within `reach` of the pelvis; nothing when even the
// highest heel does not.
std::optional<double> heel_rise_to_reach(const Body& body, glm::dvec2 toe, glm::dvec2 v, glm::dvec2 pelvis,
                                         double reach, double flat) {
  auto reaches = [&](double pitch) {
    return glm::length(pelvis - (toe - rotate(v, pitch))) <= reach + reach_tolerance;
  };
  if (reaches(flat)) return flat;
  const double highest_heel = flat - body.limits.max_heel_rise;
  if (!reaches(highest_heel)) return std::nullopt;
  const glm::dvec2 d = toe - pelvis;
  const double rho = glm::length(v), distance = glm::length(d);
  const double phi0 = std::atan2(v.y, v.x), psi = std::atan2(d.y, d.x);
  const double k =
      std::clamp((distance * distance + rho * rho - reach * reach) / (2 * rho * distance), -1.0, 1.0);
  double best = highest_heel;
  for (double sign : {1.0, -1.0}) {
    const double p = std::remainder(psi + sign * std::acos(k) - phi0, 2 * pi);
    if (p <= flat && p > best && reaches(p)) best = p;
  }
  return best;
}

double reach_with_knee(const Body& body, double knee) {
  const double a = body.geometry.thigh, b = body.geometry.shank;
  return std::sqrt(a * a + b * b + 2 * a * b * std::cos(knee));
}

// The standing trailing foot on its forefoot rocker (Perry): the paper's heel rise (about the toe tip) taken
// about the ball instead, which stays where the flat foot put it, the toes flat on the ground (the toe joint
// dorsiflexed by the heel's rise); the heel raised further where the moved pelvis is beyond the leg's reach
// with its knee bent `knee_min`.
Status forefoot_rocker(const Body& body, const StepGeometry& g, StepPose& pose, double knee_min) {
  // At share 0 the paper's roll about the toe tip stays: that step only carries the last step's keyframe-1
  // join out (a long step or a stair up, where the ball's roll cannot reach or passes the ankle's range).
  if (pose.trailing.contact == Contact::none || g.human.share <= 0) return Ok{};
  // On a slope the ball stands where the foot pitched to the slope puts it, and the toes lie on the slope.
  const double flat = g.from.pitch;
  const glm::dvec2 v{ball_length(body), -body.geometry.ankle_height};
  const glm::dvec2 ball = g.trailing_ankle + rotate(v, flat);
  auto needed_with = [&](double knee) {
    return heel_rise_to_reach(body, ball, v, pose.pelvis, reach_with_knee(body, knee), flat);
  };
  std::optional<double> needed = needed_with(knee_min);
  if (!needed) {
    // Rolling about the ball reaches less far than the paper's roll about the toe tip: on a long step the
    // knee then bends less than knee_min, as much as still reaches (bisection: less bend reaches further).
    double reaches = 0, too_bent = knee_min;
    if (!needed_with(0.0)) return Error::unreachable("trailing leg cannot reach the human gait's pelvis");
    for (int i = 0; i < 30; ++i) {
      const double mid = 0.5 * (reaches + too_bent);
      (needed_with(mid) ? reaches : too_bent) = mid;
    }
    needed = needed_with(reaches);
  }
  const double pitch = std::min(pose.trailing.pitch, *needed);
  pose.trailing.pitch = pitch;
  pose.trailing.ankle = ball - rotate(v, pitch);
  pose.trailing.toe = -(pitch - flat);
  pose.trailing.contact = pitch < flat ? Contact::ball : Contact::flat;
  return Ok{};
}

// Toe-off from the forefoot rocker: the passing swing starts where the human foot left the ground and blends
// into the paper's path over the first toe_off_window of the phase, its toes uncurling as it rises.
void leave_from_forefoot(const HumanOverlay& h, StepPose& pose, double s) {
  const double w = 1 - smooth(s / toe_off_window);
  pose.trailing.ankle += w * h.toe_off_ankle_shift;
  pose.trailing.pitch += w * h.toe_off_pitch_shift;
  pose.trailing.toe = (1 - smooth(s / toe_uncurl_window)) * h.toe_off_toe;
  if (s <= 0 && h.toe_off_toe > 0) pose.trailing.contact = Contact::ball;
}

// The passing swing foot raised by `lift`, its pitch kept unless the ankle would then pass swing_ankle_share of
// its dorsiflexion (the shank leans back further as the knee folds): then toe-down as far as that needs, but
// never so far that the toe tip comes lower than the paper's.
void lift_swing_foot(const Body& body, StepPose& pose, double lift) {
  if (lift <= 0) return;
  const FootState paper = pose.trailing;
  pose.trailing.ankle.y += lift;
  const Result<LegAngles> flat = solve_leg(body, pose.pelvis, pose.trailing.ankle, 0.0);
  if (!flat) return;  // out of reach: the step's checks report it
  const double most = flat->hip - flat->knee + swing_ankle_share * body.limits.ankle.max;
  if (pose.trailing.pitch <= most) return;
  // The toe tip's height above the ankle is rho sin(pitch + phi0).
  const double rho = std::hypot(body.geometry.toe_length, body.geometry.ankle_height);
  const double phi0 = std::atan2(-body.geometry.ankle_height, body.geometry.toe_length);
  const double lowest = std::asin(std::clamp(std::sin(paper.pitch + phi0) - lift / rho, -1.0, 1.0)) - phi0;
  pose.trailing.pitch = std::max(most, std::min(paper.pitch, lowest));
}

// A swinging foot whose ankle the lowered pelvis would turn past its range: pitched just enough to keep it at
// the range's edge (as the paper's flat_as_the_ankle_allows does at the paper's pelvis; a fraction of a degree).
void keep_swing_ankle_in_range(const Body& body, glm::dvec2 pelvis, FootState& foot) {
  if (foot.contact != Contact::none) return;
  const Result<LegAngles> flat = solve_leg(body, pelvis, foot.ankle, 0.0);
  if (!flat) return;  // out of reach: the step's checks report it
  const double shank = flat->hip - flat->knee;
  foot.pitch = std::clamp(foot.pitch, shank + body.limits.ankle.min, shank + body.limits.ankle.max);
}

// Going up stairs the swing knee folds no further than people fold it (Riener 2002, Protopapadaki 2007: about
// 90-100 deg): where the paper's swing curve brings the ankle closer to the hip than a 94 deg knee allows (the
// passing swing from the floor onto the first tread rises steeply past the riser just ahead of its toe, and
// its raised curve bulges far above keyframe 1: 121 deg), the ankle moves out along the line from the hip,
// the foot's pitch kept. 94 deg in the sagittal leg: the humanoid's 3D legs, their feet set in to the step
// width, fold up to 5 deg more. Softly: below 84 deg nothing changes, and from there the reach approaches
// the 94 deg knee's without reaching it (C1), so the knee never stops at a clamp. `weight` fades the move
// out toward keyframe 1 (over mid_swing_window of the phase), where the step joins the next, which may be a
// level step or the paper's, so both sides of the join keep the paper's raised foot. The step's checks test
// the moved foot against the terrain. (Going down, moving the foot nearer the nose it passes broke the
// sole rule on 20 cm risers: not done.)
constexpr double stair_swing_knee_free = 84 * degrees, stair_swing_knee_most = 94 * degrees;
void keep_stair_swing_knee(const Body& body, glm::dvec2 pelvis, FootState& foot, double weight) {
  if (foot.contact != Contact::none) return;
  const double least = reach_with_knee(body, stair_swing_knee_most);
  const double width = reach_with_knee(body, stair_swing_knee_free) - least;
  const glm::dvec2 d = foot.ankle - pelvis;
  const double r = glm::length(d);
  if (r >= least + width || r <= 0) return;
  const double reach = least + width * std::exp((r - least) / width - 1);
  foot.ankle = pelvis + d * ((r + weight * (reach - r)) / r);
}

Contact rocker_contact(double pitch) { return pitch > 0 ? Contact::heel : Contact::toe; }

// The sole point a foot touches the ground with: its heel (pitched toe up), toe tip (toe down, or on its toe
// tip), ball (on the forefoot rocker), or its ankle's place for a flat foot, m.
glm::dvec2 contact_point(const Body& body, const FootState& foot, Contact contact) {
  switch (contact) {
    case Contact::heel:
      return heel_point(body, foot.ankle, foot.pitch);
    case Contact::toe:
      return toe_point(body, foot.ankle, foot.pitch);
    case Contact::ball:
      return foot.ankle + rotate({ball_length(body), -body.geometry.ankle_height}, foot.pitch);
    default:
      return foot.ankle;
  }
}

// The share of the phase next to lift-off and landing over which the foot's horizontal speed at the contact
// is taken out. Short: the foot is then within a few millimetres of the ground (people's toe leaves upward and
// the heel meets the ground from above), and the shift it makes is at most 4/27 of the speed times this.
constexpr double no_drag_window = 0.25;

// The horizontal shift that takes out a contact point's horizontal speed `drag` (per unit of s) at s = 0
// (lift-off, from_start) or s = 1 (landing): d (1 - u)^2 with d = -drag s (or drag (1 - s)) and u the
// distance from that end in windows; C1 and 0 at both ends of the window, its slope -drag at the contact.
double no_drag_at_contact(double drag, double s, bool from_start) {
  const double from_end = from_start ? s : 1 - s;
  if (drag == 0 || from_end >= no_drag_window) return 0.0;
  const double u = from_end / no_drag_window;
  return (from_start ? -drag * s : drag * (1 - s)) * (1 - u) * (1 - u);
}

}  // namespace

namespace detail {

Status apply_human_overlay(const Body& body, const StepGeometry& g, Phase phase, double s, StepPose& pose) {
  const HumanOverlay& h = g.human;
  pose.pelvis.y += pelvis_offset(h, phase, s);
  // At toe-off the trailing knee has bent this much (step.cpp's knee_at_toe_off).
  constexpr double knee_at_toe_off = 25 * degrees;
  switch (phase) {
    case Phase::land: {
      // From keyframe 1 (the stance leg as the last step left it, straight or bent) the least knee bend grows
      // to stance_knee_least (scaled by the step's share: at share 0 the paper's stance leg, so a step that
      // cannot take any of the human amplitudes still joins the last one's keyframe 1 instead of falling back
      // to the paper's step, whose stance knee would snap straight in one frame).
      const double knee_min = h.share * stance_knee_least * smooth(s / stance_knee_ramp);
      if (Status st = forefoot_rocker(body, g, pose, knee_min); !st) return st;
      pose.leading.ankle.y += cancel_start_rate(h.kf1_rise_start, s, kf1_window_land);
      const double toe_down = h.toe_down_start * (1 - smooth(s / mid_swing_window));
      pose.leading.pitch -= toe_down;
      keep_swing_ankle_in_range(body, pose.pelvis, pose.leading);
      const double w = smooth((s - landing_pitch_start) / (1 - landing_pitch_start));
      if (g.kind == StepCase::up)
        keep_stair_swing_knee(body, pose.pelvis, pose.leading, smooth(s / mid_swing_window));
      pose.leading = rock_within_range(body, pose.pelvis, pose.leading, w * h.landing_pitch);
      if (s >= 1 && h.landing_pitch != 0) pose.leading.contact = rocker_contact(h.landing_pitch);
      pose.leading.ankle.x += no_drag_at_contact(h.landing_drag, s, false);
      break;
    }
    case Phase::double_support: {
      const double least = h.share * stance_knee_least;
      const double knee_min = least + s * (knee_at_toe_off - least);
      if (Status st = forefoot_rocker(body, g, pose, knee_min); !st) return st;
      const double w = 1 - smooth(s / heel_rocker_share);
      pose.leading = rock(body, pose.leading, w * h.landing_pitch);
      if (w > 0 && h.landing_pitch != 0) pose.leading.contact = rocker_contact(h.landing_pitch);
      break;
    }
    case Phase::pass: {
      leave_from_forefoot(h, pose, s);
      lift_swing_foot(body, pose, h.swing_lift * lift_shape(s));
      pose.trailing.ankle.y += cancel_end_rate(h.kf1_fall_end, s, kf1_window_pass);
      pose.trailing.pitch -= h.toe_down_end * smooth((s - (1 - mid_swing_window)) / mid_swing_window);
      if (g.kind == StepCase::up)
        keep_stair_swing_knee(body, pose.pelvis, pose.trailing, smooth((1 - s) / mid_swing_window));
      keep_swing_ankle_in_range(body, pose.pelvis, pose.trailing);
      pose.trailing.ankle.y -= no_drag_at_contact(h.lift_off_rise, s, true);
      break;
    }
    default:
      break;
  }
  return Ok{};
}

HumanJoin human_keyframe1_join(bool with_terrain) {
  return {pelvis_offset_keyframe1, with_terrain ? mid_swing_pitch : 0.0};
}

}  // namespace detail

namespace {

// The landing leg's knee keeps at least this bend at landing (the landing leg is never pulled straight).
constexpr double landing_knee_least = 3 * degrees;

// The highest pelvis offset at keyframe 2 with which the landing leg reaches its foot, landed `pitch` toe up
// about the paper's heel (or toe down about its toe tip), with its knee bent landing_knee_least, m. The paper's
// pelvis has the lower leg straight there; on a short step that leg is near vertical, so the heel rocker's
// lift of the ankle leaves less room above it than on a long one.
double highest_landing_offset(const Body& body, const StepGeometry& g, double pitch) {
  const FootState landed = rock(body, FootState{g.leading_ankle, g.to.pitch, Contact::flat}, pitch);
  const double reach = reach_with_knee(body, landing_knee_least);
  const double dx = g.pelvis_kf2.x - landed.ankle.x;
  if (std::abs(dx) >= reach) return 0.0;
  return landed.ankle.y + std::sqrt(reach * reach - dx * dx) - g.pelvis_kf2.y;
}

// The overlay at a share of the human amplitudes for the step's case, between the given joins.
HumanOverlay overlay_for(const Body& body, const StepGeometry& g, double share, HumanJoin start,
                         HumanJoin end) {
  const PelvisOffsets& o = g.kind == StepCase::up     ? pelvis_offsets_up
                           : g.kind == StepCase::down ? pelvis_offsets_down
                                                      : pelvis_offsets_level;
  HumanOverlay h;
  h.on = true;
  h.share = share;
  h.pelvis_start = start.pelvis;
  h.pelvis_end = end.pelvis;
  h.toe_down_start = start.toe_down;
  h.toe_down_end = end.toe_down;
  // On a slope (the landing foothold pitched) the foot lands heel first as on level ground, pitched toe up
  // from the slope (people on ramps up to 15-20 deg: Lay, Hass and Gregor 2006), not forefoot first as down
  // stairs: the stair rules are for a foot landing beyond a nose.
  const bool on_slope = g.to.pitch != 0;
  h.landing_pitch = share * (g.kind == StepCase::flat || on_slope ? landing_pitch_level
                             : g.kind == StepCase::down           ? landing_pitch_down
                                                                  : 0.0);
  h.pelvis_kf2 = share * std::min(o.kf2, std::max(0.0, highest_landing_offset(body, g, h.landing_pitch)));
  h.pelvis_kf3 = share * o.kf3;
  h.swing_lift = share * (g.kind == StepCase::flat ? swing_lift_level : swing_lift_stairs);
  return h;
}

// The largest turn of any joint of either leg, the toe joints included (the clocks hold them to
// max_joint_speed too), rad.
double largest_turn(const StepPose& a, const StepPose& b) {
  return std::max({largest_turn(a.trailing_leg, b.trailing_leg), largest_turn(a.leading_leg, b.leading_leg),
                   std::abs(a.trailing.toe - b.trailing.toe), std::abs(a.leading.toe - b.leading.toe)});
}

// Every joint angle the clocks hold to max_joint_speed: both legs' hip, knee and ankle and both toes, rad.
std::array<double, 8> clocked_angles(const StepPose& p) {
  return {p.trailing_leg.hip, p.trailing_leg.knee, p.trailing_leg.ankle, p.trailing.toe,
          p.leading_leg.hip,  p.leading_leg.knee,  p.leading_leg.ankle,  p.leading.toe};
}

// The turn the clock times a piece by, rad: the piece's fastest rate of turning of any joint (per unit of s)
// times its length in s. A span is halved where its two halves turn unevenly (a joint speeding up toward a
// keyframe: a knee straightening at landing), down to eighths of a piece; at the finest level each joint's
// rate is taken at the span's faster end, its speed taken to change evenly across the span (the halves' mean
// rates extrapolated half a half further: 3 b - a). Timing by the faster half alone let such a knee pass the
// limit by 5 % in its last frames.
double fastest_rate(const Body& body, const StepGeometry& g, Phase phase, double s0, const StepPose& start,
                    double s1, const StepPose& end, int depth) {
  const double sm = 0.5 * (s0 + s1);
  const Result<StepPose> middle = step_pose(body, g, phase, sm);
  if (!middle) return largest_turn(start, end) / (s1 - s0);
  const auto a = clocked_angles(start), m = clocked_angles(middle.value()), b = clocked_angles(end);
  double first_half = 0, second_half = 0, extrapolated = 0;
  for (std::size_t j = 0; j < a.size(); ++j) {
    const double first = std::abs(m[j] - a[j]), second = std::abs(b[j] - m[j]);
    first_half = std::max(first_half, first);
    second_half = std::max(second_half, second);
    extrapolated = std::max({extrapolated, 3 * second - first, 3 * first - second});
  }
  constexpr double uneven = 1.1;  // the faster half turns this much more than the slower: halve
  if (depth > 0 && std::max(first_half, second_half) > uneven * std::min(first_half, second_half) + 1e-6) {
    return std::max(fastest_rate(body, g, phase, s0, start, sm, *middle, depth - 1),
                    fastest_rate(body, g, phase, sm, *middle, s1, end, depth - 1));
  }
  return std::max({2 * first_half, 2 * second_half, extrapolated}) / (s1 - s0);
}
double piece_turn(const Body& body, const StepGeometry& g, Phase phase, int i, const StepPose& start,
                  const StepPose& end) {
  const double s0 = piece_edge(i - 1), s1 = piece_edge(i);
  return fastest_rate(body, g, phase, s0, start, s1, end, 2) * (s1 - s0);
}

// How far a foot's sole (heel to ball, ball to toe tip with the toe joint) is above the terrain (negative:
// into it), m.
double sole_clearance(const Body& body, const Terrain& terrain, const FootState& foot) {
  const glm::dvec2 ball = foot.ankle + rotate({ball_length(body), -body.geometry.ankle_height}, foot.pitch);
  const glm::dvec2 tip =
      ball + rotate({body.geometry.toe_length - ball_length(body), 0.0}, foot.pitch + foot.toe);
  return std::min(terrain.lowest_clearance(heel_point(body, foot.ankle, foot.pitch), ball),
                  terrain.lowest_clearance(ball, tip));
}

// The toe-off values of an overlay (step.hpp): the human trailing foot at the end of double support against
// the paper's.
void set_toe_off(const Body& body, StepGeometry& g) {
  g.human.toe_off_ankle_shift = {0, 0};
  g.human.toe_off_pitch_shift = g.human.toe_off_toe = 0;
  StepGeometry paper = g;
  paper.human = HumanOverlay{};
  const Result<StepPose> human_pose = step_pose(body, g, Phase::double_support, 1.0);
  const Result<StepPose> paper_pose = step_pose(body, paper, Phase::double_support, 1.0);
  if (!human_pose || !paper_pose) return;  // the step's checks report it
  g.human.toe_off_ankle_shift = human_pose->trailing.ankle - paper_pose->trailing.ankle;
  g.human.toe_off_pitch_shift = human_pose->trailing.pitch - paper_pose->trailing.pitch;
  g.human.toe_off_toe = human_pose->trailing.toe;
}
// The contact speeds of an overlay (step.hpp, HumanOverlay::lift_off_rise and landing_drag), per unit of s
// (one-sided differences over ds): how much faster the trailing foot's contact point moves along the ground
// than up as the passing swing starts, and the leading foot's contact point's horizontal speed as the landing
// swing ends.
// Only stair steps (up or down) get them: on level steps the swing lift (swing_lift_level) already takes the
// toe up steeply and the landing curve's retraction (step.cpp) meets the ground with no horizontal speed, and
// the lift would cost the brisk level swing time it does not have (the knee folds at the joint-speed limit
// just after toe-off).
void set_contact_speeds(const Body& body, StepGeometry& g) {
  g.human.lift_off_rise = g.human.landing_drag = 0;
  if (g.kind == StepCase::flat) return;
  constexpr double ds = 1e-4;
  const Result<StepPose> toe_off = step_pose(body, g, Phase::pass, 0.0);
  const Result<StepPose> leaving = step_pose(body, g, Phase::pass, ds);
  const Result<StepPose> landed = step_pose(body, g, Phase::land, 1.0);
  const Result<StepPose> landing = step_pose(body, g, Phase::land, 1 - ds);
  if (!toe_off || !leaving || !landed || !landing) return;  // the step's checks report it
  const Contact leaves = toe_off->trailing.contact, lands = landed->leading.contact;
  const glm::dvec2 lift_off =
      (contact_point(body, leaving->trailing, leaves) - contact_point(body, toe_off->trailing, leaves)) / ds;
  g.human.lift_off_rise = std::max(0.0, std::abs(lift_off.x) - lift_off.y);
  g.human.landing_drag =
      (contact_point(body, landed->leading, lands).x - contact_point(body, landing->leading, lands).x) / ds;
}
// The keyframe-1 join rates of an overlay (step.hpp, HumanOverlay::kf1_fall_end and kf1_rise_start), per
// unit of s (one-sided differences over ds), measured with neither cancelled: each phase's path is a function
// of its own progress, so where the passing swing ends and the next step's landing swing begins their rates
// differ (the passing swing comes down into keyframe 1, the landing swing rises out of it: the knee turned
// from extending at 7 rad/s to flexing at 2 in one frame at 1.3 m/s). Each side's rate is taken out next to
// the join (apply_human_overlay), so both meet with the foot level whatever the phases' clocks. Only on level
// steps: a stair's swings keep their paths next to keyframe 1 (cancelling the landing swing's rise would
// flatten it toward the riser it climbs, the passing swing's fall bring it lower near the nose it passes:
// 11 mm into a stair down between the checked piece edges on a random course).
void set_join_rates(const Body& body, StepGeometry& g) {
  HumanOverlay& h = g.human;
  h.kf1_fall_end = h.kf1_rise_start = 0;
  if (g.kind != StepCase::flat) return;
  constexpr double ds = 1e-4;
  const Result<StepPose> passed = step_pose(body, g, Phase::pass, 1.0);
  const Result<StepPose> passing = step_pose(body, g, Phase::pass, 1 - ds);
  const Result<StepPose> raised = step_pose(body, g, Phase::land, 0.0);
  const Result<StepPose> rising = step_pose(body, g, Phase::land, ds);
  if (!passed || !passing || !raised || !rising) return;  // the step's checks report it
  auto above_pelvis = [](const StepPose& p, const FootState& f) { return f.ankle.y - p.pelvis.y; };
  h.kf1_fall_end = (above_pelvis(*passed, passed->trailing) - above_pelvis(*passing, passing->trailing)) / ds;
  h.kf1_rise_start = (above_pelvis(*rising, rising->leading) - above_pelvis(*raised, raised->leading)) / ds;
}
constexpr double sole_tolerance = 0.0005;  // m into the terrain the check lets pass (rounding at contact)

// True when every phase's piece edges are reachable, within the joint ranges and (with a terrain) no sole
// into it; fills the step's turns.
// `hint`: the edge (0 to 3 pieces_per_phase + 2, phase by phase) where the last share tried failed, checked
// first: the shares of one step mostly fail at the same edge (a knee out of range late in the landing), so a
// failing share costs one pose instead of all those before it. The verdict is the same in any order.
bool sound(const Body& body, StepGeometry& g, const Terrain* terrain, int& hint) {
  constexpr Phase phases[] = {Phase::land, Phase::double_support, Phase::pass};
  constexpr int per_phase = pieces_per_phase + 1;
  // The pose at edge e, or nothing where it breaks a rule: out of reach or range, or a sole into the terrain.
  auto edge_pose = [&](int e) -> std::optional<StepPose> {
    const Result<StepPose> pose = step_pose(body, g, phases[e / per_phase], piece_edge(e % per_phase));
    if (!pose || !within_limits(body, pose->trailing_leg) || !within_limits(body, pose->leading_leg))
      return std::nullopt;
    if (terrain && std::min(sole_clearance(body, *terrain, pose->trailing),
                            sole_clearance(body, *terrain, pose->leading)) < -sole_tolerance)
      return std::nullopt;
    return *pose;
  };
  if (hint > 0 && !edge_pose(hint)) return false;
  // Every phase's edges are checked before any piece is timed: on stairs most of the shares tried fail at an
  // edge, and timing a piece (fastest_rate's poses inside it) costs several times its edge.
  std::vector<StepPose> edges;  // phase by phase, per_phase each
  edges.reserve(3 * per_phase);
  for (int e = 0; e < 3 * per_phase; ++e) {
    const std::optional<StepPose> pose = edge_pose(e);
    if (!pose) {
      hint = e;
      return false;
    }
    edges.push_back(*pose);
  }
  for (std::size_t p = 0; p < 3; ++p) {
    const Phase phase = phases[p];
    std::vector<double>& turns = phase == Phase::land             ? g.land_turns
                                 : phase == Phase::double_support ? g.double_support_turns
                                                                  : g.pass_turns;
    turns.clear();
    const StepPose* edge = &edges[p * per_phase];
    // Each piece timed for its fastest part (piece_turn above; step.cpp's paper timing uses the faster half).
    for (int i = 1; i <= pieces_per_phase; ++i)
      turns.push_back(piece_turn(body, g, phase, i, edge[i - 1], edge[i]));
  }
  return true;
}

}  // namespace

StepGeometry with_human_gait(const Body& body, StepGeometry step, HumanJoin start, const Terrain* terrain) {
  const StepGeometry paper = step;
  // The keyframe-1 values at the end carry into the next step: only where nothing ahead of the stance foot
  // rises above its surface (the next swing then starts over level ground; a stair's swing leaves the
  // pelvis and the raised foot as the paper has them).
  HumanJoin keyframe1 = detail::human_keyframe1_join(terrain != nullptr);
  if (terrain) {
    const double ahead = step.to.x + body.geometry.toe_length + level_ground_ahead;
    const double behind = step.to.x - body.geometry.heel_length;
    // On a slope: nothing above the stance foot's surface line.
    const double slope = std::tan(step.to.pitch);
    const glm::dvec2 from{behind, step.to.height + slope * (behind - step.to.x)},
        to{ahead, step.to.height + slope * (ahead - step.to.x)};
    if (-terrain->lowest_clearance(from, to) > 1e-3) keyframe1 = {};
  }
  int hint = 0;
  for (HumanJoin end : {keyframe1, HumanJoin{}}) {
    for (double share : shares) {
      step.human = overlay_for(body, paper, share, start, end);
      set_toe_off(body, step);
      // Where cancelling the keyframe-1 join rates breaks a rule (the flattened swing lower than the checks
      // allow), the step with its joins as the phases make them.
      for (const bool cancel_join_rates : {true, false}) {
        if (cancel_join_rates) {
          set_join_rates(body, step);
        } else {
          HumanOverlay& h = step.human;
          if (h.kf1_fall_end == 0 && h.kf1_rise_start == 0) break;
          h.kf1_fall_end = h.kf1_rise_start = 0;
        }
        set_contact_speeds(body, step);
        if (sound(body, step, terrain, hint)) return step;
        // Where the lifted or shifted foot breaks a rule (a heel shifted back onto the edge just stepped
        // down from), the step without them, as it was.
        if (step.human.lift_off_rise != 0 || step.human.landing_drag != 0) {
          step.human.lift_off_rise = step.human.landing_drag = 0;
          if (sound(body, step, terrain, hint)) return step;
        }
      }
    }
  }
  // The paper's step, timed as the human gait's steps are (piece_turn: its own faster-half timing lets a
  // joint pass the limit).
  StepGeometry fallback = paper;
  return sound(body, fallback, nullptr, hint) ? fallback : with_joint_turns(body, paper);
}

HumanJoin end_join(const StepGeometry& step) {
  return step.human.on ? HumanJoin{step.human.pelvis_end, step.human.toe_down_end} : HumanJoin{};
}

}  // namespace stride
