// stride: walk a world, plan it, plot it, generate staircase worlds. Parses the command line and dispatches
// to the subcommand (one file each); turns usage errors into exit code 2.

#include <iostream>

#include "commands.hpp"

#ifndef STRIDE_VERSION
#define STRIDE_VERSION "unknown"
#endif

int main(int argc, char** argv) {
  using namespace stride::cli;
  CLI::App app{
      "stride plans and synthesises humanoid walking over terrain (stairs, platforms, obstacles, gaps) and "
      "writes it as X3D / VRML97 / HTML scenes, footstep tables and sagittal plots.",
      "stride"};
  app.set_version_flag("--version", std::string("stride ") + STRIDE_VERSION);
  app.require_subcommand(1);
  app.footer(
      "World files: worlds/*.xml, schema worlds/world.xsd (units m, s, degrees).\n"
      "Exit codes: 0 done; 2 bad usage or bad world; 3 no feasible plan (names the x where the walk is "
      "blocked);\n"
      "1 anything else (I/O). A failed command never leaves a partial output file.\n"
      "Run 'stride COMMAND --help' for a command's options.");

  int exit_code = exit_ok;
  setup_walk(app, exit_code);
  setup_plan(app, exit_code);
  setup_stairs(app, exit_code);
  setup_plot(app, exit_code);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return exit_usage;
  } catch (const std::exception& e) {
    std::cerr << "stride: " << e.what() << '\n';
    return exit_failure;
  }
  return exit_code;
}
