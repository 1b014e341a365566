// Expressions at the parser's limits compile with g++ and clang++, and integer division by a
// run-time zero is a reported runtime error with a defined result, never SIGFPE (generated hosts).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "shell.h"

namespace {

namespace fs = std::filesystem;
using kse::testing::ReadFile;
using kse::testing::Shell;
using kse::testing::WriteFile;

// parse/trans_expr_parser.cc: 8192 characters, 64 nested brackets ('[' included), 256 '!' and '-'.
constexpr size_t kMaxLength = 8192;
constexpr int kMaxNesting = 64;
constexpr int kMaxUnary = 256;

/// `first` then `rest` repeated while "[...]" stays within the parser's length.
std::string Chain(const std::string& first, const std::string& rest, const std::string& tail = "") {
  std::string out = first;
  while (out.size() + rest.size() + tail.size() + 2 <= kMaxLength) out += rest;
  return out + tail;
}

/// A model `name` = s0 . s1 . ... with one guard per transition, in `dir`.
void WriteModel(const fs::path& dir, const std::string& name, const std::string& variables,
                const std::vector<std::string>& expressions) {
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string live = name + " = ";
  for (size_t i = 0; i < expressions.size(); ++i) live += (i > 0 ? " . s" : "s") + std::to_string(i);
  WriteFile(dir / (name + ".live"), live + "\n");
  std::string yaml = "variables:\n" + variables + "transitions:\n";
  for (size_t i = 0; i < expressions.size(); ++i) {
    const std::string target = i + 1 < expressions.size() ? "s" + std::to_string(i + 1) : "end";
    yaml += "  \"s" + std::to_string(i) + " -> " + target + "\": \"" + expressions[i] + "\"\n";
  }
  WriteFile(dir / (name + ".kse.yaml"), yaml);
}

std::string Build(const fs::path& dir, const std::string& name) {
  const fs::path log = dir / "build.log";
  const int rc = Shell(std::string(KSE_BIN) + " build -o " + (dir / "out").string() + " " + (dir / (name + ".live")).string(), log);
  return rc == 0 ? "" : ReadFile(log);
}

TEST(ExpressionLimits, LongestChainsAndDeepestNestingCompileWithGccAndClang) {
  const fs::path dir = fs::path(KSE_TEST_WORK) / "limits";
  std::string right_nested = "i";  // i - (i - (i - ...)): every level needs its parentheses
  for (int depth = 1; depth < kMaxNesting; ++depth) right_nested = "i - (" + right_nested + ")";
  std::string not_nested = "f";  // !(f && !(g || !(...)))
  for (int depth = 1; depth < kMaxNesting; ++depth) not_nested = "!(" + std::string(depth % 2 ? "f && " : "g || ") + not_nested + ")";
  const std::vector<std::string> expressions = {
      "[" + Chain("f", " || g") + "]",                   // about 1600 terms of one operator
      "[" + Chain("f", " && g || f") + "]",              // alternating precedence
      "[" + Chain("f", " | g & f") + "]",                // the thesis's | and &
      "[" + Chain("i", " + i", " > 0") + "]",            // arithmetic
      "[" + Chain("i", " / j", " > 0") + "]",            // checked division: k.Divisor per term
      "[" + Chain("f", " == g") + "]",                   // comparisons of comparisons
      "[" + Chain("i", " - i", " > 0").substr(0, 0) + std::string(kMaxUnary - 1, '!') + "f]",
      "[" + [] {
        std::string s = "i";
        for (int n = 1; n < kMaxUnary; ++n) s += " - i";  // 255 binary minus (the '-' budget)
        return s;
      }() + " > 0]",
      "[" + [] {
        std::string s;
        for (int n = 0; n < kMaxUnary; ++n) s += "- ";  // 256 unary minus
        return s;
      }() + "i > 0]",
      "[" + right_nested + " > 0 && " + not_nested + "]",
  };
  for (const std::string& e : expressions) ASSERT_LE(e.size(), kMaxLength);
  WriteModel(dir, "limits", "  f: bool\n  g: bool\n  i: int\n  j: int\n", expressions);
  const std::string failure = Build(dir, "limits");
  ASSERT_EQ(failure, "");
  const fs::path out = dir / "out";
  for (const std::string& compiler : {std::string(KSE_CXX), std::string(KSE_CLANGXX)}) {
    if (compiler.empty()) continue;
    const fs::path log = dir / "compile.log";
    const std::string command = compiler + " -std=gnu++17 -fsyntax-only -Wall -Wextra -Wpedantic -Werror -I " +
                                out.string() + " -I " + KSE_RUNTIME_INCLUDE + " " + (out / "limits_behavior.cc").string();
    EXPECT_EQ(Shell(command, log), 0) << compiler << ":\n" << ReadFile(log).substr(0, 3000);
  }
}

TEST(ExpressionLimits, RunTimeZeroDivisorIsAReportedErrorWithADefinedResult) {
  const fs::path dir = fs::path(KSE_TEST_WORK) / "division";
  // Each guard holds only with the defined results of docs/semantics.md; precedence is tested on
  // the way (a C++ grouping other than kse's would make a guard false and stall the chart).
  WriteModel(dir, "division", "  i: {type: int, init: 7}\n  j: {type: int, init: 0}\n  q: {type: int, init: 5}\n",
             {"[i / j == 0 && i % j == 7]/q = i / j + i % j * 2",
              "[q == 14 && !(q < 0) == true && 1 + q * 2 - 3 == 26]/i = -2147483647 - 1; j = -1",
              "[i / j == -2147483647 - 1 && i % j == 0 && (i + 1) / j == 2147483647]",
              ""});
  ASSERT_EQ(Build(dir, "division"), "");
  const fs::path out = dir / "out";
  std::string sources = (out / "division_behavior.cc").string() + " " + (out / "console_main.cc").string();
  for (const auto& entry : fs::directory_iterator(out / "activities")) sources += " " + entry.path().string();
  const fs::path host = dir / "host";
  const fs::path log = dir / "compile.log";
  ASSERT_EQ(Shell(std::string(KSE_CXX) + " -std=gnu++17 -Wall -Wextra -Werror " + KSE_HOST_FLAGS + " -I " + out.string() + " -I " +
                      KSE_RUNTIME_INCLUDE + " " + sources + " " + KSE_RUNTIME_LIB + " -pthread -o " + host.string(),
                  log),
            0)
      << ReadFile(log);
  const fs::path scenario = dir / "steps.scenario";
  WriteFile(scenario, "tick\ntick\ntick\ntick\ntick\ntick\n");
  const fs::path run = dir / "run.log";
  const int rc = Shell(host.string() + " " + scenario.string(), run);
  const std::string text = ReadFile(run);
  EXPECT_EQ(rc, 0) << "the host ended with status " << rc << " (136 = SIGFPE):\n" << text;
  EXPECT_NE(text.find("E600 division by zero in division"), std::string::npos) << text;
  EXPECT_NE(text.find("E601 division overflow in division"), std::string::npos) << text;
  EXPECT_NE(text.find("4: division/end"), std::string::npos) << "a guard computed something else:\n" << text;
}

}  // namespace
