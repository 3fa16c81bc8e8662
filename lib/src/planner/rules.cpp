// Footstep planner: the shared rules (validation, candidate range, automatic look-ahead, cost, budgets).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "internal.hpp"
#include "stride/planner.hpp"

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
  if (s.stair_stride != 1 && s.stair_stride != 2)
    return invalid("stair_stride must be 1 or 2 (risers per step on stairs)", "stair_stride");
  if (!std::isfinite(s.resolution) || s.resolution < 0.005 || s.resolution > 0.2) {
    return invalid("resolution must be in [0.005, 0.2] m", "resolution");
  }
  const std::pair<double, const char*> weights[] = {{s.weights.per_step, "weights.per_step"},
                                                    {s.weights.length_deviation, "weights.length_deviation"},
                                                    {s.weights.climb, "weights.climb"},
                                                    {s.weights.drop, "weights.drop"},
                                                    {s.weights.stair_stride, "weights.stair_stride"},
                                                    {s.weights.length_change, "weights.length_change"}};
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

double transition_cost(const CostWeights& w, int stair_stride, int risers, double length,
                       double previous_level_length) {
  double cost = 0;
  if (risers > 0) cost += w.stair_stride * std::abs(risers - stair_stride);
  if (risers == 0 && previous_level_length > 0) {
    const double change = std::abs(length - previous_level_length);
    if (change > max_length_change + 1e-9) cost += w.length_change * change / max_length_change;
  }
  return cost;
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

}  // namespace detail

}  // namespace stride
