// The one state every pipeline pass reads and writes: the model's files, AST, chart, annotations, profile.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "model/annotations.h"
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

/// What the passes share. The driver fills the inputs; each pass fills the product it names.
struct PipelineState {
  // Inputs (set before the first pass).
  ModelFiles files;
  std::string live_text;                  // the text of files.live_path
  std::string framework;                  // `--framework` ("" = the annotations' `framework:`)
  std::vector<std::string> profile_dirs;  // `--profile-path`, searched before the installed profiles
  SourceFiles* sources = nullptr;         // every text a pass reads is added here (for carets)

  // Products, in pipeline order.
  LivenessAst ast;                       // parse
  std::optional<Statechart> chart;       // gaia; replaced by bind-annotations' bound chart
  std::optional<Annotations> annotations;  // load-annotations (empty when there is no file)
  std::optional<Profile> profile;        // load-profile (none when no framework is named)
  int errors_before_annotations = 0;     // the sink's error count when load-annotations began
};

}  // namespace kse
