// Golden case files for text-in/text-out tests: cases split by `-----`, input and expectation by `==>`.
//
//   # name: sequence of three activities      <- optional; names the test
//   s = a.b.c                                 <- input (everything before `==>`)
//   ==>
//   chart s                                   <- expected output (everything after `==>`)
//   -----
//
// KSE_UPDATE_GOLDENS=1 rewrites the expected parts with what the code produced.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace kse::testing {

struct Case {
  std::string file;  // path of the case file
  int index = 0;     // 0-based position in the file
  std::string name;  // from `# name:`, else "case<index>"
  std::string input;
  std::string expected;
};

/// Reads every case of `path` (aborts the test program with a message when the file is missing).
std::vector<Case> LoadCases(const std::string& path);

/// A test identifier for gtest: the file's stem and the case name, [A-Za-z0-9_] only.
std::string CaseTestName(const Case& c);

/// Compares `actual` with the case's expectation. On mismatch returns a line diff; when
/// KSE_UPDATE_GOLDENS=1 is set, rewrites the case in its file instead and returns "".
std::string CheckCase(const Case& c, const std::string& actual);

/// Reads a whole file ("" when missing).
std::string ReadFile(const std::string& path);

/// Compares `actual` with the golden file `path` the same way (diff or rewrite).
std::string CheckGoldenFile(const std::string& path, const std::string& actual);

}  // namespace kse::testing
