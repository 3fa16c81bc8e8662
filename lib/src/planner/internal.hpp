#pragma once
// Internals shared by the planner's source files (not installed; lib/src only).

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "stride/planner.hpp"

namespace stride::detail {

// A planning call's node and time budget.
class Budget {
 public:
  Budget(std::size_t nodes, double seconds)
      : node_limit_(nodes), seconds_(seconds), start_(std::chrono::steady_clock::now()) {}
  // Counts one node and reads the clock; false once the budget is spent (and from then on).
  bool spend();
  // Reads the clock only; false once the budget is spent. Called after every step synthesis, so that a node
  // that synthesises tens of candidate steps does not overrun the time budget by more than one of them.
  bool in_time();
  bool exhausted() const { return !why_.empty(); }
  const std::string& why() const { return why_; }  // "node budget of 100 nodes", empty while not exhausted
  std::size_t nodes() const { return nodes_; }
  double elapsed() const;

 private:
  std::size_t node_limit_;
  double seconds_;
  std::chrono::steady_clock::time_point start_;
  std::size_t nodes_ = 0;
  std::string why_;
};

// Candidate step lengths in grid spacings (planner.hpp: Candidates).
struct LengthRange {
  std::int64_t min = 1, max = 1;
};
LengthRange candidate_lengths(const Body& body, double resolution);

// True when a foothold at x reaches the goal (planner.hpp: Goal tolerance).
inline bool reaches_goal(double x, double goal, double resolution) { return x >= goal - 0.5 * resolution; }

// The paper planner's depth-first search with its memo of dead ends (states from which no feasible plan of r
// more steps exists) and live ends (from which one does). A state is a foothold with the length of the level
// step that led there (the gradual-step rule depends on it) and the search's mode (strict or not).
class PaperSearch {
 public:
  // The first step of the first feasible plan of `lookahead` steps (or fewer, reaching the goal) from grid
  // point `from` (reached from `previous`, -1 at the start), or an Error (no_plan) when there is none or the
  // budget ran out. Strict first, then among all candidates (planner.hpp: Stairs and gradual steps). Only
  // steps within `limits` are taken (planner.hpp: Step limits).
  Result<std::int64_t> next(StepCache& cache, const PlannerSettings& settings,
                            const std::vector<StepLengthLimit>& limits, int lookahead, std::int64_t from,
                            std::int64_t previous, double goal, Budget& budget);
  void forget() {
    dead_.clear();
    alive_.clear();
  }

 private:
  struct Candidate {
    std::int64_t k;             // grid point
    std::int64_t level_length;  // the step's length in spacings if it is level, else 0
    int off_stride;             // risers more or fewer than the stair stride (level steps: 0)
    bool abrupt;                // breaks the gradual-step rule
  };
  bool breaks_length_rule(std::int64_t k, std::int64_t previous_level, std::int64_t c) const;
  void order_candidates(std::vector<Candidate>& out, std::int64_t k, std::int64_t previous_level,
                        bool strict);
  bool search(std::int64_t k, std::int64_t previous_level, int remaining, bool strict, std::int64_t* first);
  StepCache* cache_ = nullptr;
  const PlannerSettings* settings_ = nullptr;
  const std::vector<StepLengthLimit>* limits_ = nullptr;
  Budget* budget_ = nullptr;
  double goal_ = 0;
  LengthRange lengths_;
  std::unordered_map<std::uint64_t, int> dead_;   // state -> least r known to fail
  std::unordered_map<std::uint64_t, int> alive_;  // state -> greatest r known to succeed
};

// The least-cost sequence of grid points from `from` to the goal (including `from`), or an Error (no_plan)
// naming the furthest reachable foothold. Only steps within `limits` are taken (planner.hpp: Step limits).
// `previous`: the grid point before `from` (-1: none).
Result<std::vector<std::int64_t>> optimal_path(StepCache& cache, const PlannerSettings& settings,
                                               const std::vector<StepLengthLimit>& limits, std::int64_t from,
                                               std::int64_t previous, double goal, Budget& budget);

// The planner behind plan_route and LiveWalker: stands at a grid point, chooses the next.
class RoutePlanner {
 public:
  RoutePlanner(const Terrain& terrain, const Body& body, const PlannerSettings& settings, const Route& route);
  RoutePlanner(const Terrain& terrain, const Body& body, const PlannerSettings& settings, const Route& route,
               StepCache& shared);
  StepCache& cache() { return *cache_; }
  const Body& body() const { return body_; }
  double goal() const { return goal_; }
  std::int64_t current() const { return current_; }
  bool at_goal() const { return reaches_goal(cache_->foothold(current_)->x, goal_, settings_.resolution); }
  // The next grid point; adds the nodes searched to stats. Errors carry the standing foot's x.
  Result<std::int64_t> next(PlanStats& stats);
  void advance(std::int64_t k) {
    previous_ = current_;
    current_ = k;
    ++path_position_;
  }
  void set_body(const Body& body);
  void set_goal(double goal);
  int lookahead_for_current() const;

 private:
  const Terrain* terrain_;
  Body body_;
  PlannerSettings settings_;
  double goal_;
  std::vector<StepLengthLimit> step_limits_;
  std::unique_ptr<StepCache> own_cache_;
  StepCache* cache_;
  std::int64_t current_ = 0;
  std::int64_t previous_ = -1;  // the grid point before current_ (-1: none, the start)
  PaperSearch paper_;
  std::vector<std::int64_t> path_;  // optimal: the planned route, path_[path_position_] == current_
  std::size_t path_position_ = 0;
};

Error no_plan(const std::string& message, double x);

}  // namespace stride::detail
