// Fuzz target: the world reader (read_world_string) on any bytes. Beyond "no crash, no leak, no UB, no hang"
// it checks what the reader promises (x3d/world/include/stride/world/world.hpp):
//   - a failure is invalid_argument with a message that starts "fuzz.xml" (FILE:LINE: ...);
//   - a success comes with its terrain (LoadedWorld), the route inside it going forward, inputs in time order, and
//     write_world() gives a document that reads back to a world that writes the same text again;
//   - a world with a path comes with its PathTerrain (and one without, without), the route on the path (arc
//     lengths from 0 to its length), and the terrain's height at each path point the profile's there (over a
//     height field within the profile's bound on arcs, field_profile);
//   - a world with a height field has a PathTerrain over it, and one without has none.
// Any broken promise aborts (a crash for libFuzzer).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <string>

#include "stride/world/world.hpp"

namespace {

[[noreturn]] void broken(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz_world_reader: %s\n%s\n", what, detail.substr(0, 4000).c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > (1u << 20)) return 0;  // the reader's own limit (16 MiB) is tested elsewhere; keep runs fast
  const std::string text(reinterpret_cast<const char*>(data), size);
  auto loaded = stride::read_world_string(text, "fuzz.xml");
  if (!loaded) {
    const stride::Error& e = loaded.error();
    if (e.kind != stride::ErrorKind::invalid_argument) broken("failure of the wrong kind", e.message);
    if (e.message.empty()) broken("failure without a message", text);
    // The message starts with the file's name. (Not every line does: a few of libxml2's own messages run
    // over two lines, e.g. "Input is not proper UTF-8, indicate encoding !\nBytes: 0xC3 0x28 ...".)
    if (e.message.compare(0, 8, "fuzz.xml") != 0) broken("message without the file", e.message);
    return 0;
  }
  const stride::World* world = &loaded->world();
  const stride::Terrain& terrain = loaded->terrain();
  if (!(world->route.from < world->route.to)) broken("accepted route that does not go forward", text);
  if (world->route.from < terrain.start_x() || world->route.to > terrain.end_x())
    broken("accepted route outside the terrain", text);
  if (world->path.has_value() != loaded->path_terrain().has_value())
    broken("a path without its PathTerrain, or the other way round", text);
  const auto& over = loaded->path_terrain();
  if (world->height_field.has_value() != (over && over->field() != nullptr))
    broken("a height field without its PathTerrain over it, or the other way round", text);
  if (const auto& laid = loaded->path_terrain()) {
    const double length = laid->path().length();
    // On an arc the profile of a field is cut into chords (path_terrain.hpp); on a straight piece exact.
    const double tolerance =
        laid->field() ? std::tan(laid->field()->steepest_slope()) * stride::field_arc_sagitta + 1e-9 : 1e-9;
    if (world->route.from < 0 || world->route.to > length) broken("accepted route off the path", text);
    for (double s : {0.0, 0.5 * length, length}) {
      const auto height = laid->height_at(laid->path().at(s).position);
      // Inside a corner another arc length can be nearer, but only on a level landing: the same height. On a
      // riser the projection may fall a rounding either side of it: either height is right.
      const double near[] = {terrain.height_at(s - 1e-6), terrain.height_at(s), terrain.height_at(s + 1e-6)};
      const bool matches = height && std::any_of(std::begin(near), std::end(near), [&](double h) {
                             return std::abs(*height - h) <= tolerance;
                           });
      if (!matches) broken("the laid terrain's height on the path is not the profile's", text);
    }
  }
  for (std::size_t i = 1; i < world->inputs.size(); ++i) {
    if (world->inputs[i].at < world->inputs[i - 1].at) broken("accepted inputs out of time order", text);
  }
  const std::string written = stride::write_world(*world);
  auto again = stride::read_world_string(written, "fuzz.xml");
  if (!again) broken("write_world wrote a world the reader refuses", again.error().message + "\n" + written);
  if (stride::write_world(again->world()) != written) broken("write_world does not round-trip", written);
  return 0;
}
