// Reads a model or profile file into memory, reporting I/O problems as diagnostics.
#pragma once

#include <optional>
#include <string>

#include "model/diagnostics.h"

namespace kse {

/// Reads `path` whole. `display_name` is how diagnostics name the file (relative to the model root).
std::optional<std::string> ReadTextFile(const std::string& path, const std::string& display_name,
                                        DiagnosticSink& sink);

}  // namespace kse
