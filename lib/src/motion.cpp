#include "stride/motion.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "human_gait.hpp"

namespace stride {

const char* to_string(Foot f) { return f == Foot::left ? "left" : "right"; }

const char* to_string(Gait g) { return g == Gait::paper ? "paper" : "human"; }

Body body_for_gait(Body body, Gait gait) {
  if (gait == Gait::paper && !(body.gait.step_length > 0)) body.gait.step_length = paper_step_length;
  return body;
}

std::optional<Gait> gait_from_string(std::string_view name) {
  if (name == "human") return Gait::human;
  if (name == "paper") return Gait::paper;
  return std::nullopt;
}

LegPoints frame_leg(const Body& body, const Frame& frame, Foot foot) {
  return leg_points(body, frame.pelvis, frame.leg(foot));
}

namespace {
// The human gait's out-of-plane determinants (motion.hpp, Gait). Amplitudes from Saunders, Inman and Eberhart
// (1953) and DESIGN.md's reference numbers: rotation +-4 deg, list +-5 deg, a 4.5 cm sideways excursion.
constexpr double pelvis_rotation_amplitude = 4 * degrees;
constexpr double pelvis_list_amplitude = 5 * degrees;
constexpr double pelvis_shift_amplitude = 0.0225;  // m each side
constexpr double step_width = 0.10;                // between the ankles, m (people: 8-12 cm)
constexpr double lean_going_up = 8 * degrees;      // forward trunk lean going up stairs

double side(Foot f) { return f == Foot::left ? 1.0 : -1.0; }
double smoothstep(double u) { return u * u * (3 - 2 * u); }

// The step's target trunk lean.
double trunk_lean_for(StepCase kind) { return kind == StepCase::up ? lean_going_up : 0.0; }

// Sets the frame's out-of-plane values for its place in the step, all scaled by `scale` (the start and stop
// ramp them in and out). Over a step the pelvis moves from over the trailing foot to over the leading one
// and the list from the leading (swing) side down to the trailing side down, both as cos(pi u); the rotation
// turns the leading hip forward, most at landing (a quarter wave to u_land, another to 1). Each is 0 in
// slope at the step's ends, so successive steps join smoothly.
void add_determinants(Frame& f, const Body& body, const StepCycle& c, double scale) {
  constexpr double pi = 3.14159265358979323846;
  const double wave = std::cos(pi * c.u);
  const double phi =
      c.u < c.u_land ? 0.5 * pi * c.u / c.u_land : 0.5 * pi + 0.5 * pi * (c.u - c.u_land) / (1 - c.u_land);
  f.pelvis_shift = scale * side(c.trailing) * pelvis_shift_amplitude * wave;
  f.pelvis_list = scale * side(c.trailing) * pelvis_list_amplitude * wave;
  f.pelvis_rotation = scale * side(c.trailing) * pelvis_rotation_amplitude * std::sin(phi);
  f.trunk_lean = scale * (c.lean_from + (c.lean_to - c.lean_from) * smoothstep(c.u));
  f.ankle_inset = 0.5 * (body.geometry.hip_width - step_width);
}

constexpr double start_time = 0.4;  // s to lift the first swing foot from standing to keyframe 1
constexpr double stop_time = 0.4;   // s to set the last swing foot down beside the other

// One leg standing flat at `ankle` (on a surface of slope `pitch`, the foot pitched to it), the other `lift`
// (0..1) of the way from its place beside it up to `raised` (its keyframe-1 place, held parallel to the
// slope as the ankle allows): the start and stop phases. The human gait's keyframe-1 join (step.hpp) is
// ramped in (or out) with the lift: the pelvis lowered by `lift` of its offset, the standing knee bent for it,
// and the raised foot pitched toe-down by `lift` of the join's.
Frame standing_frame(const Body& body, glm::dvec2 ankle, double pitch, glm::dvec2 raised_at_kf1,
                     Foot raised_foot, double lift, Phase phase, HumanJoin join = {}) {
  const double pelvis_offset = lift * join.pelvis;
  Frame f;
  f.phase = phase;
  f.pelvis = ankle + glm::dvec2{0, body.leg_length() + pelvis_offset};
  // The standing leg straight and upright, its ankle taking the slope.
  (raised_foot == Foot::left ? f.right : f.left) = LegAngles{0.0, 0.0, pitch};
  if (pelvis_offset != 0) {
    // A lowered pelvis over the flat foot is always within reach.
    (raised_foot == Foot::left ? f.right : f.left) = solve_leg(body, f.pelvis, ankle, pitch).value();
  }
  const glm::dvec2 raised = ankle + lift * (raised_at_kf1 - ankle);
  // The raised leg is always reachable (closer than the straight leg), so the solution is used as it is.
  const LegAngles raised_leg =
      solve_leg(body, f.pelvis, raised,
                pitched_as_the_ankle_allows(body, f.pelvis, raised, pitch) - lift * join.toe_down)
          .value();
  (raised_foot == Foot::left ? f.left : f.right) = raised_leg;
  (raised_foot == Foot::left ? f.left_contact : f.right_contact) =
      lift > 1e-9 ? Contact::none : Contact::flat;
  return f;
}
}  // namespace

namespace {
Status check_fps(double fps) {
  if (!std::isfinite(fps) || fps < 1 || fps > 1000) {
    char text[96];
    std::snprintf(text, sizeof text, "fps must be in [1, 1000] (got %g)", fps);
    return Error::invalid_argument("fps", text);
  }
  return Ok{};
}
}  // namespace

Result<MotionBuilder> MotionBuilder::create(const Body& body, Foothold start, double fps, Gait gait) {
  if (Status s = check_fps(fps); !s) return s.error();
  return MotionBuilder(body, start, fps, gait);
}

MotionBuilder::MotionBuilder(const Body& body, Foothold start, double fps, Gait gait)
    : last_(start), gait_(gait) {
  motion_.body = body;
  motion_.fps = fps;
  motion_.footsteps.push_back({Foot::left, start, 0.0, 0.0, StepCase::flat});
  motion_.footsteps.push_back({Foot::right, start, 0.0, 0.0, StepCase::flat});
  // The start phase is made with the first step: how high the first swing foot lifts depends on the terrain.
}

namespace {
// The join the start phase ramps in: where the first step starts.
HumanJoin end_join_of_start(const StepGeometry& step) {
  return step.human.on ? HumanJoin{step.human.pelvis_start, step.human.toe_down_start} : HumanJoin{};
}
// The largest turn of any joint of either leg between two frames, rad.
double largest_turn(const Frame& a, const Frame& b) {
  return std::max(largest_turn(a.left, b.left), largest_turn(a.right, b.right));
}
// The clock of a start or stop: its preferred duration, longer where lifting or lowering the foot would turn
// a joint faster than the body allows.
PhaseClock lift_clock(const Body& body, const std::function<Frame(double s)>& pose_at, double preferred) {
  std::vector<double> turns;
  Frame last = pose_at(0.0);
  for (int i = 1; i <= pieces_per_phase; ++i) {
    const Frame next = pose_at(piece_edge(i));
    const Frame middle = pose_at(0.5 * (piece_edge(i - 1) + piece_edge(i)));  // timed for its faster half
    turns.push_back(2 * std::max(largest_turn(last, middle), largest_turn(middle, next)));
    last = next;
  }
  return phase_clock(body, turns, preferred);
}
}  // namespace

void MotionBuilder::emit(double t0, const PhaseClock& clock, const std::function<Frame(double s)>& pose_at,
                         bool include_end) {
  // Frame k is at k / fps and belongs to the piece with t0 <= k / fps < t1 (<= t1 for the last piece).
  const double fps = motion_.fps, t1 = t0 + clock.duration();
  for (std::size_t k = motion_.frames.size();; ++k) {
    const double t = static_cast<double>(k) / fps;
    if (t > t1 + 1e-12 || (!include_end && t >= t1 - 1e-12)) break;
    Frame f = pose_at(clock.progress_at(t - t0));
    f.time = t;
    f.step = steps_ + (finished_ ? 1 : 0);
    motion_.frames.push_back(f);
  }
  time_ = t1;
  motion_.duration = t1;
}

std::size_t MotionBuilder::add_step(const Body& body, const StepGeometry& paper_step,
                                    const Terrain* terrain) {
  const std::size_t first = motion_.frames.size();
  if (finished_) return first;
  const bool human = gait_ == Gait::human;
  const HumanJoin joined = steps_ == 0 ? detail::human_keyframe1_join(terrain != nullptr) : join_;
  const StepGeometry step =
      human ? with_human_gait(body, paper_step, joined, terrain) : with_joint_turns(body, paper_step);
  const StepClocks clocks = step_clocks(body, step);
  StepCycle cycle{other(leading_), 0.0, clocks.land.duration() / clocks.total(), trunk_lean_,
                  trunk_lean_for(step.kind)};
  if (steps_ == 0) {
    const glm::dvec2 ankle = step.trailing_ankle, raised = step.raised_beside_trailing;
    const std::function<Frame(double)> lifting = [&](double s) {
      Frame f = standing_frame(body, ankle, step.from.pitch, raised, leading_, s * s, Phase::start,
                               end_join_of_start(step));
      if (human) add_determinants(f, body, cycle, s * s);
      return f;
    };
    emit(0.0, lift_clock(body, lifting, start_time), lifting, false);
  }
  // Where the last step left its swing foot and where this one starts it differ when the body's lift changed
  // between them (a live input): the landing swing then starts from the old place and blends into its own
  // path over the first half of the phase, so the foot does not jump.
  const glm::dvec2 swing_offset = steps_ > 0 ? last_raised_ - step.raised_beside_trailing : glm::dvec2{0};
  ++steps_;
  const Foot leading = leading_, trailing = other(leading_);
  const double total = clocks.total(), land = clocks.land.duration(), both = clocks.double_support.duration();
  auto cycle_at = [&](Phase phase, double s) {
    const double start = phase == Phase::land ? 0.0 : phase == Phase::double_support ? land : land + both;
    const double length = phase == Phase::land             ? land
                          : phase == Phase::double_support ? both
                                                           : total - land - both;
    cycle.u = total > 0 ? std::clamp((start + s * length) / total, 0.0, 1.0) : 0.0;
    return cycle;
  };
  auto frame_of = [&](Phase phase, double s) {
    // A feasible step evaluates at every s (it was checked densely); a pose that fails between the checks
    // keeps the previous frame rather than inventing one.
    Result<StepPose> pose = step_pose(body, step, phase, s);
    if (!pose) return motion_.frames.empty() ? Frame{} : motion_.frames.back();
    if (phase == Phase::land && swing_offset != glm::dvec2{0}) {
      const double u = std::clamp(2 * s, 0.0, 1.0), w = 1 - u * u * (3 - 2 * u);
      const Result<LegAngles> leg =
          solve_leg(body, pose->pelvis, pose->leading.ankle + w * swing_offset, pose->leading.pitch);
      if (leg && within_limits(body, *leg)) pose->leading_leg = *leg;
    }
    Frame f;
    f.phase = phase;
    f.pelvis = pose->pelvis;
    (leading == Foot::left ? f.left : f.right) = pose->leading_leg;
    (trailing == Foot::left ? f.left : f.right) = pose->trailing_leg;
    (leading == Foot::left ? f.left_contact : f.right_contact) = pose->leading.contact;
    (trailing == Foot::left ? f.left_contact : f.right_contact) = pose->trailing.contact;
    (leading == Foot::left ? f.left_toe : f.right_toe) = pose->leading.toe;
    (trailing == Foot::left ? f.left_toe : f.right_toe) = pose->trailing.toe;
    if (human) add_determinants(f, body, cycle_at(phase, s), 1.0);
    return f;
  };
  emit(
      time_, clocks.land, [&](double s) { return frame_of(Phase::land, s); }, false);
  const double length = step.to.x - step.from.x;
  motion_.footsteps.push_back({leading, step.to, time_, length, step.kind});
  emit(
      time_, clocks.double_support, [&](double s) { return frame_of(Phase::double_support, s); }, false);
  emit(
      time_, clocks.pass, [&](double s) { return frame_of(Phase::pass, s); }, false);
  motion_.body = body;
  last_ = step.to;
  last_raised_ = step.raised_beside_leading;
  last_cycle_end_ = cycle_at(Phase::pass, 1.0);
  join_ = end_join(step);
  trunk_lean_ = cycle.lean_to;
  leading_ = trailing;
  return first;
}

std::size_t MotionBuilder::finish() {
  const std::size_t first = motion_.frames.size();
  if (finished_) return first;
  finished_ = true;
  const Body& body = motion_.body;
  const glm::dvec2 ankle = standing_ankle(body, last_);
  const glm::dvec2 raised = steps_ > 0 ? last_raised_ : ankle;
  const Foot lowering = leading_;
  const bool human = gait_ == Gait::human && steps_ > 0;
  const std::function<Frame(double)> lowering_foot = [&](double s) {
    Frame f =
        standing_frame(body, ankle, last_.pitch, raised, lowering, (1 - s) * (1 - s), Phase::stop, join_);
    if (human) add_determinants(f, body, last_cycle_end_, (1 - s) * (1 - s));
    return f;
  };
  emit(time_, lift_clock(body, lowering_foot, stop_time), lowering_foot, true);
  motion_.footsteps.push_back({lowering, last_, time_, 0.0, StepCase::flat});
  // The walk ends standing: a last frame at the duration itself when k / fps did not land on it.
  if (motion_.frames.empty() || motion_.frames.back().time < time_ - 1e-9) {
    Frame f = standing_frame(body, ankle, last_.pitch, raised, lowering, 0.0, Phase::stop);
    if (human) add_determinants(f, body, last_cycle_end_, 0.0);
    f.time = time_;
    f.step = steps_ + 1;
    motion_.frames.push_back(f);
  }
  return first;
}

Result<Motion> walk(const Terrain& terrain, const Body& body, std::span<const double> footholds,
                    const WalkOptions& options) {
  if (Status s = check_fps(options.fps); !s) return s.error();
  if (auto status = body.validate(); !status) return status.error();
  if (footholds.size() < 2) {
    return Error::invalid_argument("footholds", "a walk needs at least two footholds");
  }
  std::vector<Foothold> holds;
  holds.reserve(footholds.size());
  for (std::size_t i = 0; i < footholds.size(); ++i) {
    const double x = footholds[i];
    char text[160];
    if (!std::isfinite(x) || (i > 0 && x <= footholds[i - 1])) {
      std::snprintf(text, sizeof text, "foothold %zu (x = %g) must be finite and ahead of the one before", i,
                    x);
      return Error::invalid_argument("footholds", text).at_x(x).at_step(static_cast<int>(i));
    }
    const std::optional<Foothold> hold = foothold_at(terrain, body, x);
    if (!hold) {
      std::snprintf(text, sizeof text,
                    "foothold %zu at x = %.3f m is not on a straight surface (level or sloped) wide enough "
                    "for the foot",
                    i, x);
      return Error::infeasible(text).in_field("footholds").at_x(x).at_step(static_cast<int>(i));
    }
    holds.push_back(*hold);
  }
  MotionBuilder builder =
      MotionBuilder::create(body, holds.front(), options.fps, options.gait).value();  // fps checked
  for (std::size_t i = 1; i < holds.size(); ++i) {
    // The human gait times its own poses (with_human_gait): the paper step's joint turns are not needed.
    Result<StepGeometry> step = options.gait == Gait::human
                                    ? check_step(terrain, body, holds[i - 1], holds[i])
                                    : synthesise_step(terrain, body, holds[i - 1], holds[i]);
    if (!step) {
      Error e = step.error();
      e.step = static_cast<int>(i);
      e.message = "step " + std::to_string(i) + " (x " + std::to_string(holds[i - 1].x) + " to " +
                  std::to_string(holds[i].x) + "): " + e.message;
      return e;
    }
    builder.add_step(body, *step, &terrain);
  }
  builder.finish();
  return builder.motion();
}

}  // namespace stride
