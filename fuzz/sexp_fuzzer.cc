// Fuzz target: any bytes as one SimSpark server message -> SexpDocument (a walk over every node), then
// the PerceptionParser the agent runs on each message.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz/fuzz_checks.h"
#include "simspark/perception.h"
#include "simspark/sexp.h"

namespace {

/// Visits every node below `list` with the accessors the perception parser uses; checks the tree
/// stays inside the text.
void Walk(const kse::simspark::SexpDocument& doc, std::int32_t list, int depth) {
  if (depth > kse::simspark::SexpDocument::kMaxDepth + 1) kse::fuzz::Fail("sexp tree deeper than kMaxDepth");
  const int count = doc.Count(list);
  (void)doc.Head(list);
  (void)doc.FindChild(list, "See");
  for (std::int32_t i = doc.First(list), k = 0; i >= 0; i = doc.Next(i), ++k) {
    if (doc.At(list, k) != i) kse::fuzz::Fail("At() disagrees with First()/Next()");
    const kse::simspark::SexpNode& n = doc.node(i);
    if (std::size_t{n.begin} + n.size > doc.text().size()) kse::fuzz::Fail("a node ends after the text");
    const std::string_view text = doc.Text(i);
    double number = 0;
    int integer = 0;
    if (doc.IsAtom(i)) {
      (void)kse::simspark::ParseNumber(text, &number);
      (void)kse::simspark::ParseInt(text, &integer);
    } else {
      Walk(doc, i, depth + 1);
    }
    if (k >= count) kse::fuzz::Fail("Count() is smaller than the children");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  kse::simspark::SexpDocument doc;
  if (doc.Parse(text)) {
    Walk(doc, kse::simspark::SexpDocument::kRoot, 0);
  } else if (doc.error().empty() || doc.error_offset() > text.size()) {
    kse::fuzz::Fail("a failed parse without a message or with an offset past the text");
  }
  kse::simspark::PerceptionParser parser;
  kse::simspark::Perception perception;
  std::string error;
  if (!parser.Parse(text, &perception, &error) && error.empty()) kse::fuzz::Fail("perception failed without a message");
  return 0;
}
