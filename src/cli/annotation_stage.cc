// RunAnnotationStage: loads, binds and checks the annotations of one model.
#include "cli/annotation_stage.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <initializer_list>
#include <set>
#include <string>
#include <system_error>
#include <vector>

#include "cli/file_text.h"
#include "model/suggest.h"
#include "parse/annotations_loader.h"
#include "parse/file_reader.h"
#include "parse/profile_loader.h"
#include "transform/bind_annotations.h"
#include "transform/check_behavior.h"
#include "transform/check_types.h"
#include "transform/step_plan.h"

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

namespace {

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

/// The stem of `file` when it ends with one of `suffixes` (compared without case), else nullopt.
std::optional<std::string> StemOf(const std::string& file, std::initializer_list<const char*> suffixes) {
  const std::string lower = Lower(file);
  for (const std::string suffix : suffixes) {
    if (lower.size() > suffix.size() && EndsWith(lower, suffix)) return file.substr(0, file.size() - suffix.size());
  }
  return std::nullopt;
}

/// Without NAME.kse.yaml the model is checked and built unguarded, which is silent: warn about the
/// files in the model's folder that look meant as its annotations. Those are any `*.kse.yaml` /
/// `*.kse.yml` not belonging to another `.live` there (`Guard.kse.yaml` for `guard.live`, the root
/// formula's `ROOT.kse.yaml`), and `NAME.yaml` / `ROOT.yaml` in any case.
void WarnMisnamedAnnotations(const ModelFiles& files, const std::string& root, DiagnosticSink& sink) {
  const fs::path folder = files.folder.empty() ? fs::path(".") : fs::path(files.folder);
  std::error_code ec;
  std::vector<std::string> names;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->is_regular_file(ec)) names.push_back(it->path().filename().string());
  }
  std::sort(names.begin(), names.end());
  const std::set<std::string> present(names.begin(), names.end());
  const std::string expected = fs::path(files.annotations_path).filename().string();
  for (const std::string& name : names) {
    if (name == expected) continue;
    bool meant = false;
    if (std::optional<std::string> stem = StemOf(name, {".kse.yaml", ".kse.yml"})) {
      meant = *stem == files.name || present.count(*stem + ".live") == 0;
    } else if (std::optional<std::string> plain = StemOf(name, {".yaml", ".yml"})) {
      meant = Lower(*plain) == Lower(files.name) || Lower(*plain) == Lower(root);
    }
    if (!meant) continue;
    const std::string shown = files.folder.empty() || files.folder == "." ? name : files.folder + "/" + name;
    sink.Warning(SourceRange{shown, {}, {}},
                 "this file is not read: the annotations of '" + fs::path(files.live_path).filename().string() +
                     "' must be in '" + files.annotations_display + "' (the .live file's name with .kse.yaml), so '" +
                     files.name + "' is checked and built without annotations; rename the file");
  }
}

}  // namespace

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
  } else {
    WarnMisnamedAnnotations(files, chart.name, sink);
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
  // The step plan (the one semantics both engines execute) is made from a checked model only.
  if (sink.error_count() == errors_before) bound->step_plan = PlanSteps(*bound);
  return std::move(*bound);
}

}  // namespace kse
