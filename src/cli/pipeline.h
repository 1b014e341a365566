// The model pipeline every command shares: MODEL argument -> files -> AST -> statechart, plus output helpers.
//
// Public API (for `check`, `graph`, `build`, `scaffold` ... and the annotations stage):
//   ResolveModel(model, sink)            MODEL is a `.live` file or a folder holding exactly one `.live`;
//                                        gives the paths of NAME.live and NAME.kse.yaml beside it.
//   RunPipeline(model, sources, sink)    reads the files into `sources` (for caret rendering), parses,
//                                        runs the Gaia pass and the verifier; result.chart is set when
//                                        the statechart could be built (check sink.has_errors()).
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

namespace kse {

/// Where one model's files are.
struct ModelFiles {
  std::string name;              // the `.live` file's stem: "wumpie"
  std::string folder;            // folder holding the `.live`, as given ("" = current folder)
  std::string live_path;         // path to open
  std::string live_display;      // how diagnostics name it (equal to live_path: as given)
  std::string annotations_path;  // NAME.kse.yaml beside the `.live`; may not exist
  std::string annotations_display;
};

/// Resolves MODEL; reports an error (no such file, no or several `.live` files) and returns nullopt.
std::optional<ModelFiles> ResolveModel(const std::string& model, DiagnosticSink& sink);

/// What the pipeline produced for one model.
struct PipelineResult {
  std::optional<ModelFiles> files;
  LivenessAst ast;
  std::optional<Statechart> chart;  // set when the Gaia pass ran; later stages may still have errors
};

/// Reads MODEL into `sources`, parses it, and runs the passes (Gaia, then the verifier). The Gaia
/// pass only runs when parsing reported no error.
/// Expressions are typed against the profile `framework` names, else the one `framework:` names
/// (console with a model of another framework: that one's, which the console build mocks); profiles
/// are looked up on `profile_dirs` (`--profile-path`) first.
PipelineResult RunPipeline(const std::string& model, SourceFiles& sources, DiagnosticSink& sink,
                           const std::string& framework = "", const std::vector<std::string>& profile_dirs = {});

/// The profile `kse build` generates for: `framework`, else the chart's `framework:`, else console;
/// looked up on `profile_dirs` first. Console for a model written for another framework is the
/// console profile mocking that one (emit/framework_mock.h); a model with C++ of its own (an
/// activity bound with `call:`) keeps the framework's real types, headers and sources.
std::optional<Profile> LoadBuildProfile(const Statechart& chart, const std::string& framework,
                                        const std::vector<std::string>& profile_dirs, SourceFiles& sources,
                                        DiagnosticSink& sink);

/// "1 error, 2 warnings".
std::string DiagnosticSummary(const DiagnosticSink& sink);

/// Renders every diagnostic to stderr, then the summary line when `summary` is true.
void PrintDiagnostics(const DiagnosticSink& sink, const SourceFiles& sources, bool summary);

}  // namespace kse
