// The annotation stage of the pipeline: NAME.kse.yaml -> bind-annotations -> check-types -> check-behavior.
#pragma once

#include <optional>

#include "cli/pipeline.h"
#include "model/annotations.h"
#include "model/diagnostics.h"
#include "model/profile.h"
#include "model/source_files.h"
#include "model/statechart.h"

namespace kse {

/// Reads `files.annotations_path` when it exists (a missing file means no annotations), adds its
/// text to `sources`, binds it to `chart` and runs the checks; `profile` may be null. Returns the
/// bound chart (`chart` itself, unbound, when the file is not valid YAML).
Statechart RunAnnotationStage(const ModelFiles& files, const Statechart& chart, const Profile* profile,
                              SourceFiles& sources, DiagnosticSink& sink);

/// Reads and loads the annotations file only (for `kse scaffold --update`); nullopt when it is
/// missing (no diagnostic) or not valid YAML (reported).
std::optional<Annotations> ReadAnnotations(const std::string& path, const std::string& display, SourceFiles& sources,
                                           DiagnosticSink& sink, std::string* text = nullptr);

}  // namespace kse
