// `kse build [--framework NAME] [-o OUT] MODEL`: check the model, generate C++ in memory, write OUT atomically.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <system_error>
#include <vector>

#include "cli/commands.h"
#include "cli/output_writer.h"
#include "cli/pipeline.h"
#include "cli/profile_search.h"
#include "emit/emitter_registry.h"

namespace kse {
namespace fs = std::filesystem;

namespace {

/// A CMake string literal for an absolute path (kse_location.cmake only).
std::string CMakeString(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\' || c == '$') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string LocationFile(const std::string& model, const std::string& framework_dir, const std::string& model_dir) {
  std::string text =
      "# Written by `kse build` for this machine: where kse, the framework and the model are. Not\n"
      "# deterministic (absolute paths), so golden tests skip it; delete it and pass -Dkse_DIR=... instead.\n";
  text += "set(kse_DIR " + CMakeString(KsePackageDir()) + " CACHE PATH \"the kse CMake package\")\n";
  if (!framework_dir.empty()) {
    text += "set(KSE_" + model + "_FRAMEWORK_DIR " + CMakeString(framework_dir) +
            " CACHE PATH \"the framework profile's folder\")\n";
  }
  text += "set(KSE_" + model + "_MODEL_DIR " + CMakeString(model_dir) +
          " CACHE PATH \"the model folder; its *.cc files are compiled in\")\n";
  return text;
}

}  // namespace

/// parse -> Gaia -> bind NAME.kse.yaml -> type checks against the profile (RunPipeline), then the
/// profile the C++ is generated for (the same name, also looked up on --profile-path).
std::optional<Statechart> BuildModel(const std::string& model, const std::string& framework_option,
                                     const std::vector<std::string>& profile_dirs, Profile* profile_out,
                                     ModelFiles* files_out, SourceFiles& sources, DiagnosticSink& sink) {
  PipelineResult result = RunPipeline(model, sources, sink, framework_option, profile_dirs);
  if (sink.has_errors() || !result.chart || !result.files) return std::nullopt;
  std::optional<Profile> profile = LoadBuildProfile(*result.chart, framework_option, profile_dirs, sources, sink);
  if (!profile) return std::nullopt;
  *profile_out = std::move(*profile);
  *files_out = *result.files;
  return std::move(result.chart);
}

CommandRunner SetupBuildCommand(CLI::App& command) {
  struct Options {
    std::string model;
    std::string framework;
    std::string out;
    std::vector<std::string> profile_dirs;
    bool werror = false;
  };
  auto options = std::make_shared<Options>();
  command.add_option("MODEL", options->model, "a .live file, or a folder holding one")->required();
  command.add_option("--framework,-f", options->framework,
                     "the framework profile (default: the model's `framework:`, else console)");
  command.add_option("-o,--output", options->out, "the output folder (default: out/MODEL_FRAMEWORK)");
  command.add_option("--profile-path", options->profile_dirs, "a folder holding NAME/profile.yaml (repeatable)");
  command.add_flag("--werror", options->werror, "treat warnings as errors");
  return [options]() {
    DiagnosticSink sink;
    SourceFiles sources;
    Profile profile;
    ModelFiles files;
    std::optional<Statechart> chart =
        BuildModel(options->model, options->framework, options->profile_dirs, &profile, &files, sources, sink);
    if (options->werror) sink.PromoteWarnings();
    if (!chart || sink.has_errors()) {
      PrintDiagnostics(sink, sources, true);
      return 1;
    }
    OutputContext out;
    const EmitterInfo* cpp = FindEmitter("cpp");
    if (cpp == nullptr || !cpp->factory()->Generate(*chart, profile, out, sink) || sink.has_errors()) {
      PrintDiagnostics(sink, sources, true);
      return 1;
    }
    if (!sink.diagnostics().empty()) PrintDiagnostics(sink, sources, true);
    const std::string out_dir = options->out.empty() ? "out/" + chart->name + "_" + profile.name : options->out;
    std::error_code ec;
    const std::string framework_dir = profile.dir.empty() ? "" : fs::absolute(profile.dir, ec).lexically_normal().string();
    const std::string model_dir =
        fs::absolute(files.folder.empty() ? "." : files.folder, ec).lexically_normal().string();
    WriteReport report;
    std::string error;
    if (!WriteOutputFolder(out, out_dir, {{"kse_location.cmake", LocationFile(chart->name, framework_dir, model_dir)}},
                           &report, &error)) {
      std::fprintf(stderr, "kse build: %s; %s was left as it was\n", error.c_str(), out_dir.c_str());
      return 1;
    }
    std::printf("kse build: %s for %s -> %s (%d files written, %d of them unchanged and kept)\n", chart->name.c_str(),
                profile.name.c_str(), out_dir.c_str(), report.written, report.unchanged);
    for (const std::string& s : report.created_user_files) std::printf("  created skeleton %s\n", s.c_str());
    if (!report.skeletons.empty()) {
      std::printf("  activities that still do nothing (edit these files):");
      for (const std::string& s : report.skeletons) std::printf(" %s", s.c_str());
      std::printf("\n");
    }
    return 0;
  };
}

}  // namespace kse
