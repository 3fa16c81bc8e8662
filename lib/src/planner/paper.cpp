// The paper's footstep planner (§3.2, fig. 2): n steps ahead, depth first, backing up on failure; first among
// the candidates that keep the stair and gradual-step rules, then among all (planner.hpp).
#include <cmath>
#include <cstdio>

#include "internal.hpp"

namespace stride::detail {

namespace {
// Candidate lengths (grid spacings) from grid point k, in the order of closeness to the target step length.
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

// The memo's key: the foothold, the length of the level step that led there (0: none) and the search's mode.
std::uint64_t memo_key(std::int64_t k, std::int64_t previous_level, bool strict) {
  return (static_cast<std::uint64_t>(k) << 16) ^ (static_cast<std::uint64_t>(previous_level) << 1) ^
         static_cast<std::uint64_t>(strict);
}
}  // namespace

// The lengths are the footholds' distances (a foothold may lie off its grid point: planner.hpp, Candidates).
bool PaperSearch::breaks_length_rule(std::int64_t k, std::int64_t previous_level, std::int64_t c) const {
  if (previous_level <= 0) return false;
  const double here = cache_->foothold(k)->x;
  const double change =
      std::abs((cache_->foothold(c)->x - here) - (here - cache_->foothold(k - previous_level)->x));
  return change > max_length_change + 1e-9;
}

void PaperSearch::order_candidates(std::vector<Candidate>& out, std::int64_t k, std::int64_t previous_level,
                                   bool strict) {
  std::vector<std::int64_t> lengths;
  order_lengths(lengths, lengths_, goal_ - cache_->foothold(k)->x, preferred_step_length(cache_->body()),
                cache_->resolution());
  out.clear();
  for (std::int64_t l : lengths) {
    const std::int64_t c = k + l;
    if (!cache_->foothold(c)) continue;
    if (!within_step_limits(*limits_, cache_->foothold(k)->x, cache_->foothold(c)->x)) continue;
    const int risers = cache_->risers(k, c);
    const int off_stride = risers > 0 ? std::abs(risers - settings_->stair_stride) : 0;
    const bool abrupt = risers == 0 && breaks_length_rule(k, previous_level, c);
    if (strict && (off_stride > 0 || abrupt)) continue;
    out.push_back({c, risers == 0 ? l : 0, off_stride, abrupt});
  }
  if (!strict) {
    // Fewest risers off the stride, then the length rule kept; within each, the order by the target.
    std::stable_sort(out.begin(), out.end(), [](const Candidate& a, const Candidate& b) {
      if (a.off_stride != b.off_stride) return a.off_stride < b.off_stride;
      return a.abrupt < b.abrupt;
    });
  }
}

bool PaperSearch::search(std::int64_t k, std::int64_t previous_level, int remaining, bool strict,
                         std::int64_t* first) {
  if (reaches_goal(cache_->foothold(k)->x, goal_, cache_->resolution()) || remaining == 0) return true;
  const bool memo = settings_->reuse_feasibility;
  const std::uint64_t key = memo_key(k, previous_level, strict);
  if (memo) {
    // The top level must find its first step, so only deeper levels may answer from what is known alive.
    if (auto it = alive_.find(key); first == nullptr && it != alive_.end() && it->second >= remaining)
      return true;
    if (auto it = dead_.find(key); it != dead_.end() && it->second <= remaining) return false;
  }
  if (!budget_->spend()) return false;
  std::vector<Candidate> order;
  order_candidates(order, k, previous_level, strict);
  for (const Candidate& c : order) {
    const std::size_t syntheses = cache_->syntheses();
    const bool feasible = cache_->feasible(k, c.k);
    if (cache_->syntheses() != syntheses && !budget_->in_time()) return false;
    if (!feasible) continue;
    if (search(c.k, c.level_length, remaining - 1, strict, nullptr)) {
      if (first) *first = c.k;
      if (memo) {
        int& a = alive_[key];
        a = std::max(a, remaining);
      }
      return true;
    }
    if (budget_->exhausted()) return false;
  }
  if (memo) {
    auto [it, inserted] = dead_.try_emplace(key, remaining);
    if (!inserted) it->second = std::min(it->second, remaining);
  }
  return false;
}

Result<std::int64_t> PaperSearch::next(StepCache& cache, const PlannerSettings& settings,
                                       const std::vector<StepLengthLimit>& limits, int lookahead,
                                       std::int64_t from, std::int64_t previous, double goal,
                                       Budget& budget) {
  cache_ = &cache;
  settings_ = &settings;
  limits_ = &limits;
  budget_ = &budget;
  goal_ = goal;
  lengths_ = candidate_lengths(cache.body(), cache.resolution());
  // The level step that led to `from` (0: the start, or a step that changed height).
  const std::int64_t previous_level =
      previous >= 0 && cache.risers(previous, from) == 0 ? from - previous : 0;
  std::int64_t first = from;
  bool found = search(from, previous_level, lookahead, true, &first);
  if (!found && !budget.exhausted()) found = search(from, previous_level, lookahead, false, &first);
  char text[200];
  const double x = cache.foothold(from)->x;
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
