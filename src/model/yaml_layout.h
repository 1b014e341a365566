// Where the keys of a `.kse.yaml` file sit in its text: what `kse fmt` needs to move whole lines.
#pragma once

#include <string>
#include <vector>

namespace kse {

/// One key of a mapping, as written, with its 1-based line and column.
struct YamlKeyPosition {
  std::string key;
  int line = 0;
  int column = 0;
};

/// The keys of one mapping in file order. `block` is true when the mapping is in block style with
/// every key first on its own line, the only shape whose entries can be moved as line blocks.
struct YamlMappingLayout {
  bool block = false;
  std::vector<YamlKeyPosition> keys;
};

/// The layout of an annotations file: the top-level keys, and for each of them the layout of its
/// value when that is a mapping (`sections[i]` belongs to `top.keys[i]`; no keys otherwise).
/// yaml-cpp's nodes lose comments, so the formatter works on the text and takes only these
/// positions from the YAML parse.
struct AnnotationsLayout {
  YamlMappingLayout top;
  std::vector<YamlMappingLayout> sections;
};

}  // namespace kse
