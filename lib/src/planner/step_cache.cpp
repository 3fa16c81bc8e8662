// StepCache: the feasibility of steps between grid footholds, each synthesised at most once.
#include <algorithm>
#include <unordered_map>
#include <utility>
#include <vector>

#include "internal.hpp"

namespace stride {

namespace {
// The body as synthesise_step sees it: all of it but the fields only the timing (step_timing, phase_clock)
// or the planner reads, which are set to 0: the gait's speed, step_length and stair step times and the joint
// speed limit.
// Comparing whole groups keeps a field added later compared (the safe side) until it is set aside here.
Body as_step_sees_it(Body body) {
  body.gait.speed = 0;
  body.gait.step_length = 0;
  body.gait.stair_step_time_up = 0;
  body.gait.stair_step_time_down = 0;
  body.limits.max_joint_speed = 0;
  return body;
}
bool same_step_geometry(const Body& a, const Body& b) {
  const Body sa = as_step_sees_it(a), sb = as_step_sees_it(b);
  return sa.geometry == sb.geometry && sa.limits == sb.limits && sa.gait == sb.gait;
}
std::uint64_t pair_key(std::int64_t from, std::int64_t to) {
  return (static_cast<std::uint64_t>(from) << 32) ^ static_cast<std::uint64_t>(to & 0xffffffff);
}

// A run of solid level terrain at one height (segments joined), engine frame, m.
struct LevelSurface {
  double x0, x1, z;
};
std::vector<LevelSurface> level_surfaces(const Terrain& terrain) {
  std::vector<LevelSurface> out;
  for (const TerrainSegment& s : terrain.segments()) {
    if (!s.solid || !s.level()) continue;
    if (!out.empty() && out.back().x1 == s.x0 && out.back().z == s.z0) {
      out.back().x1 = s.x1;
    } else {
      out.push_back({s.x0, s.x1, s.z0});
    }
  }
  return out;
}
// StepCache::risers: 1 + the surfaces entirely between the feet at heights strictly between theirs.
int risers_between(const std::vector<LevelSurface>& surfaces, Foothold from, Foothold to) {
  if (from.height == to.height) return 0;
  const double low = std::min(from.height, to.height) + 1e-6, high = std::max(from.height, to.height) - 1e-6;
  auto it = std::upper_bound(surfaces.begin(), surfaces.end(), from.x,
                             [](double x, const LevelSurface& s) { return x < s.x0; });
  int risers = 1;
  for (; it != surfaces.end() && it->x1 < to.x; ++it) risers += it->z > low && it->z < high;
  return risers;
}
}  // namespace

struct StepCache::State {
  State(const Terrain& t, const Body& b, double o, double r, bool reuse_steps)
      : terrain(&t), body(b), origin(o), resolution(r), reuse(reuse_steps) {}
  const Terrain* terrain;
  Body body;
  double origin, resolution;
  bool reuse;
  std::size_t syntheses = 0;
  std::unordered_map<std::int64_t, std::optional<Foothold>> holds;
  std::unordered_map<std::uint64_t, std::optional<StepGeometry>> steps;
  std::unordered_map<std::uint64_t, bool> known;       // feasibility of (from, to) pairs
  std::unordered_map<std::int64_t, bool> open_ground;  // feasibility on open level ground, by length
  std::optional<StepGeometry> scratch;                 // without reuse: the last step asked for

  std::vector<LevelSurface> surfaces = level_surfaces(*terrain);  // in order of x
  std::vector<SupportLine> runs = terrain->support_surfaces();    // level and sloped, in order of x

  double x(std::int64_t k) const { return origin + static_cast<double>(k) * resolution; }
};

StepCache::StepCache(const Terrain& terrain, const Body& body, double origin, double resolution, bool reuse)
    : state_(std::make_unique<State>(terrain, body, origin, resolution, reuse)) {}
StepCache::StepCache(StepCache&&) noexcept = default;
StepCache& StepCache::operator=(StepCache&&) noexcept = default;
StepCache::~StepCache() = default;

double StepCache::x(std::int64_t k) const { return state_->x(k); }
const Terrain& StepCache::terrain() const { return *state_->terrain; }
const Body& StepCache::body() const { return state_->body; }
double StepCache::origin() const { return state_->origin; }
double StepCache::resolution() const { return state_->resolution; }
std::size_t StepCache::syntheses() const { return state_->syntheses; }
std::size_t StepCache::known_steps() const { return state_->steps.size(); }

namespace {
// The ankle x range on a straight run where the whole foot, pitched to it, fits with its edge margins.
std::pair<double, double> foot_places(const Body& body, const SupportLine& run) {
  const double behind = body.geometry.heel_length + body.gait.edge_margin,
               ahead = body.geometry.toe_length + body.gait.edge_margin;
  if (run.level()) return {run.x0 + behind, run.x1 - ahead};
  // Pitched by p the sole covers [x + a sin p - heel cos p, x + a sin p + toe cos p] (foothold_at).
  const double p = run.pitch(), c = std::cos(p), shift = body.geometry.ankle_height * std::sin(p);
  return {run.x0 - shift + c * body.geometry.heel_length + body.gait.edge_margin,
          run.x1 - shift - c * body.geometry.toe_length - body.gait.edge_margin};
}

// Where a foot of grid point k stands (planner.hpp: Candidates): at its x where the whole foot fits there,
// otherwise (but for the start, k = 0) at the nearest x of its cell [x - res/2, x + res/2) where the whole foot
// fits on one straight surface (level or sloped), nothing when there is none.
std::optional<Foothold> placed(const Terrain& terrain, const Body& body, const std::vector<SupportLine>& runs,
                               double x, double resolution, bool start) {
  if (std::optional<Foothold> here = foothold_at(terrain, body, x); here || start) return here;
  const double half = 0.5 * resolution;
  std::optional<Foothold> best;
  // The runs whose foot places [lo, hi] may meet the cell.
  auto it = std::upper_bound(runs.begin(), runs.end(), x - half,
                             [](double v, const SupportLine& s) { return v < s.x1; });
  for (; it != runs.end() && it->x0 < x + half; ++it) {
    const auto [lo, hi] = foot_places(body, *it);
    if (lo > hi) continue;
    const double at = std::clamp(x, lo, hi);
    if (at < x - half || at >= x + half) continue;
    if (best && std::abs(best->x - x) <= std::abs(at - x)) continue;
    if (std::optional<Foothold> there = foothold_at(terrain, body, at)) best = there;
  }
  return best;
}
}  // namespace

std::optional<Foothold> StepCache::foothold(std::int64_t k) {
  State& s = *state_;
  auto place = [&] { return placed(*s.terrain, s.body, s.runs, s.x(k), s.resolution, k == 0); };
  if (!s.reuse) return place();
  auto [it, inserted] = s.holds.try_emplace(k);
  if (inserted) it->second = place();
  return it->second;
}

const StepGeometry* StepCache::step(std::int64_t from, std::int64_t to) {
  State& s = *state_;
  auto compute = [&]() -> std::optional<StepGeometry> {
    const std::optional<Foothold> a = foothold(from), b = foothold(to);
    if (!a || !b || to <= from) return std::nullopt;
    ++s.syntheses;
    // Feasibility only: a step that is walked gets its joint turns from the MotionBuilder.
    Result<StepGeometry> g = check_step(*s.terrain, s.body, *a, *b);
    if (!g) return std::nullopt;
    return std::move(g).value();
  };
  if (!s.reuse) {
    s.scratch = compute();
    return s.scratch ? &*s.scratch : nullptr;
  }
  auto [it, inserted] = s.steps.try_emplace(pair_key(from, to));
  if (inserted) {
    it->second = compute();
    s.known[pair_key(from, to)] = it->second.has_value();
  }
  return it->second ? &*it->second : nullptr;
}

bool StepCache::fits(const Terrain& terrain, const Body& body, double origin, double resolution,
                     bool reuse) const {
  const State& s = *state_;
  return &terrain == s.terrain && same_step_geometry(body, s.body) &&
         body.geometry.heel_length == s.body.geometry.heel_length && origin == s.origin &&
         resolution == s.resolution && reuse == s.reuse;
}

namespace {
// One level surface from one leg-plus-foot length behind the trailing ankle to as far beyond the leading one
// (StepCache::feasible).
bool on_open_ground(const Terrain& terrain, const Body& body, double from_x, double to_x, double height) {
  const double reach = body.leg_length() + body.foot_length();
  const std::optional<double> h = terrain.support_height(from_x - reach, to_x + reach, 0.0);
  return h && *h == height;
}
}  // namespace

bool StepCache::feasible(std::int64_t from, std::int64_t to) {
  State& s = *state_;
  if (!s.reuse) return step(from, to) != nullptr;
  const std::uint64_t key = pair_key(from, to);
  if (auto it = s.known.find(key); it != s.known.end()) return it->second;
  bool ok = false;
  const std::optional<Foothold> a = foothold(from), b = foothold(to);
  if (to > from && a && b && b->x - a->x == s.x(to) - s.x(from) &&
      on_open_ground(*s.terrain, s.body, a->x, b->x, a->height)) {
    auto [it, inserted] = s.open_ground.try_emplace(to - from, false);
    if (inserted) it->second = step(from, to) != nullptr;
    ok = it->second;
  } else {
    ok = step(from, to) != nullptr;
  }
  s.known[key] = ok;
  return ok;
}

int StepCache::risers(std::int64_t from, std::int64_t to) {
  const std::optional<Foothold> a = foothold(from), b = foothold(to);
  if (!a || !b) return 0;
  return risers_between(state_->surfaces, *a, *b);
}

void StepCache::rebind(const Body& body) {
  State& s = *state_;
  if (!same_step_geometry(body, s.body)) {
    s.steps.clear();
    s.known.clear();
    s.open_ground.clear();
  }
  if (body.geometry.heel_length != s.body.geometry.heel_length ||
      body.geometry.toe_length != s.body.geometry.toe_length ||
      body.geometry.ankle_height != s.body.geometry.ankle_height ||  // where a foot fits on a slope
      body.gait.edge_margin != s.body.gait.edge_margin) {
    s.holds.clear();
  }
  s.body = body;
}

}  // namespace stride
