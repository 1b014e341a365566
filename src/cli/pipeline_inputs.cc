// The input passes: NAME.live parsed, NAME.kse.yaml read (or a misnamed one warned about), the profile loaded.
#include "cli/pipeline_inputs.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <initializer_list>
#include <set>
#include <string>
#include <system_error>
#include <vector>

#include "cli/file_text.h"
#include "parse/annotations_loader.h"
#include "parse/file_reader.h"
#include "parse/liveness_parser.h"
#include "profile/profile_search.h"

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

bool ParseStep(PipelineState& state, DiagnosticSink& sink) {
  const int errors_before = sink.error_count();
  state.ast = ParseLiveness(state.live_text, state.files.live_display, sink);
  return sink.error_count() == errors_before;
}

bool LoadAnnotationsStep(PipelineState& state, DiagnosticSink& sink) {
  const ModelFiles& files = state.files;
  state.errors_before_annotations = sink.error_count();
  std::error_code ec;
  if (!fs::exists(files.annotations_path, ec)) {
    WarnMisnamedAnnotations(files, state.chart ? state.chart->name : files.name, sink);
    state.annotations = Annotations{};
    return true;
  }
  state.annotations = ReadAnnotations(files.annotations_path, files.annotations_display, *state.sources, sink);
  return state.annotations.has_value();
}

bool LoadProfileStep(PipelineState& state, DiagnosticSink& sink) {
  const Annotations& annotations = *state.annotations;
  std::string name = !state.framework.empty() ? state.framework : annotations.framework;
  // On the console a model written for another framework keeps that framework's names (mocked).
  const bool mocked = name == "console" && !annotations.framework.empty() && annotations.framework != "console";
  if (mocked) name = annotations.framework;
  if (name.empty()) return true;
  const SourceRange where = state.framework.empty() || mocked ? annotations.framework_range : SourceRange{"kse", {}, {}};
  state.profile = LoadNamedProfile(name, DefaultProfileSearchPath(state.profile_dirs), where, *state.sources, sink);
  return state.profile.has_value();
}

const InputPasses& PipelineInputPasses() {
  static const InputPasses inputs = {
      {"parse", &ParseStep}, {"load-annotations", &LoadAnnotationsStep}, {"load-profile", &LoadProfileStep}};
  return inputs;
}

}  // namespace kse
