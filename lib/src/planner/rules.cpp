// Footstep planner: the shared rules (validation, candidate range, automatic look-ahead, cost, budgets).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "internal.hpp"
#include "stride/fields.hpp"
#include "stride/plane_walk.hpp"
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

// The first broken row of planner_fields, then of cost_weight_fields (fields.hpp).
Status validate(const PlannerSettings& s) {
  for (const BrokenField<PlannerSettings>& broken : check_fields<PlannerSettings>(planner_fields, s)) {
    return invalid("planner " + std::string(broken.row->name) + " " + what_is_wrong(broken, false),
                   broken.row->name);
  }
  for (const BrokenField<CostWeights>& broken : check_fields<CostWeights>(cost_weight_fields, s.weights)) {
    const std::string name = std::string("weights.") + broken.row->name;
    return invalid("planner " + name + " " + what_is_wrong(broken, false), name);
  }
  return Ok{};
}

Status validate(const Route& route) {
  for (const auto& [v, name] : {std::pair{route.from, "route.from"}, std::pair{route.to, "route.to"}}) {
    if (!std::isfinite(v) || std::abs(v) > max_terrain_extent) {
      return invalid("route ends must be finite and within the terrain limits", name);
    }
  }
  double previous_to = -std::numeric_limits<double>::infinity();
  for (const StepLengthLimit& limit : route.step_limits) {
    const bool ends_ok = std::isfinite(limit.from) && std::isfinite(limit.to) && limit.from <= limit.to;
    if (!ends_ok || !std::isfinite(limit.longest) || !(limit.longest > 0) || limit.from < previous_to) {
      return invalid(
          "route step limits must have finite ends in order (from <= to, each after the one before) and a "
          "longest step that is finite and > 0",
          "route.step_limits");
    }
    previous_to = limit.to;
  }
  return Ok{};
}

std::vector<StepLengthLimit> turning_step_limits(const GroundPath& path) {
  std::vector<StepLengthLimit> limits;
  for (const PathPiece& piece : path.pieces()) {
    if (piece.curvature == 0) continue;
    const double radius = 1 / std::abs(piece.curvature);
    limits.push_back({piece.s0, piece.s0 + piece.length, radius * max_turn_per_step / 2});
  }
  return limits;
}

bool within_step_limits(const std::vector<StepLengthLimit>& limits, double from_x, double to_x) {
  const double length = to_x - from_x;
  // The first limit ending after from_x (the limits are in order and do not overlap), then those that start
  // before to_x: the ones the step touches.
  auto it = std::upper_bound(limits.begin(), limits.end(), from_x,
                             [](double x, const StepLengthLimit& l) { return x < l.to; });
  for (; it != limits.end() && it->from < to_x; ++it) {
    if (length > it->longest + 1e-9) return false;
  }
  return true;
}

StepRange step_range(const Body& body) {
  const double leg = body.leg_length();
  StepRange r;
  r.min = std::min(0.5 * body.foot_length(), preferred_step_length(body));
  r.max = std::min(std::max(2 * leg * std::sin(std::abs(body.limits.hip.min)), preferred_step_length(body)),
                   1.6 * leg);
  return r;
}

int automatic_lookahead(const Terrain& terrain, const Body& body, double x) {
  const double window_end = x + 3 * preferred_step_length(body);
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
  return w.per_step + w.length_deviation * std::abs((to.x - from.x) - preferred_step_length(body)) +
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
