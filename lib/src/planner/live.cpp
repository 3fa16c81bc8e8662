// LiveWalker: the planner and the engine one step at a time; walk_route runs it to the goal.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "internal.hpp"

namespace stride {

struct LiveWalker::State {
  State(const Terrain& terrain, const Body& body, const PlannerSettings& settings, const Route& route,
        MotionBuilder start, Gait walk_gait)
      : planner(terrain, body, settings, route), builder(std::move(start)), gait(walk_gait) {}
  detail::RoutePlanner planner;
  MotionBuilder builder;
  Gait gait;  // the body is the gait's (body_for_gait), after every input too
  Plan plan;
  std::vector<WalkInput> pending;  // in order of `at`, equal times in the order given
  bool done = false;
};

LiveWalker::LiveWalker(std::unique_ptr<State> state) : state_(std::move(state)) {}
LiveWalker::LiveWalker(LiveWalker&&) noexcept = default;
LiveWalker& LiveWalker::operator=(LiveWalker&&) noexcept = default;
LiveWalker::~LiveWalker() = default;

Result<LiveWalker> LiveWalker::start(const Terrain& terrain, const Body& given_body,
                                     const PlannerSettings& settings, const Route& route,
                                     const WalkOptions& options) {
  const Body body = body_for_gait(given_body, options.gait);
  if (Status s = validate(settings); !s) return s.error();
  if (Status s = validate(route); !s) return s.error();
  if (auto status = body.validate(); !status) return status.error();
  const std::optional<Foothold> start = foothold_at(terrain, body, route.from);
  Result<MotionBuilder> builder =
      MotionBuilder::create(body, start.value_or(Foothold{route.from, 0}), options.fps, options.gait);
  if (!builder) return builder.error();
  if (!start) {
    char text[160];
    std::snprintf(text, sizeof text, "no foot can stand at the route's start x = %.3f m", route.from);
    return Error::invalid_argument("route.from", text).at_x(route.from);
  }
  auto state =
      std::make_unique<State>(terrain, body, settings, route, std::move(builder).value(), options.gait);
  state->plan.footholds.push_back(*start);
  return LiveWalker(std::move(state));
}

namespace {
// The body with the input's values applied.
Body with_input(Body body, const WalkInput& input) {
  if (input.speed) body.gait.speed = *input.speed;
  if (input.step_length) body.gait.step_length = *input.step_length;
  if (input.lift_height) body.gait.lift_height = *input.lift_height;
  return body;
}
}  // namespace

Status LiveWalker::command(const WalkInput& input) {
  char text[200];
  if (!std::isfinite(input.at)) return Error::invalid_argument("at", "input time must be finite");
  if (input.goal && (!std::isfinite(*input.goal) || std::abs(*input.goal) > max_terrain_extent)) {
    std::snprintf(text, sizeof text, "input at t = %g s: goal must be finite and within the terrain limits",
                  input.at);
    return Error::invalid_argument("goal", text);
  }
  if (auto status = with_input(state_->planner.body(), input).validate(); !status) {
    Error e = status.error();
    std::snprintf(text, sizeof text, "input at t = %g s: ", input.at);
    e.message = text + e.message;
    return e;
  }
  auto& pending = state_->pending;
  pending.insert(std::upper_bound(pending.begin(), pending.end(), input,
                                  [](const WalkInput& a, const WalkInput& b) { return a.at < b.at; }),
                 input);
  return Ok{};
}

Result<LiveStep> LiveWalker::next_step() {
  State& s = *state_;
  if (s.done) return Error::invalid_argument("", "the walk is over: no step after the stop");
  // Commands due by the time this step starts.
  const double now = s.builder.time();
  std::size_t due = 0;
  while (due < s.pending.size() && s.pending[due].at <= now + 1e-9) {
    const WalkInput& input = s.pending[due];
    const Body body = body_for_gait(with_input(s.planner.body(), input), s.gait);
    if (body.validate().ok()) s.planner.set_body(body);  // validated by command(); kept safe regardless
    if (input.goal) s.planner.set_goal(*input.goal);
    ++due;
  }
  s.pending.erase(s.pending.begin(), s.pending.begin() + static_cast<std::ptrdiff_t>(due));

  LiveStep out;
  const Foothold here = s.builder.last_foothold();
  out.from = out.to = here;
  if (s.planner.at_goal()) {
    out.foot = s.builder.next_swing_foot();
    out.first_frame = s.builder.finish();
    out.end_frame = s.builder.motion().frames.size();
    out.finished = true;
    s.done = true;
    return out;
  }
  const auto t0 = std::chrono::steady_clock::now();
  Result<std::int64_t> k = s.planner.next(s.plan.stats);
  if (!k) {
    Error e = k.error();
    e.step = static_cast<int>(s.plan.footholds.size());
    return e;
  }
  const StepGeometry* step = s.planner.cache().step(s.planner.current(), *k);
  out.planning_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!step) {  // cannot happen: the planner only commits feasible steps
    return Error::infeasible("the planned step is not feasible")
        .at_x(here.x)
        .at_step(static_cast<int>(s.plan.footholds.size()));
  }
  s.plan.stats.seconds_per_step.push_back(out.planning_seconds);
  out.foot = s.builder.next_swing_foot();
  out.to = step->to;
  out.first_frame = s.builder.add_step(s.planner.body(), *step, &s.planner.cache().terrain());
  out.end_frame = s.builder.motion().frames.size();
  s.planner.advance(*k);
  s.plan.footholds.push_back(step->to);
  return out;
}

bool LiveWalker::done() const { return state_->done; }
const Motion& LiveWalker::motion() const { return state_->builder.motion(); }
const Plan& LiveWalker::plan() const { return state_->plan; }
Foothold LiveWalker::standing() const { return state_->builder.last_foothold(); }
const Body& LiveWalker::body() const { return state_->planner.body(); }
double LiveWalker::goal() const { return state_->planner.goal(); }
double LiveWalker::time() const { return state_->builder.time(); }

Result<Motion> walk_route(const Terrain& terrain, const Body& body, const PlannerSettings& settings,
                          const Route& route, const std::vector<WalkInput>& inputs,
                          const WalkOptions& options) {
  Result<LiveWalker> walker = LiveWalker::start(terrain, body, settings, route, options);
  if (!walker) return walker.error();
  for (const WalkInput& input : inputs) {
    if (Status s = walker->command(input); !s) return s.error();
  }
  while (!walker->done()) {
    Result<LiveStep> step = walker->next_step();
    if (!step) return step.error();
  }
  return walker->motion();
}

}  // namespace stride
