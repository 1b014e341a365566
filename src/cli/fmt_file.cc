// FormatFileText: the parse -> format -> verify round of `kse fmt` for one file.
#include "cli/fmt_file.h"

#include <algorithm>
#include <filesystem>
#include <system_error>
#include <vector>

#include "cli/file_text.h"
#include "format/annotations_formatter.h"
#include "format/liveness_formatter.h"
#include "parse/annotations_loader.h"
#include "parse/file_reader.h"
#include "parse/liveness_parser.h"
#include "parse/yaml_layout_reader.h"
#include "transform/bind_annotations.h"
#include "transform/gaia_pass.h"

namespace kse {
namespace {

namespace fs = std::filesystem;

/// The multiset of a text's non-blank lines without their surrounding blanks: the formatter only
/// moves, shifts or drops blank lines, so any other difference would be a lost comment or value.
std::vector<std::string> LineSet(const std::string& text) {
  std::vector<std::string> lines;
  size_t start = 0;
  while (start < text.size()) {
    size_t nl = text.find('\n', start);
    if (nl == std::string::npos) nl = text.size();
    const std::string line = text.substr(start, nl - start);
    const size_t b = line.find_first_not_of(" \t\r");
    if (b != std::string::npos) lines.push_back(line.substr(b, line.find_last_not_of(" \t\r") - b + 1));
    start = nl + 1;
  }
  std::sort(lines.begin(), lines.end());
  return lines;
}

/// Copies the errors of `from` (warnings are `kse check`'s business) into `to`.
int CopyErrors(const DiagnosticSink& from, DiagnosticSink& to) {
  for (const Diagnostic& d : from.diagnostics()) {
    if (d.severity == Severity::kError) to.Report(d);
  }
  return from.error_count();
}

/// The formatted `.live` text, or nullopt after reporting why the file is left as it is.
std::optional<std::string> FormatLiveFile(const std::string& path, const std::string& text, DiagnosticSink& sink) {
  DiagnosticSink parse_sink;
  const LivenessAst ast = ParseLiveness(text, path, parse_sink);
  if (CopyErrors(parse_sink, sink) > 0) return std::nullopt;
  const std::string formatted = FormatLiveness(ast);
  DiagnosticSink again;
  const LivenessAst reparsed = ParseLiveness(formatted, path, again);
  if (again.has_errors() || LivenessContentDump(reparsed) != LivenessContentDump(ast) ||
      LineSet(FormatLiveness(reparsed)) != LineSet(formatted)) {
    sink.Error(SourceRange{path, {1, 1}, {1, 1}}, "kse fmt would change what this file says; left as it is (a kse bug)");
    return std::nullopt;
  }
  return formatted;
}

/// For each key of the `transitions:` section, the index of its transition in the model beside
/// the file (NAME.live), or -1; empty when there is no such model (the written order stays).
std::optional<std::vector<int>> TransitionRanks(const std::string& path, const Annotations& annotations,
                                                SourceFiles& sources, DiagnosticSink& sink) {
  const std::string live = path.substr(0, path.size() - 9) + ".live";
  std::error_code ec;
  if (!fs::is_regular_file(live, ec)) return std::vector<int>{};
  DiagnosticSink model_sink;
  std::optional<std::string> text = ReadTextFile(live, live, model_sink);
  std::optional<Statechart> chart;
  if (text) {
    sources.Add(live, *text);
    const LivenessAst ast = ParseLiveness(*text, live, model_sink);
    if (!model_sink.has_errors()) chart = RunGaiaPass(ast, model_sink);
  }
  if (!chart || model_sink.has_errors()) {
    CopyErrors(model_sink, sink);
    sink.Error(SourceRange{path, {1, 1}, {1, 1}},
               "the transitions are sorted in the order of " + live + ", which has errors; fix it first");
    return std::nullopt;
  }
  const TransitionKeyIndex keys(*chart);
  std::vector<int> ranks;
  for (const TransitionAnnotation& t : annotations.transitions) {
    const std::vector<size_t> found = keys.Match(t.source_ref, t.target_ref, t.index);
    ranks.push_back(found.size() == 1 ? static_cast<int>(found[0]) : -1);
  }
  return ranks;
}

/// The formatted `.kse.yaml` text, or nullopt after reporting why the file is left as it is.
std::optional<std::string> FormatYamlFile(const std::string& path, const std::string& text, SourceFiles& sources,
                                          DiagnosticSink& sink) {
  DiagnosticSink load_sink;
  std::optional<Annotations> annotations = LoadAnnotations(text, path, load_sink);
  if (CopyErrors(load_sink, sink) > 0 || !annotations) return std::nullopt;
  std::optional<AnnotationsLayout> layout = ReadAnnotationsLayout(text);
  const SourceRange top{path, {1, 1}, {1, 1}};
  if (!layout) {
    sink.Error(top, "cannot format: the file is not one block mapping; left as it is");
    return std::nullopt;
  }
  // The loader skips no entry of a valid file, so its transitions line up with the layout's keys.
  std::optional<std::vector<int>> ranks = TransitionRanks(path, *annotations, sources, sink);
  if (!ranks) return std::nullopt;
  const AnnotationsFormat result = FormatAnnotations(text, *layout, *ranks);
  if (!result.unsupported.empty()) {
    sink.Error(top, "cannot format: " + result.unsupported + "; left as it is");
    return std::nullopt;
  }
  DiagnosticSink again;
  std::optional<Annotations> reloaded = LoadAnnotations(result.text, path, again);
  if (again.has_errors() || !reloaded || AnnotationsContentDump(*reloaded) != AnnotationsContentDump(*annotations) ||
      LineSet(result.text) != LineSet(text)) {
    sink.Error(top, "kse fmt would change a value or a comment of this file; left as it is (a kse bug: please report "
                    "it with the file)");
    return std::nullopt;
  }
  return result.text;
}

}  // namespace

std::optional<std::string> FormatFileText(const std::string& path, const std::string& text, SourceFiles& sources,
                                          DiagnosticSink& sink) {
  if (EndsWith(path, ".live")) return FormatLiveFile(path, text, sink);
  if (EndsWith(path, ".kse.yaml")) return FormatYamlFile(path, text, sources, sink);
  sink.Error(SourceRange{path, {}, {}}, "kse fmt formats .live and .kse.yaml files, found '" + path + "'");
  return std::nullopt;
}

}  // namespace kse
