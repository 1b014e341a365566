// `kse graph [--format dot|json|mermaid|svg] MODEL`: draw the statechart on stdout.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/graph_svg.h"
#include "cli/pipeline.h"
#include "emit/dot/dot_emitter.h"
#include "emit/emitter_registry.h"
#include "model/profile.h"

namespace kse {

CommandRunner SetupGraphCommand(CLI::App& command) {
  struct Options {
    std::string model;
    std::string format = "dot";
  };
  auto options = std::make_shared<Options>();
  std::vector<std::string> formats;
  std::string help = "output format:";
  for (const EmitterInfo& e : Emitters()) {
    if (!e.graph) continue;
    formats.emplace_back(e.name);
    help += "\n  " + std::string(e.name) + ": " + std::string(e.summary);
  }
  formats.emplace_back("svg");
  help += "\n  svg: the DOT drawing rendered by Graphviz (runs `dot -Tsvg`; Debian package graphviz)";
  command.add_option("MODEL", options->model, "a .live file, or a folder holding one")->required();
  command.add_option("--format,-f", options->format, help)->check(CLI::IsMember(formats))->capture_default_str();
  return [options]() {
    DiagnosticSink sink;
    SourceFiles sources;
    PipelineResult result = RunPipeline(options->model, sources, sink);
    // Warnings are `kse check`'s business; graph speaks only when it cannot draw.
    if (sink.has_errors() || !result.chart) {
      PrintDiagnostics(sink, sources, true);
      return 1;
    }
    OutputContext out;
    const bool svg = options->format == "svg";
    const std::unique_ptr<Emitter> emitter = svg ? NewDotEmitter() : FindEmitter(options->format)->factory();
    if (!emitter->Generate(*result.chart, Profile{}, out, sink)) {
      PrintDiagnostics(sink, sources, true);
      return 1;
    }
    for (const auto& [path, contents] : out.files()) {
      if (svg) return RunGraphvizSvg(contents);
      std::fwrite(contents.data(), 1, contents.size(), stdout);
    }
    return 0;
  };
}

}  // namespace kse
