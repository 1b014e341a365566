// Reads the key positions of a `.kse.yaml` file (model/yaml_layout.h) for `kse fmt`.
#pragma once

#include <optional>
#include <string>

#include "model/yaml_layout.h"

namespace kse {

/// The layout of `text`, or nullopt when it is not YAML or its top level is not a block mapping.
/// Errors are not reported here: `kse fmt` loads the file with LoadAnnotations first.
std::optional<AnnotationsLayout> ReadAnnotationsLayout(const std::string& text);

}  // namespace kse
