// Fuzz target: any bytes as a framework profile.yaml -> ParseProfile.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz/fuzz_checks.h"
#include "parse/profile_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  kse::DiagnosticSink sink;
  (void)kse::ParseProfile(text, "fuzz/profile.yaml", "", sink);
  kse::fuzz::CheckDiagnostics(sink, "fuzz/profile.yaml", text);
  return 0;
}
