#pragma once
// Footstep planner (paper §3.2, §5.3): where each foot lands so that the walk reaches its goal.
//
// A candidate step is feasible exactly when synthesise_step() accepts it (both feet fully on one level surface,
// keyframes reachable and within joint limits, a swing curve that clears the terrain).
//
//   Search::paper    the paper's planner: candidates for the next step in order of closeness to the preferred
//                    step length, n steps ahead depth first, backing up to step i-1 when step i has no feasible
//                    foothold; the first feasible n-step plan is taken, its first step committed, and planning
//                    starts again from there.
//   Search::optimal  beyond the paper (its §6 future work): the plan of least cost to the goal over the whole
//                    route, each step's feasibility computed once and reused. Finds a way wherever one exists
//                    among the candidates, and says so, naming the x where the walk cannot go on, where none does.
//
// (Interface fixed here; the implementation and its documented rules belong to the footstep-planner issue.)

#include <cstddef>
#include <optional>
#include <vector>

#include "stride/body.hpp"
#include "stride/motion.hpp"
#include "stride/result.hpp"
#include "stride/step.hpp"
#include "stride/terrain.hpp"

namespace stride {

enum class Search { paper, optimal };
const char* to_string(Search s);

// Weights of a plan's cost (dimensionless per unit named).
struct CostWeights {
  double per_step = 1.0;          // each step
  double length_deviation = 2.0;  // per metre of |step length - preferred step length|
  double climb = 3.0;             // per metre of height climbed
  double drop = 1.5;              // per metre of height dropped
};

struct PlannerSettings {
  Search search = Search::paper;
  int lookahead = 3;                    // steps planned ahead, 1..6; 0 means automatic (rule in planner.cpp)
  double resolution = 0.02;             // spacing of candidate footholds along x, m
  CostWeights weights;
  std::size_t node_budget = 2'000'000;  // search nodes per planning call before giving up with a clear result
  double time_budget = 10.0;            // s of planning per call before giving up with a clear result
};

// Where the walk starts (both feet standing, ankle x) and where it should end (ankle x of the last foothold at or
// beyond `to`, within the planner's tolerance), engine frame, m.
struct Route {
  double from = 0;
  double to = 0;
};

// A user's command while walking: from the first step that starts at or after `at` (s), the named values change.
struct WalkInput {
  double at = 0;
  std::optional<double> speed, step_length, lift_height, goal;
};

struct PlanStats {
  std::size_t nodes = 0;               // search nodes expanded
  std::size_t feasibility_checks = 0;  // synthesise_step calls
  std::vector<double> seconds_per_step;  // planning time for each committed step
};

struct Plan {
  std::vector<Foothold> footholds;  // the start, then one per step
  PlanStats stats;
};

Status validate(const PlannerSettings& settings);
Status validate(const Route& route);

// Plans the footholds from route.from to route.to. Fails with ErrorKind::no_plan and the x where the walk is
// blocked when no way is found (or the budget runs out, said so in the message).
Result<Plan> plan_route(const Terrain& terrain, const Body& body, const PlannerSettings& settings,
                        const Route& route);

// Plans and synthesises the whole walk, applying the inputs as it goes.
Result<Motion> walk_route(const Terrain& terrain, const Body& body, const PlannerSettings& settings,
                          const Route& route, const std::vector<WalkInput>& inputs = {},
                          const WalkOptions& options = {});

}  // namespace stride
