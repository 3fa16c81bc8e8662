#pragma once
// Motion: a walk sampled at a fixed frame rate, and walk(), which synthesises one from a list of footholds.
//
// The walk starts standing with both feet side by side at the first foothold, the left foot the first to
// stand and the right the first to swing. A short start phase lifts the right foot to keyframe 1; each later
// foothold is one step (step.hpp), feet alternating; after the last step a stop phase sets the trailing foot
// down beside the leading one, and the walk ends standing.

#include <functional>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "stride/body.hpp"
#include "stride/leg_ik.hpp"
#include "stride/result.hpp"
#include "stride/step.hpp"
#include "stride/terrain.hpp"

namespace stride {

enum class Foot { left, right };

// Which keyframes a walk uses. paper: the paper's (stance leg straight, pelvis a point moving in the sagittal
// plane, rigid foot), kept so its figures can be reproduced. human (the default): the paper's keyframes with
// the determinants of gait (Saunders, Inman and Eberhart 1953) and the foot rockers (Perry): in the sagittal
// plane (lib/src/human_gait.cpp) the stance knee bent 15-20 deg at loading response, the heel landing first and
// the foot lowered about it, the heel rising about the toe joint with the toes flat, a higher swing; out of
// the plane the pelvis turns about the vertical (+-4 deg, the swing side forward at landing), lists (+-5 deg,
// the swing side drops) and shifts 2.25 cm over the standing foot; the feet land 10 cm apart (the hips abduct
// and adduct to put them there); the trunk keeps the thorax level and leans 8 deg forward going up stairs.
enum class Gait { human, paper };
const char* to_string(Gait g);  // "human" or "paper"
// The body as a walk in `gait` plans and times its steps: the same body, but in the paper gait a step length
// left to the gait (auto, 0) becomes the paper's fixed paper_step_length (body.hpp), so the paper gait's
// walks take the steps they always took at every speed; in the human gait auto stays auto and follows the
// speed (preferred_step_length). The planner takes its preferred length from the body it gets, so this is the
// only place the two gaits differ in step length. A given length is kept in both.
Body body_for_gait(Body body, Gait gait);
// The gait named "human" or "paper", or nothing.
std::optional<Gait> gait_from_string(std::string_view name);
const char* to_string(Foot f);  // "left" or "right" (any value other than left reads "right")
inline Foot other(Foot f) { return f == Foot::left ? Foot::right : Foot::left; }

struct Frame {
  double time = 0;        // s from the start of the walk
  glm::dvec2 pelvis{0};   // hip joint centre (both hips project here), engine frame, m
  LegAngles left, right;  // radians, conventions in body.hpp
  Contact left_contact = Contact::flat, right_contact = Contact::flat;
  Phase phase = Phase::start;
  int step = 0;  // 0 for the start phase, i for step i (1-based), steps + 1 for the stop phase
  // Out-of-plane values (the human gait; all 0 in the paper gait), engine frame made 3D (skeleton.hpp: y to
  // the walker's left):
  double pelvis_shift = 0;     // sideways shift of the pelvis centre toward +y, m
  double pelvis_rotation = 0;  // pelvis turn about +z (positive: the right hip forward), rad
  double pelvis_list = 0;      // pelvis roll about +x (positive: the right hip drops), rad
  double trunk_lean = 0;       // the trunk's forward lean, rad
  double ankle_inset = 0;      // each ankle this far inside the line of its hip (a narrower step width), m
  double left_toe = 0, right_toe = 0;  // toe (metatarsophalangeal) dorsiflexion, rad
  const LegAngles& leg(Foot f) const { return f == Foot::left ? left : right; }
  Contact contact(Foot f) const { return f == Foot::left ? left_contact : right_contact; }
};

struct Footstep {
  Foot foot = Foot::left;
  Foothold hold;      // ankle x and surface height, engine frame, m
  double time = 0;    // s when the foot is set down (0 for the two feet standing at the start)
  double length = 0;  // x from the previous foothold (the other foot), m; 0 for the standing feet
  StepCase kind = StepCase::flat;
};

struct Motion {
  Body body;  // the body the walk was made for (at its end, when inputs changed it)
  double fps = 60;
  double duration = 0;        // s
  std::vector<Frame> frames;  // at times k / fps, k = 0 .. floor(duration * fps), plus one at `duration`
  std::vector<Footstep>
      footsteps;  // in time order: the two standing feet, then one per step, then the closing one
};

// The points of one leg in a frame (forward kinematics from the pelvis), engine frame, m. Checks nothing,
// as leg_points: a frame with non-finite values gives non-finite points.
LegPoints frame_leg(const Body& body, const Frame& frame, Foot foot);

struct WalkOptions {
  double fps = 60;          // frames per second, in [1, 1000]
  Gait gait = Gait::human;  // which keyframes (Gait above)
  bool operator==(const WalkOptions&) const = default;
};

// Where a moment is in its step's cycle (the human gait's out-of-plane values follow it): u = 0 at keyframe 1
// (the trailing foot standing alone, the leading one in mid-swing), u_land where the leading foot lands, 1 at
// the next keyframe 1.
struct StepCycle {
  Foot trailing = Foot::left;
  double u = 0, u_land = 0.5;
  double lean_from = 0, lean_to = 0;  // trunk lean at the step's start and end, rad
};

// Assembles a Motion one piece at a time: the start, steps, the stop. walk() uses it for a whole walk; the
// live walker uses it step by step, reading the new frames after each step. Each step may use its own body
// (the user's speed or lift changed between steps).
class MotionBuilder {
 public:
  // A builder standing at `start`. Fails with ErrorKind::invalid_argument, field "fps", unless fps is in
  // [1, 1000] (WalkOptions); the body is not checked here (walk() and LiveWalker::start validate it).
  static Result<MotionBuilder> create(const Body& body, Foothold start, double fps, Gait gait = Gait::human);
  // Appends a step; its frames are in motion().frames from the returned index on. The step and body are not
  // checked (they come from synthesise_step or check_step and a validated body; a step without its joint
  // turns gets them here, with_joint_turns); after finish() it adds nothing and returns motion().frames.size().
  // In the human gait the step is made human first (with_human_gait, step.hpp), its soles checked against
  // `terrain` (the one the step was synthesised on) when given.
  std::size_t add_step(const Body& body, const StepGeometry& step, const Terrain* terrain = nullptr);
  // Appends the stop phase; after it no more steps can be added. A second call adds nothing.
  std::size_t finish();
  const Motion& motion() const { return motion_; }
  Foot next_swing_foot() const { return leading_; }
  double time() const { return time_; }
  Foothold last_foothold() const { return last_; }

 private:
  MotionBuilder(const Body& body, Foothold start, double fps, Gait gait);
  void emit(double t0, const PhaseClock& clock, const std::function<Frame(double s)>& pose_at,
            bool include_end);
  Motion motion_;
  Foot leading_ = Foot::right;
  Foothold last_;
  glm::dvec2 last_raised_{
      0};  // where the last step left its swing foot (keyframe 1 beside the last foothold)
  double time_ = 0;
  int steps_ = 0;
  Gait gait_ = Gait::human;
  StepCycle last_cycle_end_;  // where the last step's cycle ended: the stop ramps the human gait out from it
  double trunk_lean_ = 0;     // the trunk lean the last step ended with, rad
  HumanJoin join_;            // where the last step left the human gait's keyframe-1 values (step.hpp)
  bool finished_ = false;
};

// Synthesises the walk over the given foothold x positions (ankle x, engine frame, m; at least two,
// increasing). Fails with the step index and x when a foothold is not supported, or a step is infeasible;
// invalid fps, body or footholds give ErrorKind::invalid_argument.
Result<Motion> walk(const Terrain& terrain, const Body& body, std::span<const double> footholds,
                    const WalkOptions& options = {});

}  // namespace stride
