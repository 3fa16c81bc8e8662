#pragma once
// Motion: a walk sampled at a fixed frame rate, and walk(), which synthesises one from a list of footholds.
//
// The walk starts standing with both feet side by side at the first foothold, the left foot the first to
// stand and the right the first to swing. A short start phase lifts the right foot to keyframe 1; each later
// foothold is one step (step.hpp), feet alternating; after the last step a stop phase sets the trailing foot
// down beside the leading one, and the walk ends standing.

#include <functional>
#include <span>
#include <vector>

#include "stride/body.hpp"
#include "stride/leg_ik.hpp"
#include "stride/result.hpp"
#include "stride/step.hpp"
#include "stride/terrain.hpp"

namespace stride {

enum class Foot { left, right };
const char* to_string(Foot f);  // "left" or "right" (any value other than left reads "right")
inline Foot other(Foot f) { return f == Foot::left ? Foot::right : Foot::left; }

struct Frame {
  double time = 0;        // s from the start of the walk
  glm::dvec2 pelvis{0};   // hip joint centre (both hips project here), engine frame, m
  LegAngles left, right;  // radians, conventions in body.hpp
  Contact left_contact = Contact::flat, right_contact = Contact::flat;
  Phase phase = Phase::start;
  int step = 0;  // 0 for the start phase, i for step i (1-based), steps + 1 for the stop phase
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
  double fps = 30;
  double duration = 0;        // s
  std::vector<Frame> frames;  // at times k / fps, k = 0 .. floor(duration * fps), plus one at `duration`
  std::vector<Footstep>
      footsteps;  // in time order: the two standing feet, then one per step, then the closing one
};

// The points of one leg in a frame (forward kinematics from the pelvis), engine frame, m. Checks nothing,
// as leg_points: a frame with non-finite values gives non-finite points.
LegPoints frame_leg(const Body& body, const Frame& frame, Foot foot);

struct WalkOptions {
  double fps = 30;  // frames per second, in [1, 1000]
  bool operator==(const WalkOptions&) const = default;
};

// Assembles a Motion one piece at a time: the start, steps, the stop. walk() uses it for a whole walk; the
// live walker uses it step by step, reading the new frames after each step. Each step may use its own body
// (the user's speed or lift changed between steps).
class MotionBuilder {
 public:
  // A builder standing at `start`. Fails with ErrorKind::invalid_argument, field "fps", unless fps is in
  // [1, 1000] (WalkOptions); the body is not checked here (walk() and LiveWalker::start validate it).
  static Result<MotionBuilder> create(const Body& body, Foothold start, double fps);
  // Appends a step; its frames are in motion().frames from the returned index on. The step and body are not
  // checked (they come from synthesise_step and a validated body); after finish() it adds nothing and
  // returns motion().frames.size().
  std::size_t add_step(const Body& body, const StepGeometry& step);
  // Appends the stop phase; after it no more steps can be added. A second call adds nothing.
  std::size_t finish();
  const Motion& motion() const { return motion_; }
  Foot next_swing_foot() const { return leading_; }
  double time() const { return time_; }
  Foothold last_foothold() const { return last_; }

 private:
  MotionBuilder(const Body& body, Foothold start, double fps);
  void emit(double t0, const PhaseClock& clock, const std::function<Frame(double s)>& pose_at,
            bool include_end);
  Motion motion_;
  Foot leading_ = Foot::right;
  Foothold last_;
  glm::dvec2 last_raised_{
      0};  // where the last step left its swing foot (keyframe 1 beside the last foothold)
  double time_ = 0;
  int steps_ = 0;
  bool finished_ = false;
};

// Synthesises the walk over the given foothold x positions (ankle x, engine frame, m; at least two,
// increasing). Fails with the step index and x when a foothold is not supported, or a step is infeasible;
// invalid fps, body or footholds give ErrorKind::invalid_argument.
Result<Motion> walk(const Terrain& terrain, const Body& body, std::span<const double> footholds,
                    const WalkOptions& options = {});

}  // namespace stride
