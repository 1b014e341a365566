// A unified diff of two texts, line by line: what `kse fmt --check` shows would change.
#pragma once

#include <string>

namespace kse {

/// `--- old_name` / `+++ new_name` and `@@ -a,b +c,d @@` hunks with `context` unchanged lines
/// around each change; "" when the texts are equal. Longest-common-subsequence based; for very
/// long inputs (over 4 million line pairs) one hunk spans from the first to the last difference.
std::string UnifiedDiff(const std::string& old_text, const std::string& new_text, const std::string& old_name,
                        const std::string& new_name, int context = 2);

}  // namespace kse
