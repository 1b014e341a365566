// The model pipeline every command shares: MODEL argument -> files -> AST -> statechart, plus output helpers.
//
// Public API (for `check`, `graph`, `build`, `scaffold` ... and the annotations stage):
//   ResolveModel(model, sink)            MODEL is a `.live` file or a folder holding exactly one `.live`;
//                                        gives the paths of NAME.live and NAME.kse.yaml beside it.
//   RunPipeline(model, sources, sink)    reads the files into `sources` (for caret rendering) and runs
//                                        the registry's passes (transform/pass_registry.h) with the pass
//                                        manager; result.chart is set when the statechart could be
//                                        built (check sink.has_errors()).
//   PrintDiagnostics(sink, sources, ..)  the CLI's only renderer: diagnostics, then `N errors, M warnings`.
// File names in diagnostics are as the user gave them: `kse check models/wumpie` reports
// `models/wumpie/wumpie.live:3:7: error: ...`.
// State names and paths come from the Gaia pass (transform/gaia_pass.h): basic states and
// capabilities by name, anonymous composites by normalised text `(Play|NoPlay)+`, pseudo-states
// `start`/`end`/`choice`, AND regions `region1`..., repeats `a#2`; paths `wumpie/(Play|NoPlay)+/...`
// (Statechart::Path / FindByPath).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "model/diagnostics.h"
#include "model/liveness_ast.h"
#include "model/profile.h"
#include "model/source_files.h"
#include "model/statechart.h"
#include "transform/pass_manager.h"
#include "transform/pipeline_state.h"

namespace kse {

/// Resolves MODEL; reports an error (no such file, no or several `.live` files) and returns nullopt.
std::optional<ModelFiles> ResolveModel(const std::string& model, DiagnosticSink& sink);

/// What the pipeline produced for one model.
struct PipelineResult {
  std::optional<ModelFiles> files;
  LivenessAst ast;
  std::optional<Statechart> chart;  // set when the Gaia pass ran; later stages may still have errors
  std::optional<Profile> profile;   // what load-profile loaded (profile/build_profile.h reuses it)
};

/// What the pipeline is run with besides the model.
struct PipelineOptions {
  std::string framework;                  // `--framework`: type against this profile
  std::vector<std::string> profile_dirs;  // `--profile-path`, searched first
  PassOptions passes;                     // verifier between passes, `--dump-after`
};

/// Reads MODEL into `sources` and runs every pass of kPasses in order until one stops (parse,
/// gaia, load-annotations, bind-annotations, load-profile, check-types, check-behavior, step-plan: see
/// cli/pipeline_inputs.h and transform/pipeline_passes.h for what stops).
/// Expressions are typed against the profile `framework` names, else the one `framework:` names
/// (console with a model of another framework: that one's, which the console build mocks); profiles
/// are looked up on `profile_dirs` (`--profile-path`) first.
PipelineResult RunPipeline(const std::string& model, SourceFiles& sources, DiagnosticSink& sink,
                           const std::string& framework = "", const std::vector<std::string>& profile_dirs = {});
PipelineResult RunPipeline(const std::string& model, SourceFiles& sources, DiagnosticSink& sink,
                           const PipelineOptions& options);

/// The passes on `files` whose `.live` text is `live_text` (added to `sources` here): for a model
/// whose text does not come from `files.live_path` (`kse diff --git`, tests).
PipelineResult RunPipelineOn(const ModelFiles& files, const std::string& live_text, SourceFiles& sources,
                             DiagnosticSink& sink, const PipelineOptions& options = {});

/// "1 error, 2 warnings".
std::string DiagnosticSummary(const DiagnosticSink& sink);

/// Renders every diagnostic to stderr, then the summary line when `summary` is true.
void PrintDiagnostics(const DiagnosticSink& sink, const SourceFiles& sources, bool summary);

}  // namespace kse
