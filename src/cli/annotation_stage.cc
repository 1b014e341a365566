// RunAnnotationStage: loads, binds and checks the annotations of one model.
#include "cli/annotation_stage.h"

#include <filesystem>
#include <string>
#include <system_error>

#include "parse/annotations_loader.h"
#include "parse/file_reader.h"
#include "transform/bind_annotations.h"
#include "transform/check_behavior.h"
#include "transform/check_types.h"

namespace kse {

std::optional<Annotations> ReadAnnotations(const std::string& path, const std::string& display, SourceFiles& sources,
                                           DiagnosticSink& sink, std::string* text_out) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return std::nullopt;
  std::optional<std::string> text = ReadTextFile(path, display, sink);
  if (!text) return std::nullopt;
  sources.Add(display, *text);
  if (text_out != nullptr) *text_out = *text;
  return LoadAnnotations(*text, display, sink);
}

Statechart RunAnnotationStage(const ModelFiles& files, const Statechart& chart, const Profile* profile,
                              SourceFiles& sources, DiagnosticSink& sink) {
  std::error_code ec;
  const int errors_before = sink.error_count();
  Annotations annotations;
  if (std::filesystem::exists(files.annotations_path, ec)) {
    std::optional<Annotations> loaded =
        ReadAnnotations(files.annotations_path, files.annotations_display, sources, sink);
    if (!loaded) return chart;
    annotations = std::move(*loaded);
  }
  std::optional<Statechart> bound = BindAnnotations(chart, annotations, sink);
  if (!bound) return chart;
  CheckTypes(*bound, profile, sink);
  // Behavior warnings on a half-bound model would only repeat the errors' consequences.
  if (sink.error_count() == errors_before) CheckBehavior(*bound, sink);
  return std::move(*bound);
}

}  // namespace kse
