// Where a piece of model text came from: a file and a 1-based line/column range.
#pragma once

#include <string>

namespace kse {

/// A 1-based position in a source file; line 0 means "unknown".
struct SourceLocation {
  int line = 0;
  int column = 0;
};

/// A half-open span [begin, end) of one file, named relative to the model root.
struct SourceRange {
  std::string file;
  SourceLocation begin;
  SourceLocation end;

  bool known() const { return begin.line > 0; }
};

}  // namespace kse
