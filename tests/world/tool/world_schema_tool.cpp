// world_schema_tool XSD: prints the schema file XSD with its settings types made anew from the field tables
// (stride::with_generated_settings_schema). tools/embed-world-schema.sh runs it on worlds/world.xsd.
#include <fstream>
#include <iostream>
#include <sstream>

#include "stride/world/world.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: world_schema_tool worlds/world.xsd\n";
    return 2;
  }
  std::ifstream in(argv[1], std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) {
    std::cerr << "world_schema_tool: cannot read " << argv[1] << '\n';
    return 1;
  }
  std::cout << stride::with_generated_settings_schema(text.str());
  return std::cout ? 0 : 1;
}
