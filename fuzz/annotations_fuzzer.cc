// Fuzz target: any bytes as a NAME.kse.yaml file -> LoadAnnotations (yaml-cpp, keys, expressions).
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz/fuzz_checks.h"
#include "parse/annotations_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  kse::DiagnosticSink sink;
  (void)kse::LoadAnnotations(text, "fuzz.kse.yaml", sink);
  kse::fuzz::CheckDiagnostics(sink, "fuzz.kse.yaml", text);
  return 0;
}
