// `kse check MODEL...`: parse and build every model, print all diagnostics and a summary.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "cli/commands.h"
#include "cli/pipeline.h"
#include "model/statechart_printer.h"
#include "model/suggest.h"
#include "transform/pass_registry.h"

namespace kse {

namespace {

void WriteOut(const std::string& text) { std::fwrite(text.data(), 1, text.size(), stdout); }

/// "unknown pass 'gia' for --dump-after; did you mean 'gaia'? (passes: parse, gaia, ...)"
std::string UnknownPassMessage(const std::string& name) {
  std::vector<std::string> names;
  for (const PassInfo& pass : kPasses) names.emplace_back(pass.name);
  return "kse check: unknown pass '" + name + "' for --dump-after" + DidYouMean(name, names) +
         " (passes: " + PassNameList() + ")\n";
}

}  // namespace

CommandRunner SetupCheckCommand(CLI::App& command) {
  struct Options {
    std::vector<std::string> models;
    bool werror = false;
    bool dump = false;
    std::string dump_after;
  };
  auto options = std::make_shared<Options>();
  command.add_option("MODEL", options->models, "a .live file, or a folder holding one")->required();
  command.add_flag("--werror", options->werror, "treat warnings as errors");
  command.add_flag("--dump", options->dump, "print each statechart's canonical text dump (as pass tests use) to stdout");
  command.add_option("--dump-after", options->dump_after,
                     "print each statechart's canonical text dump to stdout after pass PASS (one of: " +
                         PassNameList() + "); nothing when the pipeline stops before PASS or before there is a "
                         "statechart");
  return [options]() {
    if (!options->dump_after.empty() && FindPass(options->dump_after) == nullptr) {
      const std::string message = UnknownPassMessage(options->dump_after);
      std::fwrite(message.data(), 1, message.size(), stderr);
      return 2;
    }
    DiagnosticSink sink;
    SourceFiles sources;
    PipelineOptions pipeline;
    if (!options->dump_after.empty()) {
      pipeline.passes.after_pass = [options](std::string_view pass, const PipelineState& state) {
        if (pass == options->dump_after && state.chart) WriteOut(PrintStatechart(*state.chart));
      };
    }
    for (const std::string& model : options->models) {
      const PipelineResult result = RunPipeline(model, sources, sink, pipeline);
      if (options->dump && result.chart) WriteOut(PrintStatechart(*result.chart));
    }
    if (options->werror) sink.PromoteWarnings();
    PrintDiagnostics(sink, sources, true);
    return sink.has_errors() ? 1 : 0;
  };
}

}  // namespace kse
