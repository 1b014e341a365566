// C++ names and literals from model text: validated identifiers, escaped strings, safe comments.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "model/diagnostics.h"
#include "model/profile.h"
#include "model/statechart.h"

namespace kse {

/// Turns model names into C++ for one profile (its file suffixes and reserved words).
/// Model names are never mangled into something else: a name that cannot be a C++ identifier is
/// reported, so the generated code uses exactly the names the user wrote.
class Namer {
 public:
  explicit Namer(const Profile& profile);

  /// Why `name` cannot be an identifier in generated code ("" when it can).
  std::string Problem(std::string_view name) const;
  /// Reports `what 'name' ...` at `at` when `name` cannot be an identifier; returns true when it can.
  bool Check(std::string_view name, const SourceRange& at, const std::string& what, DiagnosticSink& sink) const;

  std::string HeaderFile(std::string_view base) const { return std::string(base) + header_suffix_; }
  std::string SourceFile(std::string_view base) const { return std::string(base) + source_suffix_; }

  /// A C++ string literal with the bytes of `text`: `"a\"b"`. Quotes, backslashes, control and
  /// non-ASCII bytes are escaped (octal), `?` is escaped so no trigraph can form.
  static std::string StringLiteral(std::string_view text);
  /// `text` made safe for one `//` comment line: newlines and other control bytes become spaces,
  /// a trailing backslash (line splice) is dropped.
  static std::string CommentText(std::string_view text);
  /// A positional Gaia label as identifier text: "0.3.2" -> "0_3_2".
  static std::string LabelPart(std::string_view label);
  /// One readable, unique identifier per state, for the generated code's enumerators and functions:
  /// the shortest tail of the state's path that no other state shares, each name's characters other
  /// than letters and digits as one `_`, the first letter upper case ("Move/turnLeft" -> "TurnLeft",
  /// "Move/start" -> "Move_start", "(Play|NoPlay)" -> "Play_NoPlay"); the root is the model's name.
  /// A tail that still collides (or is one of `taken`, or starts with one of `taken_prefixes`) gets
  /// `_` and the state's id. Deterministic: it depends on the tree alone.
  static std::vector<std::string> StateNames(const Statechart& chart, const std::vector<std::string>& taken,
                                             const std::vector<std::string>& taken_prefixes);

 private:
  std::string header_suffix_;
  std::string source_suffix_;
  std::vector<std::string> reserved_;
};

}  // namespace kse
