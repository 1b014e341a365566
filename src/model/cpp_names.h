// What may become a C++ identifier in generated code: syntax, keywords and reserved names.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace kse {

/// True for [A-Za-z_][A-Za-z0-9_]* (ASCII only: no universal character names).
bool IsCppIdentifierSyntax(std::string_view name);

/// True for a C++17/20 keyword or alternative token (`and`, `not`, ...).
bool IsCppKeyword(std::string_view name);

/// True for a name the implementation reserves: `_X...`, anything with `__`, or a well-known
/// macro or global that generated code must not shadow (`assert`, `errno`, `main`, `NULL`, ...).
bool IsReservedCppName(std::string_view name);

/// Why `name` cannot be a generated identifier ("" when it can); e.g. "'class' is a C++ keyword".
std::string CppIdentifierProblem(std::string_view name);

/// Levenshtein distance, for "did you mean" suggestions.
int EditDistance(std::string_view a, std::string_view b);

/// The candidate closest to `word` when it is close enough to suggest (distance <= max(1, len/3)),
/// else "". Ties go to the first candidate.
std::string ClosestName(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace kse
