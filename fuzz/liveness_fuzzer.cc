// Fuzz target: any bytes as a `.live` file -> ParseLiveness; a clean parse goes on through Gaia and the verifier.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz/fuzz_checks.h"
#include "model/statechart_printer.h"
#include "model/statechart_verifier.h"
#include "parse/liveness_parser.h"
#include "transform/gaia_pass.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  kse::DiagnosticSink sink;
  const kse::LivenessAst ast = kse::ParseLiveness(text, "fuzz.live", sink);
  if (!sink.has_errors()) {
    const std::optional<kse::Statechart> chart = kse::RunGaiaPass(ast, sink);
    // The Gaia pass must only build charts the verifier accepts.
    if (chart && !kse::VerifyStatechart(*chart, sink)) kse::fuzz::Fail("the Gaia pass built an invalid chart");
    if (chart) (void)kse::PrintStatechart(*chart);
  }
  kse::fuzz::CheckDiagnostics(sink, "fuzz.live", text);
  return 0;
}
