// The consumer of the installed package: reads a world file, walks it and writes its scene to memory.
// Usage: consumer WORLD.xml. Prints "STEPS steps, BYTES bytes of X3D" and exits 0, or the error and 1.
#include <iostream>
#include <sstream>

#include "stride/stride.hpp"
#include "stride/world/world.hpp"
#include "stride/x3d/export.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: consumer WORLD.xml\n";
    return 1;
  }
  auto loaded = stride::read_world_file(argv[1]);
  if (!loaded) {
    std::cerr << loaded.error().message << '\n';
    return 1;
  }
  const stride::World& world = loaded->world();
  auto motion =
      stride::walk_route(loaded->terrain(), world.body, world.planner, world.route, world.inputs, world.walk);
  if (!motion) {
    std::cerr << motion.error().message << '\n';
    return 1;
  }
  std::ostringstream scene;
  if (auto status = stride::x3d::write_scene(scene, loaded->terrain(), *motion, stride::x3d::Format::x3d, {});
      !status) {
    std::cerr << status.error().message << '\n';
    return 1;
  }
  std::cout << motion->footsteps.size() << " footsteps, " << scene.str().size() << " bytes of X3D\n";
  return motion->footsteps.size() > 3 && scene.str().size() > 1000 ? 0 : 1;
}
