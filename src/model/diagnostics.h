// Diagnostics are collected by every stage into one sink; only the CLI renders them.
#pragma once

#include <string>
#include <vector>

#include "model/source_location.h"

namespace kse {

enum class Severity { kError, kWarning, kNote };

/// One message about the model, with the span it is about and optional notes.
struct Diagnostic {
  Severity severity = Severity::kError;
  SourceRange range;
  std::string message;  // lower-case start, no final period
  std::vector<Diagnostic> notes;
};

/// Collects diagnostics in the order they are reported. The counts are kept as they are reported:
/// stages ask for them after each step, so they must not cost a pass over 100 000 diagnostics.
class DiagnosticSink {
 public:
  void Report(Diagnostic diagnostic);
  void Error(const SourceRange& range, std::string message);
  void Warning(const SourceRange& range, std::string message);

  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }
  int error_count() const { return errors_; }
  int warning_count() const { return warnings_; }
  bool has_errors() const { return error_count() > 0; }
  /// Turns every warning into an error (`--werror`).
  void PromoteWarnings();

 private:
  std::vector<Diagnostic> diagnostics_;
  int errors_ = 0;
  int warnings_ = 0;
};

}  // namespace kse
