// Exporter benchmarks: a 100-step walk on flat ground (66 m, footholds 0.65 m apart) written as X3D 3.3 with
// and without key reduction, and as VRML97. Counters: bytes written, frames, keys kept in all, and keys kept
// per interpolator (one counter per joint, named after its interpolator).
#ifdef STRIDE_HAVE_X3D
#include <benchmark/benchmark.h>

#include <sstream>

#include "stride/stride.hpp"
#include "stride/x3d/export.hpp"

namespace {
using namespace stride;

struct LongWalk {
  Terrain terrain;
  Motion motion;
};

const LongWalk& hundred_steps() {
  static const LongWalk walk_data = [] {
    Terrain terrain = Terrain::from_features(std::vector{TerrainFeature::flat(67)}).value();
    std::vector<double> holds;
    for (int i = 0; i <= 100; ++i) holds.push_back(0.5 + 0.65 * i);
    Motion motion = walk(terrain, Body{}, holds).value();
    return LongWalk{std::move(terrain), std::move(motion)};
  }();
  return walk_data;
}

void export_walk(benchmark::State& state, x3d::Format format, bool reduce) {
  const LongWalk& w = hundred_steps();
  x3d::ExportOptions options;
  options.reduce_keys = reduce;
  x3d::ExportStats stats;
  for (auto _ : state) {
    std::ostringstream out;
    auto status = x3d::write_scene(out, w.terrain, w.motion, format, options, &stats);
    if (!status) {
      state.SkipWithError(status.error().message.c_str());
      return;
    }
    benchmark::DoNotOptimize(out);
  }
  std::size_t keys = 0;
  for (const auto& [name, count] : stats.keys_per_interpolator) {
    state.counters[name] = static_cast<double>(count);
    keys += count;
  }
  state.counters["bytes"] = static_cast<double>(stats.bytes);
  state.counters["frames"] = static_cast<double>(stats.frames);
  state.counters["keys"] = static_cast<double>(keys);
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * stats.bytes));
}

void BM_ExportX3d100StepsReduced(benchmark::State& state) { export_walk(state, x3d::Format::x3d, true); }
void BM_ExportX3d100StepsFull(benchmark::State& state) { export_walk(state, x3d::Format::x3d, false); }
void BM_ExportVrml100StepsReduced(benchmark::State& state) { export_walk(state, x3d::Format::vrml, true); }
BENCHMARK(BM_ExportX3d100StepsReduced)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ExportX3d100StepsFull)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ExportVrml100StepsReduced)->Unit(benchmark::kMillisecond);

}  // namespace
#endif
