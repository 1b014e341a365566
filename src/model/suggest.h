// "did you mean" suggestions from edit distance, for every diagnostic that names an unknown thing.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace kse {

/// "; did you mean 'x'?" for the closest candidate within distance 1 for words of up to 3
/// characters, else max(2, |word|/3) (first wins ties), or "" when none is close.
std::string DidYouMean(std::string_view word, const std::vector<std::string>& candidates);

/// "'a', 'b' and 'c'" (candidates in the given order).
std::string QuotedList(const std::vector<std::string>& items);

}  // namespace kse
