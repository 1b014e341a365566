// The annotation stage of the pipeline: NAME.kse.yaml -> bind-annotations -> check-types -> check-behavior.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "cli/pipeline.h"
#include "model/annotations.h"
#include "model/diagnostics.h"
#include "model/profile.h"
#include "model/source_files.h"
#include "model/statechart.h"

namespace kse {

/// Reads `files.annotations_path` when it exists (a missing file means no annotations), adds its
/// text to `sources`, binds it to `chart` and runs the checks. Expressions are typed against the
/// framework profile named by `framework` (when non-empty) or else by the file's `framework:`
/// (no profile when neither names one). `framework` console with a file naming another framework types
/// against that one: the console build mocks its names (emit/framework_mock.h). `profile_dirs`
/// (`--profile-path`) are searched first. Returns the bound chart (`chart` itself, unbound, when the
/// file is not valid YAML).
Statechart RunAnnotationStage(const ModelFiles& files, const Statechart& chart, const std::string& framework,
                              SourceFiles& sources, DiagnosticSink& sink,
                              const std::vector<std::string>& profile_dirs = {});

/// Reads and loads the annotations file only (for `kse scaffold --update`); nullopt when it is
/// missing (no diagnostic) or not valid YAML (reported).
std::optional<Annotations> ReadAnnotations(const std::string& path, const std::string& display, SourceFiles& sources,
                                           DiagnosticSink& sink, std::string* text = nullptr);

/// Where `kse check` looks for frameworks/NAME/profile.yaml: the installed share/kse/frameworks
/// beside the kse executable, then the frameworks/ folder of the source tree kse was built from.
std::vector<std::string> CheckProfileDirs();

/// Reads the profile of framework `name` from `profile_dirs`, then CheckProfileDirs() (reporting at
/// `where` when there is none).
std::optional<Profile> LoadFrameworkProfile(const std::string& name, const SourceRange& where, SourceFiles& sources,
                                            DiagnosticSink& sink, const std::vector<std::string>& profile_dirs = {});

}  // namespace kse
