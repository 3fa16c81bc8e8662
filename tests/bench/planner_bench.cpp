// Planner benchmarks: planning time per committed step (median, worst, the first and the worst later step;
// counters in ms) for the paper planner with n = 1, 3, 5 and the optimal planner on flat ground, stairs and the
// trap; the paper's plain depth-first search against the one reusing feasibility, as a ratio; a 100-step route
// planned optimally. Each iteration plans from scratch (a fresh StepCache), so the numbers include every step
// synthesis.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <vector>

#include "stride/planner.hpp"

namespace {
using namespace stride;

enum World { flat, stairs, trap };
const char* world_name(int w) { return w == flat ? "flat" : w == stairs ? "stairs" : "trap"; }

Terrain make(int world) {
  switch (world) {
    case flat:
      return Terrain::from_features(std::vector{TerrainFeature::flat(12)}).value();
    case stairs:
      return Terrain::from_features(std::vector{TerrainFeature::flat(2),
                                                TerrainFeature::stairs(8, 0.12, 0.36),
                                                TerrainFeature::flat(3)})
          .value();
    default:
      return Terrain::from_features(std::vector{TerrainFeature::flat(2), TerrainFeature::step(-0.2),
                                                TerrainFeature::flat(0.36), TerrainFeature::step(0.4),
                                                TerrainFeature::flat(3)})
          .value();
  }
}
Route route_on(int world) {
  return world == stairs ? Route{0.3, 7.5} : world == flat ? Route{0.3, 11.5} : Route{0.3, 5.0};
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

void report_steps(benchmark::State& state, std::vector<double> seconds, const std::vector<double>& first,
                  const std::vector<double>& later_worst, std::size_t checks, std::size_t nodes) {
  // Median and worst planning time of a committed step over all iterations, the mean per step (the optimal
  // planner spends all of it before the first step); the first step (it plans the whole look-ahead from
  // standing) and the worst of the later ones (each adds about one step at the look-ahead's end), each the
  // median over the iterations; steps, syntheses and nodes of one plan.
  if (seconds.empty()) return;
  double total = 0;
  for (double s : seconds) total += s;
  std::sort(seconds.begin(), seconds.end());
  state.counters["median_ms"] = 1e3 * seconds[seconds.size() / 2];
  state.counters["worst_ms"] = 1e3 * seconds.back();
  state.counters["first_ms"] = 1e3 * median(first);
  state.counters["worst_later_ms"] = 1e3 * median(later_worst);
  state.counters["mean_ms"] = 1e3 * total / static_cast<double>(seconds.size());
  state.counters["steps"] = static_cast<double>(seconds.size()) / static_cast<double>(state.iterations());
  state.counters["syntheses"] = static_cast<double>(checks);
  state.counters["nodes"] = static_cast<double>(nodes);
}

// Args: world, lookahead (0 = the optimal planner).
void BM_PlanPerStep(benchmark::State& state) {
  const int world = static_cast<int>(state.range(0)), n = static_cast<int>(state.range(1));
  const Terrain terrain = make(world);
  const Body body;
  PlannerSettings settings;
  settings.search = n == 0 ? Search::optimal : Search::paper;
  settings.lookahead = n == 0 ? 3 : n;
  state.SetLabel(std::string(world_name(world)) + (n == 0 ? " optimal" : " paper n=" + std::to_string(n)));
  std::vector<double> seconds, first, later_worst;
  std::size_t checks = 0, nodes = 0;
  bool ok = true;
  for (auto _ : state) {
    Result<Plan> plan = plan_route(terrain, body, settings, route_on(world));
    ok = plan.ok();
    if (!ok) {
      state.SetLabel(std::string(world_name(world)) + " n=" + std::to_string(n) + ": " +
                     plan.error().message);
      continue;
    }
    const std::vector<double>& per_step = plan->stats.seconds_per_step;
    seconds.insert(seconds.end(), per_step.begin(), per_step.end());
    if (per_step.size() > 1) {
      first.push_back(per_step.front());
      later_worst.push_back(*std::max_element(per_step.begin() + 1, per_step.end()));
    }
    checks = plan->stats.feasibility_checks;
    nodes = plan->stats.nodes;
    benchmark::DoNotOptimize(plan);
  }
  if (ok) report_steps(state, seconds, first, later_worst, checks, nodes);
}
BENCHMARK(BM_PlanPerStep)
    ->ArgsProduct({{flat, stairs, trap}, {1, 3, 5, 0}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

// The paper planner with n = 3 and 5 on flat ground, stairs and the trap: plain depth-first search (every step
// synthesised anew each time it is met) against the one that keeps feasibility, in one run; ratio = plain /
// reuse wall time, cpu_ratio = the same in the process's CPU time (std::clock), which a loaded machine's
// preemption does not inflate (at load 9 the wall ratio on the stairs ranged 1.7-10.6 from run to run).
void BM_PlainVersusReuse(benchmark::State& state) {
  const int world = static_cast<int>(state.range(0));
  const Terrain terrain = make(world);
  const Body body;
  PlannerSettings reuse;
  reuse.lookahead = static_cast<int>(state.range(1));
  PlannerSettings plain = reuse;
  plain.reuse_feasibility = false;
  double plain_s = 0, reuse_s = 0, plain_cpu = 0, reuse_cpu = 0;
  std::size_t plain_checks = 0, reuse_checks = 0;
  for (auto _ : state) {
    const std::clock_t c0 = std::clock();
    auto t0 = std::chrono::steady_clock::now();
    Result<Plan> a = plan_route(terrain, body, plain, route_on(world));
    auto t1 = std::chrono::steady_clock::now();
    const std::clock_t c1 = std::clock();
    Result<Plan> b = plan_route(terrain, body, reuse, route_on(world));
    auto t2 = std::chrono::steady_clock::now();
    const std::clock_t c2 = std::clock();
    plain_s += std::chrono::duration<double>(t1 - t0).count();
    reuse_s += std::chrono::duration<double>(t2 - t1).count();
    plain_cpu += static_cast<double>(c1 - c0) / CLOCKS_PER_SEC;
    reuse_cpu += static_cast<double>(c2 - c1) / CLOCKS_PER_SEC;
    if (a.ok()) plain_checks = a->stats.feasibility_checks;
    if (b.ok()) reuse_checks = b->stats.feasibility_checks;
  }
  state.SetLabel(std::string(world_name(world)) + " n=" + std::to_string(state.range(1)));
  state.counters["plain_ms"] = 1e3 * plain_s / static_cast<double>(state.iterations());
  state.counters["reuse_ms"] = 1e3 * reuse_s / static_cast<double>(state.iterations());
  state.counters["ratio"] = reuse_s > 0 ? plain_s / reuse_s : 0;
  state.counters["plain_cpu_ms"] = 1e3 * plain_cpu / static_cast<double>(state.iterations());
  state.counters["reuse_cpu_ms"] = 1e3 * reuse_cpu / static_cast<double>(state.iterations());
  state.counters["cpu_ratio"] = reuse_cpu > 0 ? plain_cpu / reuse_cpu : 0;
  state.counters["plain_syntheses"] = static_cast<double>(plain_checks);
  state.counters["reuse_syntheses"] = static_cast<double>(reuse_checks);
}
BENCHMARK(BM_PlainVersusReuse)
    ->ArgsProduct({{flat, stairs, trap}, {3, 5}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(10);

// A 100-step route on flat ground planned by the optimal planner (target: under 50 ms).
void BM_Optimal100Steps(benchmark::State& state) {
  const Terrain terrain = Terrain::from_features(std::vector{TerrainFeature::flat(75)}).value();
  const Body body;
  PlannerSettings settings;
  settings.search = Search::optimal;
  std::size_t steps = 0, checks = 0;
  for (auto _ : state) {
    Result<Plan> plan =
        plan_route(terrain, body, settings, Route{0.3, 0.3 + 100 * preferred_step_length(body)});
    if (plan.ok()) {
      steps = plan->footholds.size() - 1;
      checks = plan->stats.feasibility_checks;
    }
    benchmark::DoNotOptimize(plan);
  }
  state.counters["steps"] = static_cast<double>(steps);
  state.counters["syntheses"] = static_cast<double>(checks);
}
BENCHMARK(BM_Optimal100Steps)->Unit(benchmark::kMillisecond)->Iterations(3);

// One step synthesis, for scale (what the planners spend their time on).
void BM_SynthesiseFlatStep(benchmark::State& state) {
  const Terrain terrain = make(flat);
  const Body body;
  for (auto _ : state) benchmark::DoNotOptimize(synthesise_step(terrain, body, {1.0, 0}, {1.64, 0}));
}
BENCHMARK(BM_SynthesiseFlatStep)->Unit(benchmark::kMicrosecond);

}  // namespace
