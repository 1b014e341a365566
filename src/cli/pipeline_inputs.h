// The pipeline's input passes (parse, load-annotations, load-profile): what reads files for the pass manager.
#pragma once

#include <optional>
#include <string>

#include "model/annotations.h"
#include "model/diagnostics.h"
#include "model/source_files.h"
#include "transform/pass_manager.h"
#include "transform/pipeline_state.h"

namespace kse {

/// Parses state.live_text; false when it reported an error (Gaia would build on a broken AST).
bool ParseStep(PipelineState& state, DiagnosticSink& sink);

/// Reads files.annotations_path when it exists (a missing file means no annotations, and a warning
/// for files beside the model that look meant as them); false when it is not valid YAML.
bool LoadAnnotationsStep(PipelineState& state, DiagnosticSink& sink);

/// Loads the profile the expressions are typed against: the one `state.framework` names, else the
/// annotations' `framework:` (none when neither names one). Console with annotations naming another
/// framework types against that one: the console build mocks its names (profile/framework_mock.h).
/// False when the named profile cannot be loaded (every framework name would be reported again).
bool LoadProfileStep(PipelineState& state, DiagnosticSink& sink);

/// The three above, by their kPasses names.
const InputPasses& PipelineInputPasses();

/// Reads and loads the annotations file only (for `kse scaffold --update`); nullopt when it is
/// missing (no diagnostic) or not valid YAML (reported).
std::optional<Annotations> ReadAnnotations(const std::string& path, const std::string& display, SourceFiles& sources,
                                           DiagnosticSink& sink, std::string* text = nullptr);

}  // namespace kse
