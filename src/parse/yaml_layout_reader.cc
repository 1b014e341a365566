// ReadAnnotationsLayout: yaml-cpp marks of the top-level keys and of the keys of each section.
#include "parse/yaml_layout_reader.h"

#include <yaml-cpp/yaml.h>

#include <set>

namespace kse {
namespace {

/// The keys of `map` in file order; `block` only when yaml-cpp saw block style and no two keys
/// share a line (a flow mapping's entries cannot be moved as lines).
YamlMappingLayout MappingLayout(const YAML::Node& map) {
  YamlMappingLayout layout;
  if (!map.IsMap()) return layout;
  layout.block = map.Style() != YAML::EmitterStyle::Flow;
  std::set<int> lines;
  for (const auto& entry : map) {
    const YAML::Mark mark = entry.first.Mark();
    YamlKeyPosition key;
    key.key = entry.first.IsScalar() ? entry.first.Scalar() : "";
    key.line = mark.line + 1;
    key.column = mark.column + 1;
    if (mark.line < 0 || !lines.insert(key.line).second) layout.block = false;
    layout.keys.push_back(key);
  }
  return layout;
}

}  // namespace

std::optional<AnnotationsLayout> ReadAnnotationsLayout(const std::string& text) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception&) {
    return std::nullopt;
  }
  AnnotationsLayout layout;
  if (root.IsNull()) {
    layout.top.block = true;
    return layout;
  }
  layout.top = MappingLayout(root);
  if (!layout.top.block) return std::nullopt;
  for (const auto& entry : root) layout.sections.push_back(MappingLayout(entry.second));
  return layout;
}

}  // namespace kse
