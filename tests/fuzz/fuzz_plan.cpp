// Fuzz target: terrain construction, planning and synthesis (stride::motion only). The bytes become a few
// terrain features (sometimes with NaN, infinite, huge or denormal values), a body with a varied step length
// and speed, planner settings with a small node budget and a short time budget, a short route and, half the
// time, a couple of user inputs; then Terrain::from_features, plan_route and walk(), or walk_route with the
// inputs. Beyond "no crash, no leak, no UB, no hang" it checks what the headers promise:
//   - a failure carries a message (and no_plan / invalid_argument / infeasible as documented);
//   - a plan starts at route.from, its footholds go forward and each is one a foot can stand on;
//   - walk() over a plan the planner found succeeds (the planner's feasibility is synthesise_step's);
//   - every frame is finite, frame times never go back, footsteps are in time order.
// Any broken promise aborts (a crash for libFuzzer).

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "byte_reader.hpp"
#include "stride/planner.hpp"
#include "stride/stride.hpp"

namespace {

using stride::fuzz::ByteReader;

[[noreturn]] void broken(const char* what, const std::string& detail = {}) {
  std::fprintf(stderr, "fuzz_plan: %s\n%s\n", what, detail.c_str());
  std::abort();
}

stride::TerrainFeature read_feature(ByteReader& r) {
  using F = stride::TerrainFeature;
  switch (r.u8() % 6) {
    case 0:
      return F::flat(r.value(0.05, 3.0));
    case 1:
      return F::step(r.value(-0.4, 0.4));
    case 2:
      return F::stairs(1 + r.u8() % 6, r.value(-0.25, 0.25), r.value(0.1, 0.5));
    case 3:
      return F::block(r.value(0.02, 0.6), r.value(0.01, 0.5));
    case 4:
      return F::gap(r.value(0.02, 0.8));
    default: {
      std::vector<glm::dvec2> points;
      const int count = 2 + r.u8() % 5;
      double x = 0;
      for (int i = 0; i < count; ++i) {
        points.emplace_back(x, r.value(-0.3, 0.3));
        x += r.bit() ? 0.0 : r.value(0.0, 1.5);
      }
      return F::profile(std::move(points));
    }
  }
}

void check_motion(const stride::Motion& motion) {
  double last_time = -1;
  for (const stride::Frame& f : motion.frames) {
    const double values[] = {f.time,       f.pelvis.x,  f.pelvis.y,   f.left.hip,   f.left.knee,
                             f.left.ankle, f.right.hip, f.right.knee, f.right.ankle};
    for (double v : values) {
      if (!std::isfinite(v)) broken("a frame with a value that is not finite");
    }
    if (f.time < last_time) broken("frame times go back");
    last_time = f.time;
  }
  for (std::size_t i = 1; i < motion.footsteps.size(); ++i) {
    if (motion.footsteps[i].time < motion.footsteps[i - 1].time) broken("footsteps out of time order");
  }
  if (!std::isfinite(motion.duration) || motion.duration < 0) broken("duration not finite");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ByteReader r(data, size);
  std::vector<stride::TerrainFeature> features;
  const int count = 1 + r.u8() % 7;
  for (int i = 0; i < count; ++i) features.push_back(read_feature(r));
  const double start_x = r.bit() ? r.value(-5, 5) : 0.0;
  const double start_height = r.bit() ? r.value(-1, 1) : 0.0;
  auto terrain = stride::Terrain::from_features(features, start_x, start_height);
  if (!terrain) {
    if (terrain.error().message.empty()) broken("terrain failure without a message");
    return 0;
  }
  if (terrain->segments().empty() || !(terrain->start_x() <= terrain->end_x()))
    broken("empty terrain accepted");

  stride::Body body;
  if (r.bit()) body.gait.step_length = r.value(0.2, 1.0);
  if (r.bit()) body.gait.speed = r.value(0.5, 2.0);
  if (r.bit()) body.gait.lift_height = r.value(0.0, 0.1);

  stride::PlannerSettings settings;
  settings.search = r.bit() ? stride::Search::optimal : stride::Search::paper;
  settings.lookahead = r.u8() % 7;
  const double resolutions[] = {0.02, 0.05, 0.1};
  settings.resolution = resolutions[r.u8() % 3];
  settings.reuse_feasibility = r.bit();
  settings.node_budget = 1 + r.u16() % 200;
  settings.time_budget = 0.02;

  const double length = terrain->end_x() - terrain->start_x();
  stride::Route route;
  route.from = terrain->start_x() + r.range(0.0, 1.0) * std::min(length, 3.0);
  route.to = route.from + r.value(-0.5, 2.5);

  stride::WalkOptions options;
  options.fps = r.bit() ? 10 : r.value(1, 30);

  if (r.bit()) {
    // The live walker with the user's commands.
    std::vector<stride::WalkInput> inputs;
    const int n = r.u8() % 3;
    for (int i = 0; i < n; ++i) {
      stride::WalkInput input;
      input.at = r.value(0, 5);
      if (r.bit()) input.speed = r.value(0.3, 2.0);
      if (r.bit()) input.step_length = r.value(0.2, 1.0);
      if (r.bit()) input.lift_height = r.value(0.0, 0.1);
      if (r.bit()) input.goal = route.from + r.value(-1.0, 3.0);
      inputs.push_back(input);
    }
    auto motion = stride::walk_route(*terrain, body, settings, route, inputs, options);
    if (!motion) {
      if (motion.error().message.empty()) broken("walk_route failure without a message");
      return 0;
    }
    check_motion(*motion);
    return 0;
  }

  auto plan = stride::plan_route(*terrain, body, settings, route);
  if (!plan) {
    const stride::Error& e = plan.error();
    if (e.message.empty()) broken("plan failure without a message");
    if (e.kind != stride::ErrorKind::no_plan && e.kind != stride::ErrorKind::invalid_argument)
      broken("plan failure of an undocumented kind", e.message);
    return 0;
  }
  const auto& holds = plan->footholds;
  if (holds.empty()) broken("a plan without the start");
  if (std::abs(holds.front().x - route.from) > 1e-9) broken("a plan that does not start at route.from");
  std::vector<double> xs;
  for (std::size_t i = 0; i < holds.size(); ++i) {
    if (i > 0 && !(holds[i].x > holds[i - 1].x)) broken("footholds that do not go forward");
    if (!stride::foothold_at(*terrain, body, holds[i].x)) broken("a foothold where no foot can stand");
    xs.push_back(holds[i].x);
  }
  if (xs.size() < 2) return 0;  // the start already reaches the goal
  auto motion = stride::walk(*terrain, body, xs, options);
  const bool fps_valid = std::isfinite(options.fps) && options.fps >= 1 && options.fps <= 1000;
  if (!fps_valid) {
    if (motion || motion.error().kind != stride::ErrorKind::invalid_argument) broken("walk() took a bad fps");
    return 0;
  }
  if (!motion) broken("walk() refuses a plan the planner found", motion.error().message);
  check_motion(*motion);
  return 0;
}
