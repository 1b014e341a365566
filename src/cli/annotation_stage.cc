// RunAnnotationStage: loads, binds and checks the annotations of one model.
#include "cli/annotation_stage.h"

#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>

#include "model/suggest.h"
#include "parse/annotations_loader.h"
#include "parse/file_reader.h"
#include "parse/profile_loader.h"
#include "transform/bind_annotations.h"
#include "transform/check_behavior.h"
#include "transform/check_types.h"

namespace kse {

namespace fs = std::filesystem;

std::optional<Annotations> ReadAnnotations(const std::string& path, const std::string& display, SourceFiles& sources,
                                           DiagnosticSink& sink, std::string* text_out) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return std::nullopt;
  std::optional<std::string> text = ReadTextFile(path, display, sink);
  if (!text) return std::nullopt;
  sources.Add(display, *text);
  if (text_out != nullptr) *text_out = *text;
  return LoadAnnotations(*text, display, sink);
}

std::vector<std::string> CheckProfileDirs() {
  std::vector<std::string> dirs;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "kse" / "frameworks";
    if (fs::is_directory(installed, ec)) dirs.push_back(installed.string());
  }
  dirs.push_back(std::string(KSE_SOURCE_DIR) + "/frameworks");
  return dirs;
}

std::optional<Profile> LoadFrameworkProfile(const std::string& name, const SourceRange& where, SourceFiles& sources,
                                            DiagnosticSink& sink, const std::vector<std::string>& profile_dirs) {
  ProfileSearchPath path{profile_dirs};
  for (const std::string& dir : CheckProfileDirs()) path.dirs.push_back(dir);
  const std::string file = FindProfileFile(name, path);
  // The console profile is compiled into `kse build` and declares no names: type without it.
  if (file.empty() && name == "console") return Profile{};
  if (file.empty()) {
    std::vector<std::string> known;
    for (const auto& [framework, profile_file] : ListProfileFiles(path)) known.push_back(framework);
    sink.Error(where, "unknown framework '" + name + "'" + DidYouMean(name, known) +
                          (known.empty() ? "" : " (known: " + QuotedList(known) + ")"));
    return std::nullopt;
  }
  std::optional<std::string> text = ReadTextFile(file, file, sink);
  if (!text) return std::nullopt;
  sources.Add(file, *text);
  return ParseProfile(*text, file, fs::path(file).parent_path().string(), sink);
}

Statechart RunAnnotationStage(const ModelFiles& files, const Statechart& chart, const std::string& framework,
                              SourceFiles& sources, DiagnosticSink& sink,
                              const std::vector<std::string>& profile_dirs) {
  std::error_code ec;
  const int errors_before = sink.error_count();
  Annotations annotations;
  if (fs::exists(files.annotations_path, ec)) {
    std::optional<Annotations> loaded =
        ReadAnnotations(files.annotations_path, files.annotations_display, sources, sink);
    if (!loaded) return chart;
    annotations = std::move(*loaded);
  }
  std::optional<Statechart> bound = BindAnnotations(chart, annotations, sink);
  if (!bound) return chart;
  std::optional<Profile> profile;
  std::string name = !framework.empty() ? framework : annotations.framework;
  // On the console a model written for another framework keeps that framework's names (mocked).
  const bool mocked = name == "console" && !annotations.framework.empty() && annotations.framework != "console";
  if (mocked) name = annotations.framework;
  if (!name.empty()) {
    const SourceRange where = framework.empty() || mocked ? annotations.framework_range : SourceRange{"kse", {}, {}};
    profile = LoadFrameworkProfile(name, where, sources, sink, profile_dirs);
    // Without the profile every framework name would be reported again as unknown.
    if (!profile) return std::move(*bound);
  }
  CheckTypes(*bound, profile ? &*profile : nullptr, sink);
  // Behavior warnings on a half-bound model would only repeat the errors' consequences.
  if (sink.error_count() == errors_before) CheckBehavior(*bound, sink);
  return std::move(*bound);
}

}  // namespace kse
