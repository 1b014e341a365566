// Edit-distance suggestions and quoted lists for diagnostics.
#include "model/suggest.h"

#include "model/cpp_names.h"

#include <algorithm>
#include <cstddef>

namespace kse {

std::string ClosestName(std::string_view word, const std::vector<std::string>& candidates) {
  // One edit for short words, where two would suggest anything; a third of the word otherwise.
  const int length = static_cast<int>(word.size());
  const int limit = length <= 3 ? 1 : std::max(2, length / 3);
  const std::string* best = nullptr;
  int best_distance = limit + 1;
  for (const std::string& candidate : candidates) {
    const int d = EditDistance(word, candidate);
    if (d < best_distance && candidate != word) {
      best = &candidate;
      best_distance = d;
    }
  }
  return best == nullptr ? "" : *best;
}

std::string DidYouMean(std::string_view word, const std::vector<std::string>& candidates) {
  const std::string best = ClosestName(word, candidates);
  return best.empty() ? "" : "; did you mean '" + best + "'?";
}

std::string QuotedList(const std::vector<std::string>& items) {
  std::string out;
  for (size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out += i + 1 == items.size() ? " and " : ", ";
    out += "'" + items[i] + "'";
  }
  return out;
}

}  // namespace kse
