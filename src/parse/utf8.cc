// Strict UTF-8 decoding for diagnostics and column mapping, on utfcpp (Debian's libutfcpp-dev).
#include "parse/utf8.h"

#include <utf8.h>

#include <cstdio>

namespace kse {
namespace {

/// Length of the valid sequence starting at `i`, or 0 when it is invalid. utfcpp's `next` is
/// strict: it rejects overlong forms, surrogates and code points above U+10FFFF.
int SequenceLength(const std::string& s, size_t i, std::uint32_t* code_point) {
  auto it = s.begin() + static_cast<std::ptrdiff_t>(i);
  const auto begin = it;
  try {
    *code_point = utf8::next(it, s.end());
  } catch (const utf8::exception&) {
    return 0;
  }
  return static_cast<int>(it - begin);
}

}  // namespace

int FirstInvalidUtf8Byte(const std::string& text) {
  const auto bad = utf8::find_invalid(text.begin(), text.end());
  return bad == text.end() ? -1 : static_cast<int>(bad - text.begin());
}

std::vector<int> CodePointOffsets(const std::string& text) {
  std::vector<int> offsets;
  size_t i = 0;
  while (i < text.size()) {
    offsets.push_back(static_cast<int>(i));
    std::uint32_t cp = 0;
    const int n = SequenceLength(text, i, &cp);
    i += static_cast<size_t>(n == 0 ? 1 : n);
  }
  offsets.push_back(static_cast<int>(text.size()));
  return offsets;
}

std::string DescribeCharacter(const std::string& c) {
  char buffer[16];
  if (c.empty()) return "end of line";
  std::uint32_t cp = 0;
  if (SequenceLength(c, 0, &cp) == 0) {
    std::snprintf(buffer, sizeof buffer, "byte 0x%02X", static_cast<unsigned>(static_cast<unsigned char>(c[0])));
    return buffer;
  }
  if (cp < 0x20 || cp == 0x7F || (cp >= 0x80 && cp < 0xA0)) {
    std::snprintf(buffer, sizeof buffer, "U+%04X", static_cast<unsigned>(cp));
    return buffer;
  }
  return "'" + c + "'";
}

}  // namespace kse
