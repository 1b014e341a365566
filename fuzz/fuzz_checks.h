// Invariants every fuzz target checks on what a stage reported: a broken one aborts, so libFuzzer records it.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>

#include "model/diagnostics.h"
#include "model/source_files.h"

namespace kse::fuzz {

/// Aborts with a message (libFuzzer saves the input as a crash).
[[noreturn]] inline void Fail(const std::string& what) {
  std::fprintf(stderr, "kse fuzz invariant broken: %s\n", what.c_str());
  std::abort();
}

/// Every diagnostic about `file` has a message and points at a line the text has (or one past the
/// last, for "found end of file"); rendering never throws.
inline void CheckDiagnostics(const DiagnosticSink& sink, const std::string& file, const std::string& text) {
  int lines = 1;
  for (char c : text) lines += c == '\n' ? 1 : 0;
  for (const Diagnostic& d : sink.diagnostics()) {
    if (d.message.empty()) Fail("a diagnostic without a message");
    if (d.range.file != file || !d.range.known()) continue;
    if (d.range.begin.line > lines || d.range.begin.column < 1) {
      Fail("diagnostic '" + d.message + "' at " + std::to_string(d.range.begin.line) + ":" +
           std::to_string(d.range.begin.column) + " is outside the " + std::to_string(lines) + "-line input");
    }
  }
  SourceFiles sources;
  sources.Add(file, text);
  (void)RenderDiagnostics(sink, sources);
}

}  // namespace kse::fuzz
