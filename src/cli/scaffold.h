// `kse scaffold`: the .kse.yaml skeleton of a model, and text-level updates of an existing file.
#pragma once

#include <string>
#include <vector>

#include "model/annotations.h"
#include "model/statechart.h"

namespace kse {

/// A complete NAME.kse.yaml skeleton: every transition key in model order with an empty
/// expression and its original label pair as a comment, the basic activities, empty variables.
/// A non-empty `schema` (a path or URL) becomes the first line `# yaml-language-server: $schema=...`
/// that editors with the YAML language server read to validate and complete the file.
std::string ScaffoldText(const Statechart& chart, const std::string& live_file_name, const std::string& schema = "");

/// The kse.schema.json this kse ships (installed share/kse/schemas, else the source tree's
/// schemas/), as a path relative to `model_folder` (so that it works from the model's folder).
std::string DefaultSchemaReference(const std::string& model_folder);

/// What an update adds: the entry lines for the transitions and activities `annotations` lacks.
struct ScaffoldUpdate {
  std::string text;                  // the updated file
  int added_transitions = 0;
  int added_activities = 0;
  std::string error;                 // non-empty: the file cannot be updated (and text is unchanged)
};

/// Inserts the missing entries into `text` (whose parse is `annotations`): at the end of the
/// existing `transitions:` / `activities:` sections, or as new sections at the end of the file.
/// Never removes, reorders or rewrites a line the user wrote.
ScaffoldUpdate UpdateScaffold(const Statechart& chart, const Annotations& annotations, const std::string& text);

}  // namespace kse
