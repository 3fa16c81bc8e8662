// The cost-optimal footstep planner: A* over grid footholds, each step's feasibility checked lazily (when the
// search first takes the step off its open list) and kept in the StepCache. The gradual-step term depends on
// the step before: it is priced against the step by which the search closed the foothold (its least-cost
// way there), so the state stays one foothold and the search as fast as without the term; the plan is then
// least-cost among the plans that reach each foothold the cheapest way (planner.hpp: Cost).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <queue>

#include "internal.hpp"

namespace stride::detail {

namespace {

// A lower bound on the cost still to pay over `distance` metres (planner.hpp: Cost): k steps cost k *
// per_step; each deviates from the preferred length by at least `least` (the nearest candidate length), and
// as their lengths add up to at least the distance, their deviations add up to at least distance - k *
// preferred. Minimised over k >= the fewest steps that can span the distance (the minimum of a convex
// function of k: at its kink or the bound). Consistent: an actual step costs at least per_step +
// length_deviation * max(least, length - preferred).
double cost_to_go(const CostWeights& w, double distance, double preferred, double least, double longest) {
  if (distance <= 0) return 0;
  const double fewest = std::max(1.0, std::ceil(distance / longest - 1e-9));
  auto at = [&](double k) {
    return k * w.per_step + w.length_deviation * std::max(k * least, distance - k * preferred);
  };
  double best = at(fewest);
  const double kink = distance / (preferred + least);
  for (double k : {std::floor(kink), std::ceil(kink)}) {
    if (k >= fewest) best = std::min(best, at(k));
  }
  return best;
}

struct Entry {
  double f, g;
  std::int64_t node, parent;
};
struct Later {
  bool operator()(const Entry& a, const Entry& b) const {
    if (a.f != b.f) return a.f > b.f;
    return a.g < b.g;  // ties: the one further along first
  }
};

// The optimal search found no way to the goal: the budget ran out, or none exists; x_far is the furthest
// foothold it reached.
Error no_way(const Budget& budget, double goal, double x_far) {
  char text[240];
  if (budget.exhausted()) {
    std::snprintf(text, sizeof text,
                  "the optimal planner ran out of its %s; the furthest foothold reached was x = %.3f m",
                  budget.why().c_str(), x_far);
  } else {
    std::snprintf(
        text, sizeof text,
        "no way to the goal at x = %.3f m among the candidate footholds: the walk cannot go on beyond "
        "x = %.3f m",
        goal, x_far);
  }
  return no_plan(text, x_far);
}

}  // namespace

Result<std::vector<std::int64_t>> optimal_path(StepCache& cache, const PlannerSettings& settings,
                                               const std::vector<StepLengthLimit>& limits, std::int64_t from,
                                               std::int64_t previous, double goal, Budget& budget) {
  const Body& body = cache.body();
  const double res = cache.resolution();
  const LengthRange lengths = candidate_lengths(body, res);
  const double longest = static_cast<double>(lengths.max) * res;
  const double goal_line = goal - 0.5 * res;
  // Footholds considered: from `from` to one longest step beyond the first grid point that reaches the goal.
  const std::int64_t goal_k = static_cast<std::int64_t>(std::ceil((goal_line - cache.origin()) / res - 1e-9));
  const std::int64_t last = std::max(from, goal_k + lengths.max);
  const std::size_t count = static_cast<std::size_t>(last - from + 1);
  std::vector<std::int64_t> parent(count, -1);
  std::vector<char> closed(count, 0);
  auto slot = [&](std::int64_t k) { return static_cast<std::size_t>(k - from); };

  std::priority_queue<Entry, std::vector<Entry>, Later> open;
  double least = 1e9;  // the least deviation from the preferred length any candidate length has
  for (std::int64_t l = lengths.min; l <= lengths.max; ++l) {
    least = std::min(least, std::abs(static_cast<double>(l) * res - preferred_step_length(body)));
  }
  least = std::max(0.0, least - 1e-12);
  // Distances are the footholds' (a foothold may lie off its grid point: planner.hpp, Candidates).
  auto x_of = [&](std::int64_t k) { return cache.foothold(k)->x; };
  auto h = [&](std::int64_t k) {
    return cost_to_go(settings.weights, goal_line - x_of(k), preferred_step_length(body), least, longest);
  };
  auto overshoot = [&](std::int64_t k) {
    const double beyond = x_of(k) - (goal + 0.5 * res);
    return beyond > 0 && reaches_goal(x_of(k), goal, res) ? settings.weights.length_deviation * beyond : 0.0;
  };
  open.push({h(from), 0.0, from, previous});
  std::int64_t furthest = from, reached = -1;
  while (!open.empty()) {
    const Entry e = open.top();
    open.pop();
    if (closed[slot(e.node)]) continue;
    if (!budget.spend()) break;
    // The step is infeasible: not this way (the start's parent is the step before the route, if any).
    if (e.node != from && !cache.feasible(e.parent, e.node)) continue;
    closed[slot(e.node)] = 1;
    parent[slot(e.node)] = e.node == from ? -1 : e.parent;
    furthest = std::max(furthest, e.node);
    if (reaches_goal(x_of(e.node), goal, res)) {
      reached = e.node;
      break;
    }
    const std::optional<Foothold> here = cache.foothold(e.node);
    // The level step that led here, for the gradual-step term (0: none, or it changed height).
    const double led_here =
        e.parent >= 0 && cache.risers(e.parent, e.node) == 0 ? here->x - x_of(e.parent) : 0.0;
    for (std::int64_t l = lengths.min; l <= lengths.max; ++l) {
      const std::int64_t c = e.node + l;
      if (c > last) break;
      if (closed[slot(c)]) continue;
      const std::optional<Foothold> there = cache.foothold(c);
      if (!there || !within_step_limits(limits, here->x, there->x)) continue;
      const double g = e.g + step_cost(settings.weights, body, *here, *there) +
                       transition_cost(settings.weights, settings.stair_stride, cache.risers(e.node, c),
                                       there->x - here->x, led_here) +
                       overshoot(c);
      open.push({g + h(c), g, c, e.node});
    }
  }
  if (reached < 0) return no_way(budget, goal, x_of(furthest));
  std::vector<std::int64_t> path;
  for (std::int64_t k = reached; k >= 0; k = parent[slot(k)]) path.push_back(k);
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace stride::detail
