// The text of every file a run read, so diagnostics can quote the offending line.
#pragma once

#include <map>
#include <string>

#include "model/diagnostics.h"

namespace kse {

/// File name (as shown in diagnostics) -> contents.
class SourceFiles {
 public:
  void Add(const std::string& name, std::string contents) { files_[name] = std::move(contents); }
  const std::string* Find(const std::string& name) const;
  /// The 1-based line `line` of `name` without its newline, or "" when unknown.
  std::string Line(const std::string& name, int line) const;

 private:
  std::map<std::string, std::string> files_;
};

/// Renders `file:line:col: severity: message`, the source line and a caret, then the notes.
std::string RenderDiagnostic(const Diagnostic& diagnostic, const SourceFiles& sources);

/// Renders all diagnostics of `sink` in order.
std::string RenderDiagnostics(const DiagnosticSink& sink, const SourceFiles& sources);

}  // namespace kse
