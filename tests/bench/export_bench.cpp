// Exporter benchmarks: a 100-step walk on flat ground (66 m, footholds 0.65 m apart) at 30 and 60 frames a
// second (the argument) written as X3D 3.3 with and without key reduction, and as VRML97. Counters: bytes written, frames, keys kept in all, and keys kept
// per interpolator (one counter per joint, named after its interpolator).
#ifdef STRIDE_HAVE_X3D
#include <benchmark/benchmark.h>

#include <filesystem>
#include <sstream>
#include <string>

#include "stride/planner.hpp"
#include "stride/stride.hpp"
#include "stride/world/world.hpp"
#include "stride/x3d/export.hpp"

namespace {
using namespace stride;

// A stream that only counts what it is given (as a file would take it, with no growing buffer of the
// benchmark's own): the benchmarks time the export, not an std::ostringstream.
class CountingBuffer : public std::streambuf {
 public:
  std::size_t count = 0;

 protected:
  std::streamsize xsputn(const char*, std::streamsize n) override {
    count += static_cast<std::size_t>(n);
    return n;
  }
  int_type overflow(int_type c) override {
    if (c != traits_type::eof()) ++count;
    return traits_type::not_eof(c);
  }
};

struct LongWalk {
  Terrain terrain;
  Motion motion;
};

LongWalk hundred_steps_at(double fps) {
  Terrain terrain = Terrain::from_features(std::vector{TerrainFeature::flat(67)}).value();
  std::vector<double> holds;
  for (int i = 0; i <= 100; ++i) holds.push_back(0.5 + 0.65 * i);
  WalkOptions options;
  options.fps = fps;
  Motion motion = walk(terrain, Body{}, holds, options).value();
  return LongWalk{std::move(terrain), std::move(motion)};
}

// The walk at 30 or 60 frames a second (made once each).
const LongWalk& hundred_steps(int fps) {
  static const LongWalk at_30 = hundred_steps_at(30), at_60 = hundred_steps_at(60);
  return fps == 60 ? at_60 : at_30;
}

// The benchmark's argument is the frame rate.
void export_walk(benchmark::State& state, x3d::Format format, bool reduce) {
  const LongWalk& w = hundred_steps(static_cast<int>(state.range(0)));
  x3d::ExportOptions options;
  options.reduce_keys = reduce;
  x3d::ExportStats stats;
  for (auto _ : state) {
    CountingBuffer counted;
    std::ostream out(&counted);
    auto status = x3d::write_scene(out, w.terrain, w.motion, format, options, &stats);
    if (!status) {
      state.SkipWithError(status.error().message.c_str());
      return;
    }
    benchmark::DoNotOptimize(counted.count);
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
BENCHMARK(BM_ExportX3d100StepsReduced)->Arg(30)->Arg(60)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ExportX3d100StepsFull)->Arg(30)->Arg(60)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ExportVrml100StepsReduced)->Arg(30)->Arg(60)->Unit(benchmark::kMillisecond);

// The figure's cost, side by side in one process: the 30 fps walk as reduced X3D with the skin, the rigid
// segments and the skeleton (the argument is x3d::Figure's value). The skin is written once whatever the
// walk's length, so it adds a constant, not a cost per frame.
void BM_ExportX3dFigure(benchmark::State& state) {
  const LongWalk& w = hundred_steps(30);
  x3d::ExportOptions options;
  options.figure = static_cast<x3d::Figure>(state.range(0));
  x3d::ExportStats stats;
  for (auto _ : state) {
    CountingBuffer counted;
    std::ostream out(&counted);
    auto status = x3d::write_scene(out, w.terrain, w.motion, x3d::Format::x3d, options, &stats);
    if (!status) {
      state.SkipWithError(status.error().message.c_str());
      return;
    }
    benchmark::DoNotOptimize(counted.count);
  }
  state.SetLabel(x3d::to_string(options.figure));
  state.counters["bytes"] = static_cast<double>(stats.bytes);
}
BENCHMARK(BM_ExportX3dFigure)->DenseRange(1, 3)->Unit(benchmark::kMillisecond);

// The whole job, world file to X3D scene file, as `stride walk COURSE.xml -o COURSE.x3d` does it: read and
// check the world, plan and synthesise the walk, build, reduce and write the scene (atomically, with its
// fsync). The course is `stride stairs --up-down --flights 10` at its defaults: 20 flights of six 15 cm /
// 30 cm steps with 1.2 m landings (the argument is the frame rate). Counter `x_real_time`: seconds of walking
// per second of wall time.
void BM_WholeJob20Flights(benchmark::State& state) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "stride_bench_whole_job";
  std::filesystem::create_directories(dir);
  const std::string world_file = (dir / "course.xml").string(), scene_file = (dir / "course.x3d").string();
  {
    World world;
    world.name = "twenty-flights";
    world.walk.fps = static_cast<double>(state.range(0));
    world.features.push_back(TerrainFeature::flat(1.5));
    for (const double rise : {0.15, -0.15}) {
      for (int f = 0; f < 10; ++f) {
        if (f > 0 || rise < 0) world.features.push_back(TerrainFeature::flat(1.2));
        world.features.push_back(TerrainFeature::stairs(6, rise, 0.30));
      }
    }
    world.features.push_back(TerrainFeature::flat(1.5));
    world.route.from = 0.3;
    world.route.to = std::round((Terrain::from_features(world.features)->end_x() - 0.5) * 1000) / 1000;
    if (auto status = write_world_file(world_file, world); !status) {
      state.SkipWithError(status.error().message.c_str());
      return;
    }
  }
  double walked_s = 0;
  std::size_t steps = 0;
  for (auto _ : state) {
    auto loaded = read_world_file(world_file);
    if (!loaded) {
      state.SkipWithError(loaded.error().message.c_str());
      return;
    }
    const World& w = loaded->world();
    auto motion = walk_route(loaded->terrain(), w.body, w.planner, w.route, w.inputs, w.walk);
    if (!motion) {
      state.SkipWithError(motion.error().message.c_str());
      return;
    }
    x3d::ExportOptions options;
    options.terrain_width_m = w.width;
    if (auto status =
            x3d::write_scene_file(scene_file, loaded->terrain(), *motion, x3d::Format::x3d, options);
        !status) {
      state.SkipWithError(status.error().message.c_str());
      return;
    }
    walked_s = motion->duration;
    steps = motion->footsteps.size();
  }
  state.counters["walk_s"] = walked_s;
  state.counters["steps"] = static_cast<double>(steps);
  state.counters["x_real_time"] = benchmark::Counter(walked_s, benchmark::Counter::kIsIterationInvariantRate);
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_WholeJob20Flights)->Arg(30)->Arg(60)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
#endif
