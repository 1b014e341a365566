// `kse check MODEL...`: parse and build every model, print all diagnostics and a summary.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/pipeline.h"
#include "model/statechart_printer.h"

namespace kse {

CommandRunner SetupCheckCommand(CLI::App& command) {
  struct Options {
    std::vector<std::string> models;
    bool werror = false;
    bool dump = false;
  };
  auto options = std::make_shared<Options>();
  command.add_option("MODEL", options->models, "a .live file, or a folder holding one")->required();
  command.add_flag("--werror", options->werror, "treat warnings as errors");
  command.add_flag("--dump", options->dump, "print each statechart's canonical text dump (as pass tests use) to stdout");
  return [options]() {
    DiagnosticSink sink;
    SourceFiles sources;
    for (const std::string& model : options->models) {
      const PipelineResult result = RunPipeline(model, sources, sink);
      if (options->dump && result.chart) {
        const std::string dump = PrintStatechart(*result.chart);
        std::fwrite(dump.data(), 1, dump.size(), stdout);
      }
    }
    if (options->werror) sink.PromoteWarnings();
    PrintDiagnostics(sink, sources, true);
    return sink.has_errors() ? 1 : 0;
  };
}

}  // namespace kse
