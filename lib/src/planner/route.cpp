// The planner behind plan_route and LiveWalker (RoutePlanner: stands at a grid point, chooses the next) and
// plan_route itself.
#include <chrono>
#include <cmath>
#include <cstdio>

#include "internal.hpp"

namespace stride {

namespace detail {

RoutePlanner::RoutePlanner(const Terrain& terrain, const Body& body, const PlannerSettings& settings,
                           const Route& route)
    : terrain_(&terrain),
      body_(body),
      settings_(settings),
      goal_(route.to),
      step_limits_(route.step_limits),
      own_cache_(std::make_unique<StepCache>(terrain, body, route.from, settings.resolution,
                                             settings.reuse_feasibility)),
      cache_(own_cache_.get()) {}

RoutePlanner::RoutePlanner(const Terrain& terrain, const Body& body, const PlannerSettings& settings,
                           const Route& route, StepCache& shared)
    : terrain_(&terrain),
      body_(body),
      settings_(settings),
      goal_(route.to),
      step_limits_(route.step_limits),
      cache_(&shared) {
  cache_->rebind(body);
}

int RoutePlanner::lookahead_for_current() const {
  if (settings_.lookahead > 0) return settings_.lookahead;
  return automatic_lookahead(*terrain_, body_, cache_->foothold(current_)->x);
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
    Result<std::int64_t> k = paper_.next(*cache_, settings_, step_limits_, lookahead_for_current(), current_,
                                         previous_, goal_, budget);
    account();
    return k;
  }
  if (path_.empty() || path_position_ >= path_.size() || path_[path_position_] != current_) {
    Result<std::vector<std::int64_t>> path =
        optimal_path(*cache_, settings_, step_limits_, current_, previous_, goal_, budget);
    account();
    if (!path) return path.error();
    path_ = std::move(path).value();
    path_position_ = 0;
  }
  if (path_position_ + 1 >= path_.size())
    return no_plan("the planned route has no further step", cache_->foothold(current_)->x);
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
