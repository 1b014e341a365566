// One file through `kse fmt`: parse, format, re-read and compare, so nothing is ever lost.
#pragma once

#include <optional>
#include <string>

#include "model/diagnostics.h"
#include "model/source_files.h"

namespace kse {

/// The canonical text of `text`, the contents of `path` (a `.live` or `.kse.yaml` file), or
/// nullopt after reporting to `sink` why the file must stay as it is: parse errors, errors in the
/// NAME.live beside a `.kse.yaml` (its transitions are sorted in model order), an unsupported YAML
/// shape. The result is re-parsed and compared with the input (every formula, comment, key and
/// value) before it is returned.
std::optional<std::string> FormatFileText(const std::string& path, const std::string& text, SourceFiles& sources,
                                          DiagnosticSink& sink);

}  // namespace kse
