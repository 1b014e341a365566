// RunPipeline: the shared front half of every command.
#include "cli/pipeline.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <system_error>
#include <utility>
#include <vector>

#include "cli/file_text.h"
#include "cli/pipeline_inputs.h"
#include "parse/file_reader.h"

namespace kse {
namespace fs = std::filesystem;

namespace {

std::string Join(const std::string& folder, const std::string& file) {
  if (folder.empty() || folder == ".") return file;
  return folder + "/" + file;
}

}  // namespace

std::optional<ModelFiles> ResolveModel(const std::string& model, DiagnosticSink& sink) {
  const SourceRange where{model, {}, {}};
  std::error_code ec;
  const fs::file_status status = fs::status(model, ec);
  ModelFiles files;
  if (fs::is_directory(status)) {
    std::string folder = model;
    while (folder.size() > 1 && folder.back() == '/') folder.pop_back();
    std::vector<std::string> lives;
    for (fs::directory_iterator it(model, ec), end; !ec && it != end; it.increment(ec)) {
      const std::string file = it->path().filename().string();
      if (EndsWith(file, ".live") && file.size() > 5 && it->is_regular_file(ec)) lives.push_back(file);
    }
    std::sort(lives.begin(), lives.end());
    if (lives.empty()) {
      sink.Error(where, "expected a .live file in folder '" + folder + "', found none");
      return std::nullopt;
    }
    if (lives.size() > 1) {
      std::string list;
      for (const std::string& l : lives) list += (list.empty() ? "" : ", ") + l;
      sink.Error(where, "expected one .live file in folder '" + folder + "', found " + std::to_string(lives.size()) +
                            " (" + list + "); name the one to use");
      return std::nullopt;
    }
    files.folder = folder;
    files.live_path = Join(folder, lives[0]);
  } else if (fs::is_regular_file(status)) {
    if (!EndsWith(model, ".live")) {
      sink.Error(where, "expected a .live file or a folder holding one, found '" + model + "'");
      return std::nullopt;
    }
    files.live_path = model;
    const std::string parent = fs::path(model).parent_path().string();
    files.folder = parent;
  } else {
    sink.Error(where, "no such file or folder '" + model + "'");
    return std::nullopt;
  }
  const std::string file = fs::path(files.live_path).filename().string();
  files.name = file.substr(0, file.size() - 5);
  files.live_display = files.live_path;
  files.annotations_path = Join(files.folder, files.name + ".kse.yaml");
  files.annotations_display = files.annotations_path;
  return files;
}

PipelineResult RunPipeline(const std::string& model, SourceFiles& sources, DiagnosticSink& sink,
                           const std::string& framework, const std::vector<std::string>& profile_dirs) {
  PipelineOptions options;
  options.framework = framework;
  options.profile_dirs = profile_dirs;
  return RunPipeline(model, sources, sink, options);
}

PipelineResult RunPipeline(const std::string& model, SourceFiles& sources, DiagnosticSink& sink,
                           const PipelineOptions& options) {
  std::optional<ModelFiles> files = ResolveModel(model, sink);
  if (!files) return {};
  std::optional<std::string> text = ReadTextFile(files->live_path, files->live_display, sink);
  if (!text) {
    PipelineResult result;
    result.files = std::move(files);
    return result;
  }
  return RunPipelineOn(*files, *text, sources, sink, options);
}

PipelineResult RunPipelineOn(const ModelFiles& files, const std::string& live_text, SourceFiles& sources,
                             DiagnosticSink& sink, const PipelineOptions& options) {
  sources.Add(files.live_display, live_text);
  PipelineState state;
  state.files = files;
  state.live_text = live_text;
  state.framework = options.framework;
  state.profile_dirs = options.profile_dirs;
  state.sources = &sources;
  static const PassPipeline passes = RegistryPipeline(PipelineInputPasses());
  RunPasses(passes, state, sink, options.passes);
  PipelineResult result;
  result.files = files;
  result.ast = std::move(state.ast);
  result.chart = std::move(state.chart);
  result.profile = std::move(state.profile);
  return result;
}

std::string DiagnosticSummary(const DiagnosticSink& sink) {
  const int errors = sink.error_count();
  const int warnings = sink.warning_count();
  return std::to_string(errors) + (errors == 1 ? " error, " : " errors, ") + std::to_string(warnings) +
         (warnings == 1 ? " warning" : " warnings");
}

void PrintDiagnostics(const DiagnosticSink& sink, const SourceFiles& sources, bool summary) {
  std::string text = RenderDiagnostics(sink, sources);
  if (summary) text += DiagnosticSummary(sink) + "\n";
  std::fwrite(text.data(), 1, text.size(), stderr);
}

}  // namespace kse
