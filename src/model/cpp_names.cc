// Identifier checks shared by the profile reader, the annotations checks and the C++ namer.
#include "model/cpp_names.h"

#include <algorithm>
#include <cctype>
#include <iterator>

namespace kse {
namespace {

// C++20 keywords and alternative tokens.
constexpr std::string_view kKeywords[] = {
    "alignas",   "alignof",      "and",          "and_eq",    "asm",          "auto",
    "bitand",    "bitor",        "bool",         "break",     "case",         "catch",
    "char",      "char16_t",     "char32_t",     "char8_t",   "class",        "co_await",
    "co_return", "co_yield",     "compl",        "concept",   "const",        "const_cast",
    "consteval", "constexpr",    "constinit",    "continue",  "decltype",     "default",
    "delete",    "do",           "double",       "dynamic_cast", "else",      "enum",
    "explicit",  "export",       "extern",       "false",     "final",        "float",
    "for",       "friend",       "goto",         "if",        "import",       "inline",
    "int",       "long",         "module",       "mutable",   "namespace",    "new",
    "noexcept",  "not",          "not_eq",       "nullptr",   "operator",     "or",
    "or_eq",     "override",     "private",      "protected", "public",       "register",
    "reinterpret_cast", "requires", "return",    "short",     "signed",       "sizeof",
    "static",    "static_assert", "static_cast", "struct",    "switch",       "template",
    "this",      "thread_local", "throw",        "true",      "try",          "typedef",
    "typeid",    "typename",     "union",        "unsigned",  "using",        "virtual",
    "void",      "volatile",     "wchar_t",      "while",     "xor",          "xor_eq",
    "_Pragma"};

// Macros every generated translation unit may see (tools/list-cpp-macros made the list): the C++
// standard library's and the runtime's, and those g++ and clang++ predefine on this platform.
constexpr std::string_view kHeaderMacros[] = {
#include "model/cpp_macro_names.inc"
};

// Names the same headers declare in the global namespace (tools/list-cpp-names).
constexpr std::string_view kGlobalNames[] = {
#include "model/cpp_global_names.inc"
};

// Macros g++ and clang++ predefine on other targets under -std=gnu++17 (found with
// `clang++ --target=T -std=gnu++17 -dM -E -x c++ /dev/null` for i386, mips, sparc, m68k, Solaris,
// MinGW and others; names with a leading '_' are rejected as reserved anyway). `unix` and `linux`
// are in kHeaderMacros too; a behavior compiled elsewhere must not break on them either.
constexpr std::string_view kTargetMacros[] = {"MIPSEB", "MIPSEL", "WIN32", "WIN64", "WINNT", "i386",
                                              "linux", "mc68000", "mips", "sparc", "sun", "unix"};

// Names generated code declares or uses unqualified where a model name could shadow them.
constexpr std::string_view kGeneratedNames[] = {
    "Behavior", "Blackboard", "activities", "bb", "kse", "main", "std"};

}  // namespace

bool IsCppIdentifierSyntax(std::string_view name) {
  if (name.empty()) return false;
  const auto c0 = static_cast<unsigned char>(name[0]);
  if (!(std::isalpha(c0) || c0 == '_') || c0 >= 0x80) return false;
  return std::all_of(name.begin(), name.end(), [](char ch) {
    const auto c = static_cast<unsigned char>(ch);
    return c < 0x80 && (std::isalnum(c) || c == '_');
  });
}

bool IsCppKeyword(std::string_view name) {
  return std::find(std::begin(kKeywords), std::end(kKeywords), name) != std::end(kKeywords);
}

bool IsCppMacroName(std::string_view name) {
  return std::binary_search(std::begin(kHeaderMacros), std::end(kHeaderMacros), name) ||
         std::find(std::begin(kTargetMacros), std::end(kTargetMacros), name) != std::end(kTargetMacros);
}

bool IsReservedCppName(std::string_view name) {
  // C++ reserves `_X...` and `__` everywhere and `_x...` at global scope; compilers and libraries
  // define macros of all three forms (`_mips`, `_cdecl`), so no model name starts with '_'.
  if (!name.empty() && name[0] == '_') return true;
  if (name.find("__") != std::string_view::npos) return true;
  return std::find(std::begin(kGeneratedNames), std::end(kGeneratedNames), name) != std::end(kGeneratedNames);
}

std::string CppIdentifierProblem(std::string_view name) {
  const std::string quoted = "'" + std::string(name) + "'";
  if (!IsCppIdentifierSyntax(name)) return quoted + " is not a C++ identifier (letters, digits and '_', not starting with a digit)";
  if (IsCppKeyword(name)) return quoted + " is a C++ keyword";
  if (IsCppMacroName(name)) return quoted + " is a macro of the C++ compiler or standard library";
  if (IsReservedCppName(name)) return quoted + " is a reserved name in generated C++";
  return "";
}

bool IsCppGlobalName(std::string_view name) {
  return std::binary_search(std::begin(kGlobalNames), std::end(kGlobalNames), name);
}

std::string CppNamespaceProblem(std::string_view name) {
  std::string problem = CppIdentifierProblem(name);
  if (problem.empty() && IsCppGlobalName(name)) {
    problem = "'" + std::string(name) + "' is declared in the global namespace by the C++ standard library";
  }
  return problem;
}

int EditDistance(std::string_view a, std::string_view b) {
  std::vector<int> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = static_cast<int>(j);
  for (size_t i = 1; i <= a.size(); ++i) {
    int diagonal = row[0];
    row[0] = static_cast<int>(i);
    for (size_t j = 1; j <= b.size(); ++j) {
      const int above = row[j];
      const int cost = a[i - 1] == b[j - 1] ? 0 : 1;
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + cost});
      diagonal = above;
    }
  }
  return row[b.size()];
}

}  // namespace kse
