// C++ names and literals from model text: validated identifiers, escaped strings, safe comments.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "model/diagnostics.h"
#include "model/profile.h"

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

 private:
  std::string header_suffix_;
  std::string source_suffix_;
  std::vector<std::string> reserved_;
};

}  // namespace kse
