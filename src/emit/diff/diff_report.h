// How `kse diff` prints a ModelDiff: plain text for a terminal, markdown for a pull-request comment.
#pragma once

#include <string>

#include "model/model_diff.h"

namespace kse {

/// A summary line `NAME: behavior changed (N changes)` (or `no change`, `no behavior change`), then
/// one line per change, `SUBJECT KIND: WHAT (ASPECT)  FILE:LINE`, with `  - before` / `  + after`.
std::string DiffReportText(const ModelDiff& diff, const std::string& name);

/// The same as markdown: a `###` summary heading, a `####` section per subject, one bullet per
/// change with a ```diff block for its old and new values.
std::string DiffReportMarkdown(const ModelDiff& diff, const std::string& name);

}  // namespace kse
