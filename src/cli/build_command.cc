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
#include "emit/emitter_registry.h"
#include "profile/build_profile.h"
#include "profile/profile_search.h"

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

/// The folder of the kse CMake package generated projects use (kseConfig.cmake): the installed
/// <prefix>/lib/cmake/kse when kse runs installed, else the build tree kse was built in.
std::string KsePackageDir() {
  const std::string prefix = InstalledPrefix();
  if (!prefix.empty()) return prefix + "/lib/cmake/kse";
  return KSE_BINARY_DIR;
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

/// For --no-user-files: false, with the reason on stderr, when `out` holds user-owned files.
bool RefuseUserFiles(const OutputContext& out, const std::string& out_dir) {
  std::vector<std::string> owned;
  for (const auto& [path, text] : out.files()) {
    if (out.IsUserOwned(path)) owned.push_back(path);
  }
  if (owned.empty()) return true;
  std::fprintf(stderr,
               "kse build: error: these activities have no implementation, and their skeletons would be files of "
               "yours in %s, which --no-user-files forbids (a build tree is deleted with `rm -rf build`):\n",
               out_dir.c_str());
  std::error_code ec;
  for (const std::string& path : owned) {
    const bool exists = fs::exists(fs::symlink_status(fs::path(out_dir) / path, ec));
    std::fprintf(stderr, "  %s%s\n", path.c_str(), exists ? " (exists: copy your code out of it first)" : "");
  }
  std::fprintf(stderr,
               "  bind each in the model's .kse.yaml (`activities: NAME: {call: \"ns::Function\"}`) and define it in a "
               ".cc beside the model (every *.cc there is compiled in), or write OUT outside the build tree\n");
  return false;
}

}  // namespace

/// parse -> Gaia -> bind NAME.kse.yaml -> type checks against the profile (RunPipeline), then the
/// profile the C++ is generated for (the one the checks loaded, not read again).
std::optional<Statechart> BuildModel(const std::string& model, const std::string& framework_option,
                                     const std::vector<std::string>& profile_dirs, Profile* profile_out,
                                     ModelFiles* files_out, SourceFiles& sources, DiagnosticSink& sink) {
  PipelineResult result = RunPipeline(model, sources, sink, framework_option, profile_dirs);
  if (sink.has_errors() || !result.chart || !result.files) return std::nullopt;
  std::optional<Profile> profile = LoadBuildProfile(*result.chart, framework_option, std::move(result.profile),
                                                    DefaultProfileSearchPath(profile_dirs), sources, sink);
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
    bool no_user_files = false;
  };
  auto options = std::make_shared<Options>();
  command.add_option("MODEL", options->model, "a .live file, or a folder holding one")->required();
  command.add_option("--framework,-f", options->framework,
                     "the framework profile (default: the model's `framework:`, else console)");
  command.add_option("-o,--output", options->out, "the output folder (default: out/MODEL_FRAMEWORK)");
  command.add_option("--profile-path", options->profile_dirs, "a folder holding NAME/profile.yaml (repeatable)");
  command.add_flag("--werror", options->werror, "treat warnings as errors");
  command.add_flag("--no-user-files", options->no_user_files,
                   "fail, writing nothing, when the model needs files of the user's in OUT (activity skeletons); "
                   "kse_add_behavior() passes it for an OUT in the build tree");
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
    if (options->no_user_files && !RefuseUserFiles(out, out_dir)) return 1;
    WriteReport report;
    WriteOptions write_options;
    write_options.on_wait = [](const std::string& lock) {
      std::fprintf(stderr, "kse build: waiting for another kse build of the same folder (it holds %s)\n", lock.c_str());
    };
    std::string error;
    const bool written =
        WriteOutputFolder(out, out_dir, {{"kse_location.cmake", LocationFile(chart->name, framework_dir, model_dir)}},
                          &report, &error, write_options);
    for (const std::string& note : report.notes) std::fprintf(stderr, "kse build: %s\n", note.c_str());
    if (!written) {
      std::fprintf(stderr, "kse build: %s; %s keeps every file it had\n", error.c_str(), out_dir.c_str());
      return 1;
    }
    std::printf("kse build: %s for %s -> %s (%d files written, %d of them unchanged and kept%s)\n", chart->name.c_str(),
                profile.name.c_str(), out_dir.c_str(), report.written, report.unchanged,
                report.in_place ? "; updated in place" : "");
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
