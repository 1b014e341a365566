// "did you mean" suggestions from edit distance, for every diagnostic that names an unknown thing.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace kse {

/// The candidate closest to `word` by edit distance when it is close enough to suggest: within 1
/// for words of up to 3 characters, else max(2, |word|/3) (first wins ties; `word` itself never),
/// or "". Every "did you mean" of kse uses this one rule.
std::string ClosestName(std::string_view word, const std::vector<std::string>& candidates);

/// "; did you mean 'x'?" for ClosestName(word, candidates), or "" when there is none.
std::string DidYouMean(std::string_view word, const std::vector<std::string>& candidates);

/// "'a', 'b' and 'c'" (candidates in the given order).
std::string QuotedList(const std::vector<std::string>& items);

}  // namespace kse
