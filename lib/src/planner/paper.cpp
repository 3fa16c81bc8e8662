// The paper's footstep planner (§3.2, fig. 2): n steps ahead, depth first, backing up on failure.
#include <cmath>
#include <cstdio>

#include "internal.hpp"

namespace stride::detail {

namespace {
// Candidate lengths (grid spacings) from grid point k, in the order the paper planner tries them.
void order_lengths(std::vector<std::int64_t>& out, LengthRange lengths, double remaining, double preferred,
                   double resolution) {
  double target = preferred;
  if (remaining > 0) target = remaining / std::max(1.0, std::round(remaining / preferred));
  out.clear();
  for (std::int64_t l = lengths.min; l <= lengths.max; ++l) out.push_back(l);
  // Stable order by closeness to the target; ties: the longer first.
  std::sort(out.begin(), out.end(), [&](std::int64_t a, std::int64_t b) {
    const double da = std::abs(static_cast<double>(a) * resolution - target);
    const double db = std::abs(static_cast<double>(b) * resolution - target);
    if (std::abs(da - db) > 1e-9) return da < db;
    return a > b;
  });
}
}  // namespace

bool PaperSearch::search(std::int64_t k, int remaining, std::int64_t* first) {
  const double res = cache_->resolution();
  if (reaches_goal(cache_->x(k), goal_, res) || remaining == 0) return true;
  const bool memo = settings_->reuse_feasibility;
  if (memo) {
    // The top level must find its first step, so only deeper levels may answer from what is known alive.
    if (auto it = alive_.find(k); first == nullptr && it != alive_.end() && it->second >= remaining)
      return true;
    if (auto it = dead_.find(k); it != dead_.end() && it->second <= remaining) return false;
  }
  if (!budget_->spend()) return false;
  std::vector<std::int64_t> order;
  order_lengths(order, lengths_, goal_ - cache_->x(k), cache_->body().step_length, res);
  for (std::int64_t l : order) {
    const std::int64_t c = k + l;
    if (!cache_->foothold(c)) continue;
    const std::size_t syntheses = cache_->syntheses();
    const bool feasible = cache_->feasible(k, c);
    if (cache_->syntheses() != syntheses && !budget_->in_time()) return false;
    if (!feasible) continue;
    if (search(c, remaining - 1, nullptr)) {
      if (first) *first = c;
      if (memo) {
        int& a = alive_[k];
        a = std::max(a, remaining);
      }
      return true;
    }
    if (budget_->exhausted()) return false;
  }
  if (memo) {
    auto [it, inserted] = dead_.try_emplace(k, remaining);
    if (!inserted) it->second = std::min(it->second, remaining);
  }
  return false;
}

Result<std::int64_t> PaperSearch::next(StepCache& cache, const PlannerSettings& settings, int lookahead,
                                       std::int64_t from, double goal, Budget& budget) {
  cache_ = &cache;
  settings_ = &settings;
  budget_ = &budget;
  goal_ = goal;
  lengths_ = candidate_lengths(cache.body(), cache.resolution());
  std::int64_t first = from;
  const bool found = search(from, lookahead, &first);
  char text[200];
  const double x = cache.x(from);
  if (budget.exhausted()) {
    std::snprintf(text, sizeof text, "the paper planner ran out of its %s planning from x = %.3f m",
                  budget.why().c_str(), x);
    return no_plan(text, x);
  }
  if (!found || first == from) {
    std::snprintf(text, sizeof text,
                  "stuck at x = %.3f m: no feasible plan of %d step%s from there (the walk is blocked)", x,
                  lookahead, lookahead == 1 ? "" : "s");
    return no_plan(text, x);
  }
  return first;
}

}  // namespace stride::detail
