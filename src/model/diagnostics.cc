// DiagnosticSink: an ordered list of diagnostics with counts.
#include "model/diagnostics.h"

#include <utility>

namespace kse {

void DiagnosticSink::Report(Diagnostic diagnostic) {
  if (diagnostic.severity == Severity::kError) ++errors_;
  if (diagnostic.severity == Severity::kWarning) ++warnings_;
  diagnostics_.push_back(std::move(diagnostic));
}

void DiagnosticSink::Error(const SourceRange& range, std::string message) {
  Report(Diagnostic{Severity::kError, range, std::move(message), {}});
}

void DiagnosticSink::Warning(const SourceRange& range, std::string message) {
  Report(Diagnostic{Severity::kWarning, range, std::move(message), {}});
}

void DiagnosticSink::PromoteWarnings() {
  for (Diagnostic& d : diagnostics_) {
    if (d.severity == Severity::kWarning) d.severity = Severity::kError;
  }
  errors_ += warnings_;
  warnings_ = 0;
}

}  // namespace kse
