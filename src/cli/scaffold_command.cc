// `kse scaffold MODEL` prints a .kse.yaml skeleton (`-o FILE` writes a new file, never over one);
// `kse scaffold --update FILE|MODEL` completes one.
#include <CLI/CLI.hpp>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <system_error>
#include <vector>

#include "cli/atomic_file.h"
#include "cli/commands.h"
#include "cli/file_text.h"
#include "cli/pipeline.h"
#include "cli/pipeline_inputs.h"
#include "cli/scaffold.h"
#include "parse/annotations_loader.h"
#include "transform/bind_annotations.h"

namespace kse {
namespace {

namespace fs = std::filesystem;

/// Completes (or creates) the annotations file; `summary` receives the line printed last.
int Update(const std::string& argument, const std::string& schema, const PipelineResult& result, SourceFiles& sources,
           DiagnosticSink& sink, std::string& summary) {
  const ModelFiles& files = *result.files;
  const std::string path = EndsWith(argument, ".kse.yaml") ? argument : files.annotations_path;
  std::string text;
  DiagnosticSink load_sink;
  std::optional<Annotations> annotations = ReadAnnotations(path, path, sources, load_sink, &text);
  std::error_code ec;
  if (!annotations && !fs::exists(path, ec)) {
    std::string error;
    if (!WriteFileAtomically(path, ScaffoldText(*result.chart, fs::path(files.live_path).filename().string(), schema),
                         error)) {
      sink.Error(SourceRange{path, {}, {}}, error);
      return 1;
    }
    summary = "kse scaffold: wrote " + path + "\n";
    return 0;
  }
  if (!annotations) {
    for (const Diagnostic& d : load_sink.diagnostics()) sink.Report(d);
    return 1;
  }
  const TransitionKeyIndex keys(*result.chart);
  // Stale and ambiguous keys are reported, never removed.
  for (const TransitionAnnotation& a : annotations->transitions) {
    const size_t found = keys.Match(a.source_ref, a.target_ref, a.index).size();
    if (found == 0) {
      sink.Warning(a.key_range, "stale key '" + a.key + "' matches no transition; kept (delete it when it is no longer needed)");
    } else if (found > 1) {
      sink.Warning(a.key_range, "key '" + a.key + "' matches " + std::to_string(found) +
                                    " transitions; kept (`kse check` lists them)");
    }
  }
  const ScaffoldUpdate update = UpdateScaffold(*result.chart, *annotations, text);
  if (!update.error.empty()) {
    sink.Error(SourceRange{path, {}, {}}, update.error);
    return 1;
  }
  if (update.text != text) {
    std::string error;
    if (!WriteFileAtomically(path, update.text, error)) {
      sink.Error(SourceRange{path, {}, {}}, error);
      return 1;
    }
  }
  summary = "kse scaffold: added " + std::to_string(update.added_transitions) + " transition" +
            (update.added_transitions == 1 ? "" : "s") + " and " + std::to_string(update.added_activities) +
            " activit" + (update.added_activities == 1 ? "y" : "ies") + " to " + path + "\n";
  return 0;
}

/// True when stdout is the file at `path`: `kse scaffold M > M/M.kse.yaml`, which the shell emptied
/// before kse started.
bool StdoutIs(const std::string& path) {
  struct stat out {};
  struct stat file {};
  return fstat(STDOUT_FILENO, &out) == 0 && S_ISREG(out.st_mode) && stat(path.c_str(), &file) == 0 &&
         out.st_dev == file.st_dev && out.st_ino == file.st_ino;
}

}  // namespace

CommandRunner SetupScaffoldCommand(CLI::App& command) {
  struct Options {
    std::string model;
    bool update = false;
    std::string schema;
    bool no_schema = false;
    std::string output;
  };
  auto options = std::make_shared<Options>();
  command.add_option("MODEL", options->model,
                     "a .live file or a folder holding one; with --update also the NAME.kse.yaml to complete")
      ->required();
  CLI::Option* output = command.add_option(
      "-o,--output", options->output,
      "write the skeleton to this new file (atomically); an existing file is never overwritten: "
      "--update completes it");
  CLI::Option* update = command.add_flag("--update", options->update,
                   "add the missing transitions and activities to the model's .kse.yaml (created if missing), "
                   "keeping everything already written; report stale keys");
  output->excludes(update);
  command.add_option("--schema", options->schema,
                     "what the first line `# yaml-language-server: $schema=...` points to (a path or URL; "
                     "default: this kse's schemas/kse.schema.json relative to the model's folder)");
  command.add_flag("--no-schema", options->no_schema, "leave out the `# yaml-language-server` line");
  return [options]() {
    std::string model = options->model;
    if (EndsWith(model, ".kse.yaml")) model = model.substr(0, model.size() - 9) + ".live";
    DiagnosticSink sink;
    SourceFiles sources;
    PipelineResult result = RunPipeline(model, sources, sink);
    // Only the formulas matter here: diagnostics about the annotations are the user's work in progress.
    DiagnosticSink model_sink;
    for (const Diagnostic& d : sink.diagnostics()) {
      if (result.files && d.range.file == result.files->annotations_display) continue;
      if (d.severity == Severity::kError) model_sink.Report(d);
    }
    if (model_sink.has_errors() || !result.chart) {
      PrintDiagnostics(model_sink, sources, true);
      return 1;
    }
    const std::string schema = options->no_schema        ? ""
                               : !options->schema.empty() ? options->schema
                                                          : DefaultSchemaReference(result.files->folder);
    if (!options->update) {
      const std::string text =
          ScaffoldText(*result.chart, fs::path(result.files->live_path).filename().string(), schema);
      if (!options->output.empty()) {
        bool exists = false;
        std::string error;
        if (!WriteNewFileAtomically(options->output, text, &exists, error)) {
          if (exists) {
            std::fprintf(stderr,
                         "%s: error: the file exists and `kse scaffold -o` never overwrites a file; "
                         "`kse scaffold --update %s` adds what is missing and keeps what is there\n",
                         options->output.c_str(), options->output.c_str());
          } else {
            std::fprintf(stderr, "%s: error: %s\n", options->output.c_str(), error.c_str());
          }
          return 1;
        }
        std::fprintf(stderr, "kse scaffold: wrote %s\n", options->output.c_str());
        return 0;
      }
      if (StdoutIs(result.files->annotations_path)) {
        std::fprintf(stderr,
                     "%s: warning: the output goes to the model's annotations file, which the shell emptied before "
                     "kse started; `kse scaffold -o FILE` refuses to overwrite a file, `kse scaffold --update` "
                     "completes one\n",
                     result.files->annotations_path.c_str());
      }
      std::fwrite(text.data(), 1, text.size(), stdout);
      return 0;
    }
    DiagnosticSink update_sink;
    std::string summary;
    const int status = Update(options->model, schema, result, sources, update_sink, summary);
    if (!update_sink.diagnostics().empty()) PrintDiagnostics(update_sink, sources, false);
    std::cerr << summary;
    return status;
  };
}

}  // namespace kse
