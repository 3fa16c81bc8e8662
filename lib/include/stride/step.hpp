#pragma once
// One step of the walk (paper §4.3–4.4): three keyframes and three interpolation phases.
//
// A step goes from keyframe 1 to the next keyframe 1. Two feet take part: the trailing foot stands at `from`
// when the step begins; the leading foot swings and lands at `to`. (In the next step their roles swap.)
//
// KF1: the trailing leg straight and upright (pelvis right above its ankle), foot flat at `from`; the leading
// foot beside it (same x), flat as the ankle allows, raised by keyframe1_lift.
//
// KF2: the leading foot has just landed flat at `to`. Pelvis x halfway between the ankles, its height by
// Pythagoras with the lower foot's leg straight (flat: either; up: trailing; down: leading). The trailing
// heel is down unless the ankle would pass 95% of its dorsiflexion (a long step, or going down): then it
// rises about the toe as far as that needs.
//
// KF3: the trailing toe is about to leave the ground.
//   flat / down: the pelvis is on the arc of radius leg length around the leading ankle, at
//   x = from + (0.5 + 0.5 d / (d + 0.45 (1 - d))) (to - from), d the double-support share of the step (so the
//   pelvis covers the second half of the step at an even mean speed). The trailing heel rises about its toe
//   just as far as the leg needs to reach the pelvis with its knee bent 25 degrees (the knee starts to fold
//   before toe-off), and further if needed to keep the ankle within 80% of its dorsiflexion.
//   up: the trailing heel first rises about its toe by max_heel_rise, then the pelvis is placed at the same x
//   with the trailing knee bent 25 degrees (IK), or as high as the leading leg allows if that is lower.
//
// Phase 1 (KF1 to KF2): pelvis on the arc around the trailing ankle (flat, up; both keyframes lie on it) or
// on the straight line between them (down); the trailing heel rises evenly from flat to its KF2 pitch; the
// leading ankle follows a swing curve (swing_curve.hpp), the foot held flat unless the ankle would leave its
// range, then tilted just enough to keep it at the range's edge.
//
// Phase 2 (KF2 to KF3, double support): leading foot flat; the pelvis on the straight line from KF2 to KF3
// (the paper calls this an arc between the two keyframes; its figures 15-17 show it straight, so we take the
// arc of infinite radius); the trailing knee's least flexion grows evenly from straight to 25 degrees while
// the trailing heel goes from its KF2 pitch toward its KF3 pitch (s squared), rising further wherever the leg
// needs it to reach the pelvis, so it meets KF3 exactly. Between keyframes the heel is interpolated, never
// searched for: a search for the ankle's bend can jump between answers from one frame to the next.
//
// Phase 3 (KF3 to the next KF1): the leading foot stands; its knee and ankle angles are interpolated linearly
// to the next KF1 (leg straight and upright) and the pelvis follows from them by forward kinematics; the
// trailing ankle swings along a second swing curve to its place beside the leading foot, raised; its ankle
// joint angle goes from its KF3 value to its value at the next KF1, dorsiflexing toward 80% of its range in
// mid-swing to lift the toe, and the foot's pitch follows from it, so the foot trails the shank after toe-off
// as a real one does and the ankle stays within its range.
//
// Timing: each phase runs on a PhaseClock (below), which keeps the preferred timing (step_timing) except
// where a joint would turn faster than the body's max_joint_speed.
//
// Cases: up when the leading sole is more than 1 cm above the trailing one, down when more than 1 cm below,
// flat otherwise.
//
// Slopes (the paper has none; these rules are ours). A foothold on a sloped straight run carries its slope as
// `pitch` (foothold_at), and "flat" above means flat on that surface: the foot pitched to the slope, its sole
// on the surface line, its ankle ankle_height / cos(pitch) above the surface (standing_ankle). So:
//   - KF1: the standing leg straight and upright as on level ground, its ankle taking the slope (dorsiflexed
//     uphill, plantarflexed downhill); the raised swing foot beside it is held parallel to the slope it
//     leaves (as the ankle allows), lifted keyframe1_lift above the stance foot's surface line (on an even
//     slope the body's lift height; terrain above that line, as a riser above a tread, adds the clearance).
//   - The cases stay the paper's uphill and downhill ones by height change (a step on a 5 degree slope or
//     steeper changes height by more than 1 cm), so KF2's straight leg is the lower foot's, KF3 uphill raises
//     the trailing heel first, and the downhill pelvis runs straight in phase 1, as the paper has them.
//   - Heel rise, toe-off and the heel's roll about the toe are measured from the foot flat on its slope (the
//     heel rises up to max_heel_rise from the surface, not from level).
//   - The landing swing turns the foot's pitch evenly from the slope it left to the slope it lands on (as the
//     ankle allows), so it lands flat on the new surface; the passing swing ends parallel to the stance
//     slope. Phase 3's standing leg ends straight and upright over its pitched foot.
//   - The human gait (human_gait.cpp) lands heel first on a slope, pitched toe up from the slope, and rolls
//     its trailing heel about the ball of a foot pitched to the slope, its toes flat on the slope.
//   - Nothing else changes, so a slope the ankle cannot take (uphill the landing foot under a forward-leaning
//     shank dorsiflexes the slope plus the lean: beyond 30 degrees on ramps above about 16 degrees for the
//     default body) is refused by the joint-range checks like any other step, naming the joint.

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <optional>
#include <vector>

#include "stride/body.hpp"
#include "stride/leg_ik.hpp"
#include "stride/result.hpp"
#include "stride/swing_curve.hpp"
#include "stride/terrain.hpp"

namespace stride {

enum class StepCase { flat, up, down };
enum class Phase {
  start,
  land,
  double_support,
  pass,
  stop
};  // start/stop: standing; land/pass: paper's 1 and 3
// How a foot touches the ground: not, with the whole sole, on its toe (the paper: the toe tip stays put),
// on its heel (the human gait's heel rocker: the foot turns about the fixed heel), on its forefoot (the human
// gait's forefoot rocker: the heel risen about the fixed ball, the toes flat on the ground).
enum class Contact { none, flat, toe, heel, ball };

// Names ("flat", "land", ...); "?" for a value outside the enum.
const char* to_string(StepCase c);
const char* to_string(Phase p);

// Where a foot stands: ankle x and the height of the surface under the sole at that x, engine frame, m, and
// the slope of that surface (foothold_at: the straight run the whole sole lies on), rad, positive toe up (0 on
// level ground). The foot stands pitched to the slope, its sole on the surface (standing_ankle).
struct Foothold {
  double x = 0;
  double height = 0;
  double pitch = 0;
};

// The ankle of a foot standing at the foothold, its sole on the surface line: ankle_height above the sole
// along the foot, so ankle_height / cos(pitch) above the surface at its x (on level ground ankle_height).
glm::dvec2 standing_ankle(const Body& body, Foothold hold);

// The height difference that makes a step up or down, m.
inline constexpr double level_tolerance = 0.01;
// flat, up or down by the height change; a non-finite height gives flat (synthesise_step refuses it).
StepCase classify_step(Foothold from, Foothold to);

// Seconds each phase of a step lasts. Rules (the paper leaves timing open; DESIGN.md's reference numbers):
//   step time = max(|to.x − from.x| / speed, 0.5 s) × (1 + 1.5 /m × |height change|) × stair scale: at most
//   120 steps/min, and slower on stairs; the stair scale is 1 + (stair time / 0.6275 s − 1) × min(1, |height
//   change| / 0.17 m), the stair time being the body's stair_step_time_up or _down by the step's direction
//   (1 with their defaults, and on level ground), so a short step up or down a 0.17 m riser takes the body's
//   stair step time; double support = 20% of the step on flat ground (20% of a gait cycle in all,
//   stance:swing 60:40), 25% up, 30% down (stance:swing 65:35 going down stairs); land (phase 1) takes 55% of
//   the rest and pass (phase 3) 45%, so keyframe 1 is near mid-swing and the knee has time to straighten
//   before landing.
struct StepTiming {
  double land = 0, double_support = 0, pass = 0;  // s
  double total() const { return land + double_support + pass; }
};
// The preferred timing; the step's clocks (step_clocks below) stretch it where the joints would turn faster
// than the body's max_joint_speed. Expects a valid body and finite footholds (non-finite ones give NaN
// durations; synthesise_step refuses such steps first).
StepTiming step_timing(const Body& body, Foothold from, Foothold to);

// A phase is checked, and timed, over this many pieces of its progress s. The pieces are finest at the
// phase's ends (edge i at s = (1 - cos(pi i / pieces_per_phase)) / 2), where feet touch down and lift off and
// a leg straightening to its full length turns its knee fastest.
inline constexpr int pieces_per_phase = 32;
double piece_edge(int i);  // s at the start of piece i (piece_edge(pieces_per_phase) = 1); clamped to 0..1

// The human gait's sagittal changes to the paper's step (human_gait.cpp has the rules and their sources). All 0
// (`on` false) in the paper gait, where step_pose gives the paper's poses exactly.
struct HumanOverlay {
  bool on = false;
  double share = 0;  // how much of the human amplitudes the step uses (1 unless its joints needed less)
  // The pelvis's height offset from the paper's, m: at the step's start (keyframe 1), at landing (keyframe 2),
  // at toe-off (keyframe 3) and at the step's end (the next keyframe 1). Negative: lower (the stance knee bends).
  double pelvis_start = 0, pelvis_kf2 = 0, pelvis_kf3 = 0, pelvis_end = 0;
  double landing_pitch = 0;  // leading foot's pitch at contact, rad: > 0 heel first (about the heel), < 0
                             // forefoot first (about the toe tip)
  double swing_lift = 0;     // extra rise of the passing swing foot in initial swing, m
  // Toe-off: the human foot leaves from its forefoot rocker (ankle, pitch and toe joint at keyframe 3), not
  // from the paper's toe tip; the passing swing starts from there and blends into the paper's path.
  glm::dvec2 toe_off_ankle_shift{0};  // human minus paper trailing ankle at keyframe 3, m
  double toe_off_pitch_shift = 0;     // human minus paper trailing foot pitch at keyframe 3, rad
  double toe_off_toe = 0;             // the toe joint's dorsiflexion at keyframe 3 (toes flat), rad
  // Toe-down pitch of the swing foot as it passes the stance foot (keyframe 1), at the step's start (the
  // landing swing) and at its end (the passing swing), rad.
  double toe_down_start = 0, toe_down_end = 0;
  // Contact speeds, per unit of the phase's progress, m: how much faster the trailing foot's contact point
  // (ball or toe tip) would move along the ground than up as the passing swing starts, and the horizontal
  // speed of the leading foot's (heel, toe tip or ankle) as the landing swing ends. The overlay lifts the
  // leaving foot by the first and shifts the landing one against the second near those moments
  // (human_gait.cpp, no_drag_at_contact), so no sole point slides along the ground as it leaves or meets it.
  double lift_off_rise = 0, landing_drag = 0;
  // Keyframe-1 join rates (human_gait.cpp, set_join_rates), per unit of the phase's progress, m: the swing
  // ankle's vertical speed relative to the pelvis at the end of the passing swing and at the start of the
  // landing swing, which the overlay cancels next to keyframe 1 on level steps, so the foot passes it level
  // and the swing leg's joints turn on without a velocity jump there (issue 11's acceleration rule).
  double kf1_fall_end = 0, kf1_rise_start = 0;
};

// What one step of the human gait hands to the next at keyframe 1, so the walk stays continuous.
struct HumanJoin {
  double pelvis = 0;    // pelvis offset, m
  double toe_down = 0;  // swing foot's toe-down pitch, rad
};

// Everything needed to evaluate the step at any moment: plain data, computed once per step.
struct StepGeometry {
  Foothold from, to;
  StepCase kind = StepCase::flat;
  double double_support_share = 0.2;  // d above
  // Hip joint centre at the keyframes, engine frame, m.
  glm::dvec2 pelvis_kf1{0}, pelvis_kf2{0}, pelvis_kf3{0}, pelvis_next_kf1{0};
  glm::dvec2 trailing_ankle{0}, leading_ankle{0};  // flat-footed ankle positions at `from` and `to`
  glm::dvec2 raised_beside_trailing{0};            // leading ankle at KF1
  glm::dvec2 raised_beside_leading{0};             // trailing ankle at the next KF1
  double trailing_pitch_kf2 = 0;                   // trailing foot pitch at KF2 (<= 0: heel up), rad
  double trailing_pitch_kf3 = 0;                   // trailing foot pitch at KF3, rad
  double trailing_ankle_kf3 = 0;                   // trailing ankle joint angle at KF3, rad
  double trailing_ankle_next_kf1 = 0;              // trailing ankle joint angle at the next KF1 (raised), rad
  LegAngles leading_kf3, leading_next_kf1;         // the leading (stance) leg's angles at the ends of phase 3
  CubicBezier land_curve;  // phase 1: leading ankle from KF1 to `to`, relative to the pelvis
  CubicBezier pass_curve;  // phase 3: trailing ankle from its KF3 place to beside `to`
  // The largest turn of any joint of either leg over each of the pieces_per_phase pieces of a phase's
  // progress s (twice the larger of its two halves', so uneven turning within a piece counts; the human gait's
  // toe joint too), rad: what the clocks need to keep every joint within max_joint_speed. (Independent of the
  // body's speed, so a step synthesised once serves any speed.)
  std::vector<double> land_turns, double_support_turns, pass_turns;
  HumanOverlay human;  // the human gait's changes (off: the paper's step)
};

// How a phase's progress s advances with time: knots[i] is the time from the phase's start at which s
// reaches piece_edge(i), and s is linear in time between knots. Each piece lasts its share of the
// preferred phase time, or longer where a joint would otherwise turn faster than max_joint_speed, so the
// walk slows only where it must (a stair swing folding the knee far) and is otherwise on its preferred
// timing.
struct PhaseClock {
  std::vector<double> knots;  // knots.front() = 0, knots.back() = the phase's duration, s
  double duration() const { return knots.empty() ? 0.0 : knots.back(); }
  // s in [0, 1]; t is clamped to [0, duration] and NaN counts as 0; a clock without its pieces_per_phase + 1
  // knots (default-constructed) is complete at once (1).
  double progress_at(double t) const;
};
// Turns of any other size than pieces_per_phase are ignored (the preferred timing alone), as are NaN turns; a
// negative or non-finite preferred duration counts as 0.
PhaseClock phase_clock(const Body& body, const std::vector<double>& turns, double preferred_duration);

struct StepClocks {
  PhaseClock land, double_support, pass;
  double total() const { return land.duration() + double_support.duration() + pass.duration(); }
};
// The preferred timing of a synthesised step: step_timing's, but a level step of the human gait (human.on) may
// take as little as human_least_level_step_time (body.hpp: people's step time at the speed asked, below 0.5 s
// above 1.3 m/s) instead of 0.5 s.
StepTiming preferred_step_timing(const Body& body, const StepGeometry& step);
// The clocks of the three phases from the preferred timing (preferred_step_timing) and the step's joint turns. A level
// step of the human gait keeps its preferred total where it can: the pieces with time to spare run faster (at
// most 1 / 0.6 of their preferred rate) to give the time the fastest pieces need back (step.cpp).
StepClocks step_clocks(const Body& body, const StepGeometry& step);

// The state of one foot at a moment of a step.
struct FootState {
  glm::dvec2 ankle;  // engine frame, m
  double pitch = 0;  // rad, positive toe up
  Contact contact = Contact::none;
  double toe = 0;  // toe (metatarsophalangeal) dorsiflexion relative to the foot, rad (0 in the paper gait)
};

struct StepPose {
  glm::dvec2 pelvis;
  FootState trailing, leading;
  LegAngles trailing_leg, leading_leg;
};

// Builds the step from `from` to `to` on the terrain. Fails with ErrorKind::infeasible and the reason when a
// foot is not fully supported on one straight surface (level or sloped, with its pitch), a keyframe is out of
// reach or breaks a joint limit, or no swing curve clears the terrain within the leg's reach. Checks every
// phase at its pieces_per_phase + 1 piece edges, so a feasible step stays within the joint limits between
// them to within the sampling, and records each piece's joint turns for the clocks. A non-finite foothold or
// a step that does not go forward is infeasible too, with the reason.
Result<StepGeometry> synthesise_step(const Terrain& terrain, const Body& body, Foothold from, Foothold to);
// synthesise_step's verdict and geometry without the joint turns (left empty): what the planner needs to know
// whether a step is feasible, at about two thirds of the cost (the turns need a pose in the middle of every
// piece). with_joint_turns adds them, the same as synthesise_step's, to a step that will be walked.
Result<StepGeometry> check_step(const Terrain& terrain, const Body& body, Foothold from, Foothold to);
// The step with its joint turns recorded as synthesise_step records them (a step that has them is returned as
// it is). Expects a step from check_step or synthesise_step with the same body.
StepGeometry with_joint_turns(const Body& body, StepGeometry step);

// The step made for the human gait (human_gait.cpp): the paper's step with the HumanOverlay at the largest share
// (1, 1/2, 1/4, then 0) with which both legs stay within reach and their joint ranges, and no sole comes more
// than 0.5 mm into the terrain, at every phase's piece edges; it starts where the previous step's join left
// it (`start`) so the walk stays continuous, and ends with the human gait's keyframe-1 values, or with none
// where those break a rule; its joint turns are recomputed for the clocks. Without a terrain (nullptr) the
// changes that may bring a sole lower than the paper's (the toe-down in mid-swing) are left out. Never fails:
// if even share 0 breaks a rule, the overlay is off (the paper's step; the start's join then jumps).
StepGeometry with_human_gait(const Body& body, StepGeometry step, HumanJoin start, const Terrain* terrain);
// The join a human-gait step hands on (its end values; none for a step with the overlay off).
HumanJoin end_join(const StepGeometry& step);

// The pose at progress s in [0, 1] through the given phase (land, double_support or pass) of the step.
// Pure: the same geometry, phase and s give the same pose. s is clamped to [0, 1]; the start and stop phases
// are ErrorKind::invalid_argument; a geometry not made by synthesise_step may give an unreachable error.
Result<StepPose> step_pose(const Body& body, const StepGeometry& step, Phase phase, double s);

// The pitch of a swinging foot with its ankle at `ankle` and the hip at `hip`: flat (0) when the ankle joint
// can hold it so, otherwise tilted just enough to keep the ankle at the edge of its range. Used wherever a
// raised foot is "flat" (keyframe 1, the landing swing, the start and stop), so all of them agree. An ankle
// out of the leg's reach (or a non-finite point) gives 0.
double flat_as_the_ankle_allows(const Body& body, glm::dvec2 hip, glm::dvec2 ankle);
// The same about another pitch (rad): `pitch` when the ankle can hold it, otherwise the nearest pitch within the
// ankle's range. On a slope the raised foot is held parallel to the slope it left or will land on.
double pitched_as_the_ankle_allows(const Body& body, glm::dvec2 hip, glm::dvec2 ankle, double pitch);

// How high the swing sole is above the stance foot's surface at keyframe 1 (beside the stance foot): the
// body's lift_height above the higher of that surface and the terrain from half a foot length behind the heel
// to half a foot length ahead of the toe, plus the body's clearance where that terrain is higher than the
// stance surface, m.
double keyframe1_lift(const Terrain& terrain, const Body& body, Foothold stance);

// The foothold where a foot with its ankle at x would stand: the whole sole, pitched to the straight run under
// the ankle, on that one run (level or sloped; Terrain::support_line) with the body's edge margin, or nothing
// (also for a non-finite x or one beyond the terrain). Its pitch is that run's slope (0 when level).
std::optional<Foothold> foothold_at(const Terrain& terrain, const Body& body, double x);

}  // namespace stride
