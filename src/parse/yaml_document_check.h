// What yaml-cpp's Load() skips or accepts silently in a `.kse.yaml`: a second document, unknown tags.
#pragma once

#include <string>

#include "model/diagnostics.h"

namespace kse {

/// Reads `text` (a file YAML::Load already parsed: its first document is valid YAML) as a stream of
/// events, without expanding aliases, and reports as errors at their positions in `file`:
///  - a second document (at its `---`), or anything else after the first document, which Load()
///    would ignore: the annotations in it would silently not apply;
///  - a tag other than the YAML core schema's (`!!str`, `!!int`, `!!float`, `!!bool`, `!!null`,
///    `!!map`, `!!seq`) and the non-specific `!`: kse gives tags no meaning, so `!custom` would be
///    silently dropped. Core-schema tags are accepted and change nothing (kse reads every value by
///    its own rules).
void CheckYamlDocument(const std::string& text, const std::string& file, DiagnosticSink& sink);

}  // namespace kse
