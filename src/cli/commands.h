// The kse subcommands: each file adds its options to a CLI11 subcommand and returns what runs it.
#pragma once

#include <functional>

namespace CLI {
class App;
}

namespace kse {

/// Runs a parsed subcommand; returns the exit status (0 ok, 1 model errors, 2 usage).
using CommandRunner = std::function<int()>;

/// One row of main.cc's command table.
struct CommandSpec {
  const char* name;
  const char* summary;
  CommandRunner (*setup)(CLI::App& command);  // adds options to `command`, returns its runner
};

CommandRunner SetupCheckCommand(CLI::App& command);  // check_command.cc
CommandRunner SetupGraphCommand(CLI::App& command);  // graph_command.cc
CommandRunner SetupScaffoldCommand(CLI::App& command);  // scaffold_command.cc
CommandRunner SetupBuildCommand(CLI::App& command);       // build_command.cc
CommandRunner SetupFrameworksCommand(CLI::App& command);  // frameworks_command.cc
CommandRunner SetupDiffCommand(CLI::App& command);        // diff_command.cc
CommandRunner SetupDocCommand(CLI::App& command);         // doc_command.cc
CommandRunner SetupFmtCommand(CLI::App& command);         // fmt_command.cc

}  // namespace kse
