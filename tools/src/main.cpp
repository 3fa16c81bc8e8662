// stride: walk a world, plan it, plot it, generate staircase worlds. Parses the command line and dispatches
// to the subcommand (one file each); turns usage errors into exit code 2.

#include <iostream>
#include <string>

#include "commands.hpp"

#ifndef STRIDE_VERSION
#define STRIDE_VERSION "unknown"
#endif

namespace {

// "walk, plan, stairs, plot": the subcommands, in the order --help lists them.
std::string subcommand_list(CLI::App& app) {
  std::string list;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    list += (list.empty() ? "" : ", ") + sub->get_name();
  }
  return list;
}

// The first argument that is not an option names the subcommand (stride's own options are all flags);
// empty when there is none.
std::string first_word(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (!arg.empty() && arg[0] != '-') return arg;
  }
  return {};
}

}  // namespace

int main(int argc, char** argv) {
  using namespace stride::cli;
  CLI::App app{
      "stride plans and synthesises humanoid walking over terrain (stairs, platforms, obstacles, gaps) and "
      "writes it as X3D / VRML97 / HTML scenes, footstep tables and sagittal plots.",
      "stride"};
  app.set_version_flag("--version", std::string("stride ") + STRIDE_VERSION);
  app.require_subcommand(1);
  app.footer(std::string("Examples:\n"
                         "  stride walk worlds/default.xml -o default.x3d    the walk as an X3D scene\n"
                         "  stride plan worlds/trap.xml --lookahead 3        its footsteps as a table\n"
                         "  stride plot worlds/stairs-up.xml -o stairs.svg   its sagittal view as SVG\n"
                         "  stride stairs --up-down -o my-stairs.xml         a staircase world to walk\n"
                         "World files: worlds/*.xml, schema worlds/world.xsd (units m, s, degrees).\n"
                         "Run 'stride COMMAND --help' for a command's options and defaults.\n") +
             exit_codes_help);
  int exit_code = exit_ok;
  setup_walk(app, exit_code);
  setup_plan(app, exit_code);
  setup_stairs(app, exit_code);
  setup_plot(app, exit_code);

  // CLI11 says only "A subcommand is required" for a word it does not know: name it and the valid ones.
  const std::string word = first_word(argc, argv);
  bool known = false;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    known = known || sub->check_name(word);
  }
  if (!word.empty() && !known) {
    std::cerr << "stride: unknown subcommand '" << word << "'\nThe subcommands are " << subcommand_list(app)
              << "; run 'stride --help' for what each does.\n";
    return exit_usage;
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    const auto parsed = app.get_subcommands();
    if (parsed.empty()) {
      std::cerr << "stride: " << e.what() << "\nThe subcommands are " << subcommand_list(app)
                << "; run 'stride --help' for what each does.\n";
    } else {
      const std::string name = parsed.front()->get_name();
      std::cerr << "stride " << name << ": " << e.what() << "\nRun 'stride " << name
                << " --help' for its options.\n";
    }
    return exit_usage;
  } catch (const std::exception& e) {
    std::cerr << "stride: " << e.what() << '\n';
    return exit_failure;
  }
  return exit_code;
}
