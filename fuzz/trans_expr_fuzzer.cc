// Fuzz target: any bytes as a transition expression -> ParseTransExpr; what parses must print and reparse alike.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz/fuzz_checks.h"
#include "parse/trans_expr_parser.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const kse::SourceRange start{"fuzz.expr", {1, 1}, {1, 1}};
  kse::DiagnosticSink sink;
  const std::optional<kse::TransExpr> expr = kse::ParseTransExpr(text, start, sink);
  kse::fuzz::CheckDiagnostics(sink, "fuzz.expr", text);
  if (!expr) return 0;
  // FormatTransExpr is how kse quotes expressions back to the user: it must be a valid
  // expression with the same meaning, so printing it again gives the same text.
  const std::string printed = kse::FormatTransExpr(*expr);
  kse::DiagnosticSink again;
  const std::optional<kse::TransExpr> reparsed = kse::ParseTransExpr(printed, start, again);
  if (!reparsed) kse::fuzz::Fail("'" + printed + "' (printed from '" + text + "') does not parse");
  if (kse::FormatTransExpr(*reparsed) != printed) {
    kse::fuzz::Fail("'" + printed + "' reprints as '" + kse::FormatTransExpr(*reparsed) + "'");
  }
  return 0;
}
