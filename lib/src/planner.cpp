// Footstep planner: shared rules (validation, candidate range, cost, the feasibility cache) and plan_route.
#include "stride/planner.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "planner_internal.hpp"

namespace stride {

const char* to_string(Search s) {
  switch (s) {
    case Search::paper:
      return "paper";
    case Search::optimal:
      return "optimal";
  }
  return "?";
}

namespace {
Error invalid(const std::string& message, const std::string& field) {
  return Error::invalid_argument(field, message);
}
}  // namespace

Status validate(const PlannerSettings& s) {
  if (s.search != Search::paper && s.search != Search::optimal) {
    return invalid("search must be paper or optimal (got " + std::to_string(static_cast<int>(s.search)) + ")",
                   "search");
  }
  if (s.lookahead < 0 || s.lookahead > 6)
    return invalid("lookahead must be in 0..6 (0: automatic)", "lookahead");
  if (!std::isfinite(s.resolution) || s.resolution < 0.005 || s.resolution > 0.2) {
    return invalid("resolution must be in [0.005, 0.2] m", "resolution");
  }
  const std::pair<double, const char*> weights[] = {{s.weights.per_step, "weights.per_step"},
                                                    {s.weights.length_deviation, "weights.length_deviation"},
                                                    {s.weights.climb, "weights.climb"},
                                                    {s.weights.drop, "weights.drop"}};
  for (const auto& [w, name] : weights) {
    if (!std::isfinite(w) || w < 0) return invalid("cost weights must be finite and >= 0", name);
  }
  if (s.node_budget < 1) return invalid("node_budget must be at least 1", "node_budget");
  if (!std::isfinite(s.time_budget) || s.time_budget <= 0 || s.time_budget > 3600) {
    return invalid("time_budget must be in (0, 3600] s", "time_budget");
  }
  return Ok{};
}

Status validate(const Route& route) {
  for (const auto& [v, name] : {std::pair{route.from, "route.from"}, std::pair{route.to, "route.to"}}) {
    if (!std::isfinite(v) || std::abs(v) > max_terrain_extent) {
      return invalid("route ends must be finite and within the terrain limits", name);
    }
  }
  return Ok{};
}

StepRange step_range(const Body& body) {
  const double leg = body.leg_length();
  StepRange r;
  r.min = std::min(0.5 * body.foot_length(), body.gait.step_length);
  r.max =
      std::min(std::max(2 * leg * std::sin(std::abs(body.limits.hip.min)), body.gait.step_length), 1.6 * leg);
  return r;
}

int automatic_lookahead(const Terrain& terrain, const Body& body, double x) {
  const double window_end = x + 3 * body.gait.step_length;
  const auto segments = terrain.segments();
  auto flat_like = [](const TerrainSegment& a, const TerrainSegment& b) {
    return a.solid && b.solid && a.level() && b.level() && a.z1 == b.z0;
  };
  int breaks = 0;
  // First segment ending after x.
  auto it = std::upper_bound(segments.begin(), segments.end(), x,
                             [](double v, const TerrainSegment& s) { return v < s.x1; });
  for (; it != segments.end() && it->x1 < window_end; ++it) {
    if (it + 1 == segments.end()) {
      ++breaks;  // the end of the terrain
      break;
    }
    if (!flat_like(*it, *(it + 1))) ++breaks;
  }
  if (breaks == 0) return 5;
  if (breaks <= 2) return 3;
  return 2;
}

double step_cost(const CostWeights& w, const Body& body, Foothold from, Foothold to) {
  const double rise = to.height - from.height;
  return w.per_step + w.length_deviation * std::abs((to.x - from.x) - body.gait.step_length) +
         w.climb * std::max(0.0, rise) + w.drop * std::max(0.0, -rise);
}

// ---- StepCache ----

namespace {
// The body as synthesise_step sees it: all of it but the fields only the timing (step_timing, phase_clock)
// or the planner reads, which are set to 0: the gait's speed and step_length and the joint speed limit.
// Comparing whole groups keeps a field added later compared (the safe side) until it is set aside here.
Body as_step_sees_it(Body body) {
  body.gait.speed = 0;
  body.gait.step_length = 0;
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
}  // namespace

StepCache::StepCache(const Terrain& terrain, const Body& body, double origin, double resolution, bool reuse)
    : terrain_(&terrain), body_(body), origin_(origin), resolution_(resolution), reuse_(reuse) {}

std::optional<Foothold> StepCache::foothold(std::int64_t k) {
  if (!reuse_) return foothold_at(*terrain_, body_, x(k));
  auto [it, inserted] = holds_.try_emplace(k);
  if (inserted) it->second = foothold_at(*terrain_, body_, x(k));
  return it->second;
}

const StepGeometry* StepCache::step(std::int64_t from, std::int64_t to) {
  auto compute = [&]() -> std::optional<StepGeometry> {
    const std::optional<Foothold> a = foothold(from), b = foothold(to);
    if (!a || !b || to <= from) return std::nullopt;
    ++syntheses_;
    Result<StepGeometry> g = synthesise_step(*terrain_, body_, *a, *b);
    if (!g) return std::nullopt;
    return std::move(g).value();
  };
  if (!reuse_) {
    scratch_ = compute();
    return scratch_ ? &*scratch_ : nullptr;
  }
  auto [it, inserted] = steps_.try_emplace(pair_key(from, to));
  if (inserted) {
    it->second = compute();
    known_[pair_key(from, to)] = it->second.has_value();
  }
  return it->second ? &*it->second : nullptr;
}

bool StepCache::fits(const Terrain& terrain, const Body& body, double origin, double resolution,
                     bool reuse) const {
  return &terrain == terrain_ && same_step_geometry(body, body_) &&
         body.geometry.heel_length == body_.geometry.heel_length && origin == origin_ &&
         resolution == resolution_ && reuse == reuse_;
}

bool StepCache::on_open_ground(std::int64_t from, std::int64_t to) {
  const std::optional<Foothold> a = foothold(from);
  if (!a) return false;
  const double reach = body_.leg_length() + body_.foot_length();
  const std::optional<double> h = terrain_->support_height(x(from) - reach, x(to) + reach, 0.0);
  return h && *h == a->height;
}

bool StepCache::feasible(std::int64_t from, std::int64_t to) {
  if (!reuse_) return step(from, to) != nullptr;
  const std::uint64_t key = pair_key(from, to);
  if (auto it = known_.find(key); it != known_.end()) return it->second;
  bool ok = false;
  if (to > from && on_open_ground(from, to)) {
    auto [it, inserted] = open_ground_.try_emplace(to - from, false);
    if (inserted) it->second = step(from, to) != nullptr;
    ok = it->second;
  } else {
    ok = step(from, to) != nullptr;
  }
  known_[key] = ok;
  return ok;
}

void StepCache::rebind(const Body& body) {
  if (!same_step_geometry(body, body_)) {
    steps_.clear();
    known_.clear();
    open_ground_.clear();
  }
  if (body.geometry.heel_length != body_.geometry.heel_length ||
      body.geometry.toe_length != body_.geometry.toe_length ||
      body.gait.edge_margin != body_.gait.edge_margin) {
    holds_.clear();
  }
  body_ = body;
}

// ---- internals ----

namespace detail {

Error no_plan(const std::string& message, double x) { return Error::no_plan(message).at_x(x); }

bool Budget::spend() {
  if (!why_.empty()) return false;
  ++nodes_;
  char text[96];
  if (nodes_ > node_limit_) {
    std::snprintf(text, sizeof text, "node budget of %zu nodes", node_limit_);
    why_ = text;
    return false;
  }
  // The clock is read at every node (a steady_clock read is tens of ns, a node at least a microsecond), and
  // the searches also call in_time() after every step synthesis (planner.hpp: Budgets).
  return in_time();
}

bool Budget::in_time() {
  if (!why_.empty()) return false;
  if (elapsed() > seconds_) {
    char text[96];
    std::snprintf(text, sizeof text, "time budget of %g s", seconds_);
    why_ = text;
    return false;
  }
  return true;
}

double Budget::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

LengthRange candidate_lengths(const Body& body, double resolution) {
  const StepRange r = step_range(body);
  LengthRange l;
  l.min = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(r.min / resolution - 1e-9)));
  l.max = std::max(l.min, static_cast<std::int64_t>(std::floor(r.max / resolution + 1e-9)));
  return l;
}

RoutePlanner::RoutePlanner(const Terrain& terrain, const Body& body, const PlannerSettings& settings,
                           const Route& route)
    : terrain_(&terrain),
      body_(body),
      settings_(settings),
      goal_(route.to),
      own_cache_(std::make_unique<StepCache>(terrain, body, route.from, settings.resolution,
                                             settings.reuse_feasibility)),
      cache_(own_cache_.get()) {}

RoutePlanner::RoutePlanner(const Terrain& terrain, const Body& body, const PlannerSettings& settings,
                           const Route& route, StepCache& shared)
    : terrain_(&terrain), body_(body), settings_(settings), goal_(route.to), cache_(&shared) {
  cache_->rebind(body);
}

int RoutePlanner::lookahead_for_current() const {
  if (settings_.lookahead > 0) return settings_.lookahead;
  return automatic_lookahead(*terrain_, body_, cache_->x(current_));
}

void RoutePlanner::set_body(const Body& body) {
  cache_->rebind(body);
  body_ = body;
  paper_.forget();
  path_.clear();
}

void RoutePlanner::set_goal(double goal) {
  goal_ = goal;
  paper_.forget();
  path_.clear();
}

Result<std::int64_t> RoutePlanner::next(PlanStats& stats) {
  Budget budget(settings_.node_budget, settings_.time_budget);
  const std::size_t checks_before = cache_->syntheses();
  auto account = [&] {
    stats.nodes += budget.nodes();
    stats.feasibility_checks += cache_->syntheses() - checks_before;
  };
  if (settings_.search == Search::paper) {
    Result<std::int64_t> k =
        paper_.next(*cache_, settings_, lookahead_for_current(), current_, goal_, budget);
    account();
    return k;
  }
  if (path_.empty() || path_position_ >= path_.size() || path_[path_position_] != current_) {
    Result<std::vector<std::int64_t>> path = optimal_path(*cache_, settings_, current_, goal_, budget);
    account();
    if (!path) return path.error();
    path_ = std::move(path).value();
    path_position_ = 0;
  }
  if (path_position_ + 1 >= path_.size())
    return no_plan("the planned route has no further step", cache_->x(current_));
  return path_[path_position_ + 1];
}

}  // namespace detail

namespace {
Status check_inputs(const Body& body, const PlannerSettings& settings, const Route& route) {
  if (Status s = validate(settings); !s) return s.error();
  if (Status s = validate(route); !s) return s.error();
  if (auto status = body.validate(); !status) return status.error();
  return Ok{};
}

Result<Plan> run_planner(detail::RoutePlanner& planner, const Route& route) {
  Plan plan;
  const std::optional<Foothold> start = planner.cache().foothold(0);
  if (!start) {
    char text[160];
    std::snprintf(text, sizeof text, "no foot can stand at the route's start x = %.3f m", route.from);
    return Error::invalid_argument("route.from", text).at_x(route.from);
  }
  plan.footholds.push_back(*start);
  while (!planner.at_goal()) {
    const auto t0 = std::chrono::steady_clock::now();
    Result<std::int64_t> k = planner.next(plan.stats);
    if (!k) {
      Error e = k.error();
      e.step = static_cast<int>(plan.footholds.size());
      return e;
    }
    plan.stats.seconds_per_step.push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    planner.advance(*k);
    plan.footholds.push_back(*planner.cache().foothold(*k));
  }
  return plan;
}
}  // namespace

Result<Plan> plan_route(const Terrain& terrain, const Body& body, const PlannerSettings& settings,
                        const Route& route) {
  if (Status s = check_inputs(body, settings, route); !s) return s.error();
  detail::RoutePlanner planner(terrain, body, settings, route);
  return run_planner(planner, route);
}

Result<Plan> plan_route(const Terrain& terrain, const Body& body, const PlannerSettings& settings,
                        const Route& route, StepCache& cache) {
  if (Status s = check_inputs(body, settings, route); !s) return s.error();
  if (!cache.fits(terrain, body, route.from, settings.resolution, settings.reuse_feasibility)) {
    return Error::invalid_argument("cache",
                                   "the step cache was made for another terrain, start, resolution or body");
  }
  detail::RoutePlanner planner(terrain, body, settings, route, cache);
  return run_planner(planner, route);
}

}  // namespace stride
