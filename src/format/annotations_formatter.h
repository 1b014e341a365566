// The canonical layout of a `.kse.yaml` file (`kse fmt`): whole lines moved, values never rewritten.
#pragma once

#include <string>
#include <vector>

#include "model/annotations.h"
#include "model/yaml_layout.h"

namespace kse {

/// The result of FormatAnnotations: the new text, or why the file's shape is not supported.
struct AnnotationsFormat {
  std::string text;
  std::string unsupported;  // non-empty: `text` is the input, unchanged
};

/// Reorders and re-spaces `text`, whose key positions are `layout` (from the YAML reader).
/// - Top-level sections in the order of TopLevelKeyRank, one blank line between them; entries
///   indented by two blanks.
/// - `transitions:` entries sorted by `transition_rank` (one per layout.transitions key: its
///   transition's index in model order, or -1 when the key names none; then it stays after the
///   entry it followed). An empty vector keeps the written order.
/// - A comment moves with the key it directly precedes (no blank line between); comments that a
///   blank line separates from the next key stay with the entry above them. The comments before
///   the first key up to the last blank line among them (and a first `# yaml-language-server:`
///   line) stay at the top of the file, those after the last section at the end, those after a
///   section's last entry at its end.
/// - Runs of blank lines between entries become one; trailing blanks go, except inside block
///   scalars; LF line ends and a final newline.
/// Every value keeps its exact text: lines are only moved, shifted as a whole block, or blank.
AnnotationsFormat FormatAnnotations(const std::string& text, const AnnotationsLayout& layout,
                                    const std::vector<int>& transition_rank);

/// A dump of every value a formatter must keep (framework, variables, events, the transitions
/// sorted by key, activities): equal dumps before and after `kse fmt` mean no value changed.
std::string AnnotationsContentDump(const Annotations& annotations);

/// The canonical position of a top-level key: framework, types, variables, events, roles,
/// transitions, activities, then any other key.
int TopLevelKeyRank(const std::string& key);

}  // namespace kse
