// `kse check MODEL...`: parse and build every model, print all diagnostics and a summary.
#include <CLI/CLI.hpp>

#include <memory>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/pipeline.h"

namespace kse {

CommandRunner SetupCheckCommand(CLI::App& command) {
  struct Options {
    std::vector<std::string> models;
    bool werror = false;
  };
  auto options = std::make_shared<Options>();
  command.add_option("MODEL", options->models, "a .live file, or a folder holding one")->required();
  command.add_flag("--werror", options->werror, "treat warnings as errors");
  return [options]() {
    DiagnosticSink sink;
    SourceFiles sources;
    for (const std::string& model : options->models) RunPipeline(model, sources, sink);
    if (options->werror) sink.PromoteWarnings();
    PrintDiagnostics(sink, sources, true);
    return sink.has_errors() ? 1 : 0;
  };
}

}  // namespace kse
