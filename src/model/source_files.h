// The text of every file a run read, so diagnostics can quote the offending line.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "model/diagnostics.h"

namespace kse {

/// File name (as shown in diagnostics) -> contents, with where each line starts.
class SourceFiles {
 public:
  /// Stores `contents` and indexes its line starts (one pass over the text, once per file).
  void Add(const std::string& name, std::string contents);
  const std::string* Find(const std::string& name) const;
  /// The 1-based line `line` of `name` without its newline, or "" when unknown. Constant time: a
  /// file with a diagnostic on each of its 100 000 lines is rendered in linear time.
  std::string Line(const std::string& name, int line) const;
  /// Line() without the copy; valid while the file is not added again.
  std::string_view LineView(const std::string& name, int line) const;

 private:
  struct File {
    std::string text;
    std::vector<size_t> line_starts;  // offset of each line's first byte; [0] = 0
  };
  std::map<std::string, File> files_;
};

/// Renders `file:line:col: severity: message`, the source line and a caret, then the notes.
std::string RenderDiagnostic(const Diagnostic& diagnostic, const SourceFiles& sources);

/// Renders all diagnostics of `sink` in order.
std::string RenderDiagnostics(const DiagnosticSink& sink, const SourceFiles& sources);

}  // namespace kse
