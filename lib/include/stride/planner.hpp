#pragma once
// Footstep planner (paper §3.2, §5.3): where each foot lands so that the walk reaches its goal.
//
// A candidate step is feasible exactly when synthesise_step() accepts it (both feet fully on one straight
// surface, level or sloped, keyframes reachable and within joint limits, a swing curve that clears the
// terrain). A step depends only on its two footholds, the body and the terrain, so its feasibility is computed
// once per (from, to) pair and kept (StepCache).
//
//   Search::paper    the paper's planner: candidates for the next step in order of closeness to the target
//                    step length, n steps ahead depth first, backing up to step i-1 when step i has no
//                    feasible foothold; the first feasible n-step plan is taken, its first step committed,
//                    and planning starts again from there.
//   Search::optimal  beyond the paper (its §6 future work): the plan of least cost to the goal over the whole
//                    route, each step's feasibility computed once and reused. Finds a way wherever one exists
//                    among the candidates, and says so, naming the x where the walk cannot go on, where none
//                    does.
//
// Rules the paper leaves open, chosen here:
//
//   Candidates.  Candidate footholds come from a grid along x: grid point k at x = route.from + k *
//     resolution (k >= 0, integer). The lengths tried run from step_range(body).min to step_range(body).max
//     (see StepRange), every spacing in between: k * resolution for k = ceil(min / resolution - 1e-9) ..
//     floor(max / resolution + 1e-9). A grid point's foot stands at its x when the whole foot fits there on
//     one straight surface, level or sloped (foothold_at: pitched to a slope); otherwise at the nearest x of its cell [x - resolution / 2, x +
//     resolution / 2) where it fits (so a tread that holds the foot at one x only, 0.25 m for the default
//     body, is used wherever the grid falls); with none, the grid point is dropped before any step is
//     synthesised. The start (k = 0) stands at route.from or nowhere. Step lengths, the gradual-step rule,
//     costs and the goal use the footholds' x; the paper planner's candidate order uses the grid lengths.
//   Target length and order (paper planner).  With r = goal - x metres still to go, the step aims at
//     r / max(1, round(r / preferred)): the preferred length (preferred_step_length) stretched or shrunk so that
//     the remaining distance is covered in whole, even steps, and exactly r for the last step. Candidates are
//     tried by increasing |length - target|; on a tie the longer step first.
//   Stairs and gradual steps (both searches; people's gait, not the paper's).  A step's risers
//     (StepCache::risers) are the height changes between the surface it leaves and the one it lands on: 0
//     for a level step, 1 onto the next tread, 2 when it skips a tread. On stairs a step should climb or
//     descend settings.stair_stride risers (1: every tread used once, by alternating feet). On level ground
//     two successive level steps should differ in length by at most max_length_change (0.15 m), so an
//     adjustment before a riser, block, gap or ledge is spread over the steps before it. The paper planner
//     first searches only among candidates that keep both rules (a strict search); only when that finds no
//     plan of its look-ahead does it search again among all candidates, in the order: fewest risers off the
//     stride, then those that keep the length rule, then by closeness to the target. So it breaks a rule
//     only when its look-ahead sees no other way. The optimal planner prices both (Cost).
//   Foot placement on stairs.  The engine stands a foot only with the whole sole on one level surface
//     (foothold_at, synthesise_step), so the planner never lets a heel overhang a nose: the whole foot is on
//     the tread, which must hold the foot plus its edge margins (0.25 m for the default body; the foot is
//     placed within a grid cell where it fits, see Candidates). Where on the tread it stands follows from
//     the candidate order (closest to the preferred length): going up mostly nearer the next riser than the
//     nose, not always (README, Footstep planner, has the measurement); there is no placement rule yet.
//   Step limits (Route::step_limits; both searches).  A candidate step with any part inside a limit's (from,
//     to) longer than its `longest` (by more than 1e-9 m) is not taken, as if it were infeasible: the limits
//     shorten the steps where a path turns (turning_step_limits). The paper planner's target and order are
//     unchanged (so it takes the candidate nearest the target that the limits allow); the optimal planner's
//     estimate stays a lower bound (shorter steps only cost more), so it still finds a way wherever the
//     candidates within the limits hold one and names the furthest foothold it reached otherwise.
//   Goal tolerance.  The goal is reached by the first foothold with x >= goal - resolution / 2 (the goal
//     rounded to the grid, or anywhere beyond it when no foot can stand there). A route whose start already
//     reaches the goal has no steps.
//   Automatic look-ahead (lookahead 0, automatic_lookahead()).  Counted again before every committed step:
//     the terrain breaks (ends of level surfaces: risers, block sides, gap edges, slopes) within 3 preferred
//     step lengths ahead of the standing foot. None: smooth ground, n = 5; one or two: n = 3; three or more:
//     rough ground, n = 2 (the paper: 2-3 usually, 4-5 on flat ground, fewer on rough).
//   Cost (optimal planner).  Each step costs weights.per_step + weights.length_deviation * |length -
//     preferred| + weights.climb * max(0, rise) + weights.drop * max(0, -rise) (step_cost), rise being the
//     height change of the foot, plus weights.stair_stride * |risers - stair_stride| for a step that changes
//     height, plus weights.length_change * |change| / max_length_change when it and the step before it are
//     both level and their lengths differ by more than max_length_change (transition_cost). The plan
//     minimises the sum over the route (A* with an admissible, consistent estimate from steps and length
//     deviation alone). The gradual-step term is priced against the step by which the search reached a
//     foothold at least cost, so the search stays over footholds (as fast as without the term); the plan is
//     least-cost among the candidates for every term but that one, which it honours where the cheapest way
//     to each foothold allows.
//   Budgets.  Every planning call (one committed step of the paper planner, the whole route of the optimal
//     one) stops after node_budget search nodes or time_budget seconds and fails with ErrorKind::no_plan
//     saying which ran out. Paper planner: a node is one visit of a foothold in the depth-first search.
//     Optimal: one foothold taken off the open list. The optimal search only considers footholds from
//     route.from to one longest step beyond the goal, so it ends even with an unlimited budget. The clock is
//     read at every node and after every step synthesis (a paper-planner node may synthesise tens of
//     candidate steps), so a time budget is overrun by at most about one synthesise_step call (README,
//     Footstep planner, has the measurements). The search a time budget ends depends on the machine's speed;
//     for reproducible plans use a node budget and a generous time budget.
//   Stuck.  When no plan exists the planners fail with ErrorKind::no_plan, Error::x the x where the walk
//     cannot go on: for the paper planner the foothold it stands on (it committed to it), for the optimal one
//     the furthest foothold reachable from the start.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "stride/body.hpp"
#include "stride/motion.hpp"
#include "stride/path.hpp"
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
  double stair_stride = 10.0;     // per riser a step climbs or descends more or fewer than stair_stride
  double length_change = 10.0;    // per max_length_change of length change between two successive level
                                  // steps, when they differ by more than max_length_change
  bool operator==(const CostWeights&) const = default;
};

// The most two successive level steps should differ in length, m (the visual regulation of gait: people
// adjust their steps over the last two or three before an obstacle).
inline constexpr double max_length_change = 0.15;

struct PlannerSettings {
  Search search = Search::paper;
  int lookahead = 3;         // steps planned ahead, 1..6; 0 means automatic (automatic_lookahead)
  double resolution = 0.02;  // spacing of candidate footholds along x, m
  CostWeights weights;
  // Risers a step on stairs should climb or descend: 1 (one tread per step, as people climb) or 2 (two at
  // once). Another number of risers is taken only where the terrain leaves no other way.
  int stair_stride = 1;
  std::size_t node_budget = 2'000'000;  // search nodes per planning call before giving up with a clear result
  double time_budget = 10.0;            // s of planning per call before giving up with a clear result
  // Keep each step's feasibility once computed (and, in the paper planner, which footholds are known dead
  // ends for how many steps ahead). false: the paper's plain depth-first search, every step synthesised anew
  // each time it is met. The plans are the same either way; only the time differs.
  bool reuse_feasibility = true;
  bool operator==(const PlannerSettings&) const = default;
};

// The longest step allowed on part of a route: a step with any part inside (from, to) (route x, m; on a path
// its arc length) is at most `longest` m long. Made by turning_step_limits for the arcs of a path.
struct StepLengthLimit {
  double from = 0, to = 0;  // route x, m
  double longest = 0;       // m
  bool operator==(const StepLengthLimit&) const = default;
};

// Where the walk starts (both feet standing, ankle x) and where it should end (ankle x of the last foothold
// at or beyond `to`, within the planner's tolerance), engine frame, m; and where steps must be shorter than the
// candidates allow (none: nowhere). Both searches take only steps within every limit they touch.
struct Route {
  Route() = default;
  Route(double from_x, double to_x, std::vector<StepLengthLimit> limits = {})
      : from(from_x), to(to_x), step_limits(std::move(limits)) {}
  double from = 0;
  double to = 0;
  std::vector<StepLengthLimit> step_limits;  // in order of x, not overlapping
  bool operator==(const Route&) const = default;
};

// The step limits that keep a walk along `path` within the turning limit (plane_walk.hpp, max_turn_per_step):
// a foot's heading turns from one foothold to its next by the path's heading change over those two steps, so
// each step may turn it by at most half the limit: on an arc of radius r a step touching it is at most r *
// max_turn_per_step / 2 long (0.65 m at min_corner_radius(0.65)). A step that touches several arcs is held to
// the shortest of their limits, so its turn stays within half the limit whatever part of it lies on each. One
// limit per arc of the path, over the arc's arc lengths; none for straight pieces (or a sharp corner, whose
// heading jump no step length can bound).
std::vector<StepLengthLimit> turning_step_limits(const GroundPath& path);

// Whether a step from route x `from_x` to `to_x` keeps every limit it touches (limits as in Route).
bool within_step_limits(const std::vector<StepLengthLimit>& limits, double from_x, double to_x);

// A user's command while walking: from the first step that starts at or after `at` (s), the named values
// change.
struct WalkInput {
  double at = 0;
  std::optional<double> speed, step_length, lift_height, goal;
  bool operator==(const WalkInput&) const = default;
};

struct PlanStats {
  std::size_t nodes = 0;                 // search nodes expanded
  std::size_t feasibility_checks = 0;    // synthesise_step calls
  std::vector<double> seconds_per_step;  // planning time for each committed step (optimal: the whole search
                                         // is counted against the first step, later steps cost 0)
};

struct Plan {
  std::vector<Foothold> footholds;  // the start, then one per step
  PlanStats stats;
};

// Rules: settings: the ranges of planner_fields and cost_weight_fields (stride/fields.hpp: search one of
// Search's values, lookahead 0..6, stair_stride 1 or 2, resolution in [0.005, 0.2] m, every weight finite
// and >= 0, node_budget >= 1, time_budget in (0, 3600] s); the first broken one, naming the field
// ("resolution", "weights.climb"). route: both ends finite and within max_terrain_extent ("route.from");
// each step limit's ends finite with from <= to, its longest finite and > 0, each limit after the one before
// it (from >= the previous to) ("route.step_limits").
// A broken rule is ErrorKind::invalid_argument.
Status validate(const PlannerSettings& settings);
Status validate(const Route& route);

// The step lengths candidates are drawn from, m, and why:
//   min = min(0.5 * foot length, preferred): shorter steps are shuffles, not steps.
//   max = max(2 * leg length * sin(|hip.min|), preferred), at most 1.6 * leg length: at keyframe 2 of a
//     flat or upward step the trailing leg is straight, the pelvis halfway; a longer step would need the
//     trailing hip extended beyond its limit (2 * 0.846 * sin 30 deg = 0.846 m for the default body).
struct StepRange {
  double min = 0, max = 0;
};
StepRange step_range(const Body& body);

// The look-ahead the automatic rule picks with the standing foot at x (rule in the header comment above).
int automatic_lookahead(const Terrain& terrain, const Body& body, double x);

// The cost of one step under the weights (rule in the header comment above).
double step_cost(const CostWeights& weights, const Body& body, Foothold from, Foothold to);
// The optimal planner's terms for stairs and gradual steps (rule in the header comment above): `risers` of
// this step (StepCache::risers), its length and, when the step before it was level, that one's length
// (previous_level_length <= 0: there was none, or it was not level).
double transition_cost(const CostWeights& weights, int stair_stride, int risers, double length,
                       double previous_level_length);

// Feasibility of the steps between grid footholds (x = origin + k * resolution), each computed at most once
// and kept with its geometry (so a walk along a plan synthesises nothing again). Holds a pointer to the
// terrain, which must outlive it. The geometry of a step does not depend on the body's speed or step_length,
// so changing those keeps the cache; any other change of the body empties it (rebind). Its state is private
// (as LiveWalker's): moving a cache is cheap, copying it is not offered.
class StepCache {
 public:
  StepCache(const Terrain& terrain, const Body& body, double origin, double resolution, bool reuse = true);
  StepCache(StepCache&&) noexcept;
  StepCache& operator=(StepCache&&) noexcept;
  ~StepCache();

  // For plan_route: made for this terrain, origin, resolution and reuse, with a body of the same step
  // geometry.
  bool fits(const Terrain& terrain, const Body& body, double origin, double resolution, bool reuse) const;

  double x(std::int64_t k) const;  // the x of grid point k, m
  // Where the foot of grid point k stands (at its x or within its cell, see Candidates), or nothing; cached.
  std::optional<Foothold> foothold(std::int64_t k);
  // Whether the step from grid point `from` to `to` is feasible (synthesise_step succeeds; both feet
  // supported). With reuse, a step on open level ground (one level surface from one leg-plus-foot length
  // behind the trailing ankle to as far beyond the leading one, so nothing else is within the step's reach)
  // is the same step wherever it is taken: its feasibility is known from its length once one such step has
  // been synthesised.
  bool feasible(std::int64_t from, std::int64_t to);
  // The step's geometry (check_step's: no joint turns), or nullptr when it is infeasible (or a foot is
  // unsupported). The pointer stays valid as long as the cache and its body; without reuse only until the next
  // call.
  const StepGeometry* step(std::int64_t from, std::int64_t to);
  // The height changes between the surface the foot at `from` stands on and the one at `to`: 0 when they
  // are at one height, otherwise 1 plus the level surfaces between them at heights strictly between theirs
  // (1: onto the next tread; 2: a tread skipped). Either foot unsupported: 0.
  int risers(std::int64_t from, std::int64_t to);
  // Adopts a new body: keeps what is known when only speed or step_length changed, forgets it otherwise.
  void rebind(const Body& body);

  const Terrain& terrain() const;
  const Body& body() const;
  double origin() const;
  double resolution() const;
  std::size_t syntheses() const;    // synthesise_step calls so far
  std::size_t known_steps() const;  // steps whose geometry (or infeasibility) is kept

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// Plans the footholds from route.from to route.to. Fails with ErrorKind::no_plan and the x where the walk is
// blocked when no way is found (or the budget runs out, said so in the message); with invalid_argument when
// the settings, route or body break their rules or no foot can stand at route.from.
Result<Plan> plan_route(const Terrain& terrain, const Body& body, const PlannerSettings& settings,
                        const Route& route);

// The same, sharing feasibility with other calls on the same terrain and body: the cache must have been made
// for this terrain with origin route.from, the settings' resolution and reuse, and a body of the same step
// geometry (otherwise invalid_argument). Planning several routes or searches from one start reuses every step
// known.
Result<Plan> plan_route(const Terrain& terrain, const Body& body, const PlannerSettings& settings,
                        const Route& route, StepCache& cache);

// One committed step of a live walk: where the foot went and which frames it added.
struct LiveStep {
  Foot foot = Foot::right;      // the foot that swung (for the closing stop phase: the foot set down)
  Foothold from, to;            // trailing and leading foothold (stop phase: both the last foothold)
  std::size_t first_frame = 0;  // the step's frames are motion().frames[first_frame, end_frame)
  std::size_t end_frame = 0;
  double planning_seconds = 0;  // time spent choosing this step
  bool finished = false;        // this was the closing stop phase: the walk is over
};

// The step-at-a-time interface for programs that drive a character live (the paper's EAI link): ask for the
// next step and its frames, change speed, step length, lift height or goal between steps. Each call plans one
// step (paper planner: one bounded look-ahead search from the standing foot; optimal: the route is planned on
// the first call and again after a command that changes the goal or the body, then followed) and synthesises
// its frames. A command takes effect from the first step that starts at or after its `at` (an `at` already
// past: the next step), and the next plan is made from the standing foot with the new body and goal, so it
// stays feasible. A goal at or behind the standing foot ends the walk at the next call. The terrain must
// outlive the walker.
class LiveWalker {
 public:
  static Result<LiveWalker> start(const Terrain& terrain, const Body& body, const PlannerSettings& settings,
                                  const Route& route, const WalkOptions& options = {});
  LiveWalker(LiveWalker&&) noexcept;
  LiveWalker& operator=(LiveWalker&&) noexcept;
  ~LiveWalker();

  // Queues a command. Fails (and queues nothing) when a value breaks the body's rules or is not finite.
  Status command(const WalkInput& input);
  // Plans and synthesises the next step, or, once the goal is reached, the closing stop phase. Fails with
  // ErrorKind::no_plan (and x) when the walk is stuck; the walk so far stays readable in motion().
  Result<LiveStep> next_step();

  bool done() const;             // the stop phase has been added
  const Motion& motion() const;  // every frame so far
  const Plan& plan() const;      // footholds so far and planning statistics
  Foothold standing() const;     // where the leading foot stands now
  const Body& body() const;      // the body in use for the next step
  double goal() const;
  double time() const;  // s, the end of the frames so far

 private:
  struct State;
  explicit LiveWalker(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

// Plans and synthesises the whole walk, applying the inputs as it goes: LiveWalker run to the goal.
Result<Motion> walk_route(const Terrain& terrain, const Body& body, const PlannerSettings& settings,
                          const Route& route, const std::vector<WalkInput>& inputs = {},
                          const WalkOptions& options = {});

}  // namespace stride
