// What may become a C++ identifier in generated code: syntax, keywords and reserved names.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "model/suggest.h"

namespace kse {

/// True for [A-Za-z_][A-Za-z0-9_]* (ASCII only: no universal character names).
bool IsCppIdentifierSyntax(std::string_view name);

/// True for a C++17/20 keyword or alternative token (`and`, `not`, ...).
bool IsCppKeyword(std::string_view name);

/// True for a macro a generated translation unit may see: one g++ or clang++ predefines (`unix`,
/// `linux`, `i386`, ...) or one the C++ standard library or the kse runtime defines (`SIZE_MAX`,
/// `EOF`, `NULL`, `errno`, `assert`, ...). The list is made by tools/list-cpp-macros.
bool IsCppMacroName(std::string_view name);

/// True for a name C++ or generated code reserves: a leading `_`, anything with `__`, or a name
/// generated code uses where a model name would shadow it (`std`, `kse`, `bb`, `Blackboard`, `main`).
bool IsReservedCppName(std::string_view name);

/// Why `name` cannot be a generated identifier ("" when it can); e.g. "'class' is a C++ keyword".
/// The one rule for every name a model gives (behavior, variables, events, timers, roles,
/// activities, its types' members): `kse check` and the C++ emitter both apply it.
std::string CppIdentifierProblem(std::string_view name);

/// True for a name the headers of generated code declare in the global namespace (`snprintf`,
/// `tm`, `size_t`, ...; tools/list-cpp-names made the list): a namespace cannot take it.
bool IsCppGlobalName(std::string_view name);

/// CppIdentifierProblem, then IsCppGlobalName: the problem of a behavior name, which names the
/// generated code's namespace in the global one ("" when it can).
std::string CppNamespaceProblem(std::string_view name);

/// The accessors the C++ emitter generates for a model variable `x`: getVar_x() and setVar_x().
inline constexpr std::string_view kGetterPrefix = "getVar_";
inline constexpr std::string_view kSetterPrefix = "setVar_";

/// Levenshtein distance, for "did you mean" suggestions.
int EditDistance(std::string_view a, std::string_view b);

// ClosestName, the one "did you mean" rule, is in model/suggest.h (included above for its callers).

}  // namespace kse
