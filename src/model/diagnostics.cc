// DiagnosticSink: an ordered list of diagnostics with counts.
#include "model/diagnostics.h"

#include <algorithm>
#include <utility>

namespace kse {

void DiagnosticSink::Report(Diagnostic diagnostic) { diagnostics_.push_back(std::move(diagnostic)); }

void DiagnosticSink::Error(const SourceRange& range, std::string message) {
  Report(Diagnostic{Severity::kError, range, std::move(message), {}});
}

void DiagnosticSink::Warning(const SourceRange& range, std::string message) {
  Report(Diagnostic{Severity::kWarning, range, std::move(message), {}});
}

int DiagnosticSink::error_count() const {
  return static_cast<int>(std::count_if(diagnostics_.begin(), diagnostics_.end(),
                                        [](const Diagnostic& d) { return d.severity == Severity::kError; }));
}

int DiagnosticSink::warning_count() const {
  return static_cast<int>(std::count_if(diagnostics_.begin(), diagnostics_.end(),
                                        [](const Diagnostic& d) { return d.severity == Severity::kWarning; }));
}

void DiagnosticSink::PromoteWarnings() {
  for (Diagnostic& d : diagnostics_) {
    if (d.severity == Severity::kWarning) d.severity = Severity::kError;
  }
}

}  // namespace kse
