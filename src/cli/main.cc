// kse: the command-line driver. Each subcommand lives in its own file and is listed once here.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include "cli/commands.h"

namespace {

/// Every subcommand, in `kse --help` order. Add a command with one line.
const kse::CommandSpec kCommands[] = {
    {"check", "check models: liveness formulas, statechart structure; exit 1 on errors", kse::SetupCheckCommand},
    {"graph", "draw a model's statechart on stdout (DOT, JSON, Mermaid, or SVG through Graphviz)", kse::SetupGraphCommand},
    {"diff", "semantic diff of two models, or of a model against a git revision; exit 1 when the behavior changed", kse::SetupDiffCommand},
    {"doc", "markdown pages of models: formulas, Mermaid diagram, variables, transitions (--readme: into README.md)", kse::SetupDocCommand},
    {"scaffold", "print a .kse.yaml skeleton of a model (-o FILE: write a new file), or complete one (--update)", kse::SetupScaffoldCommand},
    {"build", "generate C++ for a framework into an output folder with its CMakeLists.txt", kse::SetupBuildCommand},
    {"frameworks", "list the framework profiles kse can find", kse::SetupFrameworksCommand},
    {"fmt", "rewrite .live and .kse.yaml files in their canonical layout (--check: only report)", kse::SetupFmtCommand},
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"kse: statechart-based agent behaviors from liveness formulas to C++"};
  app.set_version_flag("--version", std::string("kse ") + KSE_VERSION);
  app.require_subcommand(1);
  std::vector<std::pair<CLI::App*, kse::CommandRunner>> commands;
  for (const kse::CommandSpec& spec : kCommands) {
    CLI::App* command = app.add_subcommand(spec.name, spec.summary);
    commands.emplace_back(command, spec.setup(*command));
  }
  std::string topic;
  CLI::App* help = app.add_subcommand("help", "show the help of a command (kse help COMMAND)");
  help->add_option("COMMAND", topic, "the command to explain");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  if (help->parsed()) {
    if (topic.empty()) {
      std::cout << app.help();
      return 0;
    }
    for (const auto& [command, run] : commands) {
      if (command->get_name() == topic) {
        std::cout << command->help();
        return 0;
      }
    }
    std::cerr << "kse: unknown command '" << topic << "'; run 'kse --help' for the list\n";
    return 2;
  }
  for (const auto& [command, run] : commands) {
    if (command->parsed()) return run();
  }
  return 2;
}
