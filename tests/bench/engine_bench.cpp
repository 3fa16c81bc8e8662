// Engine benchmarks: leg IK per call, one step synthesised on flat ground and on stairs, and a 100-step walk
// (frames per second of synthesis follow from its items_per_second counter).
#include <benchmark/benchmark.h>

#include "stride/stride.hpp"

namespace {
using namespace stride;

void BM_LegIk(benchmark::State& state) {
  const Body body;
  double x = 0;
  for (auto _ : state) {
    x += 1e-6;
    if (x > 0.2) x = 0;
    auto r = solve_leg(body, {0, 0.9}, {0.1 + x, 0.1}, 0.0);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_LegIk);

Terrain stairs_up() {
  return Terrain::from_features(std::vector{TerrainFeature::flat(2), TerrainFeature::stairs(12, 0.17, 0.30),
                                            TerrainFeature::flat(2)})
      .value();
}

void BM_StepFlat(benchmark::State& state) {
  const Terrain terrain = Terrain::from_features(std::vector{TerrainFeature::flat(5)}).value();
  const Body body;
  for (auto _ : state) {
    auto step = synthesise_step(terrain, body, {1.0, 0.0}, {1.65, 0.0});
    benchmark::DoNotOptimize(step);
  }
}
BENCHMARK(BM_StepFlat);

void BM_StepStairsUp(benchmark::State& state) {
  const Terrain terrain = stairs_up();
  const Body body;
  // Ankle x on the 2nd and 3rd treads.
  for (auto _ : state) {
    auto step = synthesise_step(terrain, body, {2.3 + 0.10, 0.34}, {2.6 + 0.10, 0.51});
    benchmark::DoNotOptimize(step);
  }
}
BENCHMARK(BM_StepStairsUp);

// 100 flat steps walked in the given gait (the human gait's overlay is checked per step on top of the paper's
// synthesis): run side by side for the human/paper ratio.
void walk_100_steps_flat(benchmark::State& state, Gait gait) {
  const Terrain terrain = Terrain::from_features(std::vector{TerrainFeature::flat(70)}).value();
  const Body body;
  std::vector<double> holds;
  for (int i = 0; i <= 100; ++i) holds.push_back(0.5 + 0.65 * i);
  WalkOptions options;
  options.gait = gait;
  std::size_t frames = 0;
  for (auto _ : state) {
    auto motion = walk(terrain, body, holds, options);
    frames = motion->frames.size();
    benchmark::DoNotOptimize(motion);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * frames));
  state.counters["frames"] = static_cast<double>(frames);
}
void BM_Walk100StepsFlat(benchmark::State& state) { walk_100_steps_flat(state, Gait::human); }
BENCHMARK(BM_Walk100StepsFlat)->Unit(benchmark::kMillisecond);
void BM_Walk100StepsFlatPaper(benchmark::State& state) { walk_100_steps_flat(state, Gait::paper); }
BENCHMARK(BM_Walk100StepsFlatPaper)->Unit(benchmark::kMillisecond);

// A stair step made human: the paper's synthesis plus with_human_gait (the overlay's checks at every piece
// edge, at the shares it needs).
void BM_StepStairsUpHuman(benchmark::State& state) {
  const Terrain terrain = stairs_up();
  const Body body;
  for (auto _ : state) {
    auto step = synthesise_step(terrain, body, {2.3 + 0.10, 0.34}, {2.6 + 0.10, 0.51});
    auto human = with_human_gait(body, *step, {}, &terrain);
    benchmark::DoNotOptimize(human);
  }
}
BENCHMARK(BM_StepStairsUpHuman);
}  // namespace
