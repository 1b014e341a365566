// Strict UTF-8 decoding for diagnostics and column mapping.
#include "parse/utf8.h"

#include <cstdio>

namespace kse {
namespace {

/// Length of the valid sequence starting at `i`, or 0 when it is invalid.
int SequenceLength(const std::string& s, size_t i, unsigned* code_point) {
  const unsigned char b0 = static_cast<unsigned char>(s[i]);
  if (b0 < 0x80) {
    *code_point = b0;
    return 1;
  }
  int length = 0;
  unsigned cp = 0;
  unsigned min = 0;
  if ((b0 & 0xE0) == 0xC0) {
    length = 2, cp = b0 & 0x1Fu, min = 0x80;
  } else if ((b0 & 0xF0) == 0xE0) {
    length = 3, cp = b0 & 0x0Fu, min = 0x800;
  } else if ((b0 & 0xF8) == 0xF0) {
    length = 4, cp = b0 & 0x07u, min = 0x10000;
  } else {
    return 0;
  }
  if (i + static_cast<size_t>(length) > s.size()) return 0;
  for (int k = 1; k < length; ++k) {
    const unsigned char b = static_cast<unsigned char>(s[i + static_cast<size_t>(k)]);
    if ((b & 0xC0) != 0x80) return 0;
    cp = (cp << 6) | (b & 0x3Fu);
  }
  if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return 0;
  *code_point = cp;
  return length;
}

}  // namespace

int FirstInvalidUtf8Byte(const std::string& text) {
  size_t i = 0;
  while (i < text.size()) {
    unsigned cp = 0;
    const int n = SequenceLength(text, i, &cp);
    if (n == 0) return static_cast<int>(i);
    i += static_cast<size_t>(n);
  }
  return -1;
}

std::vector<int> CodePointOffsets(const std::string& text) {
  std::vector<int> offsets;
  size_t i = 0;
  while (i < text.size()) {
    offsets.push_back(static_cast<int>(i));
    unsigned cp = 0;
    const int n = SequenceLength(text, i, &cp);
    i += static_cast<size_t>(n == 0 ? 1 : n);
  }
  offsets.push_back(static_cast<int>(text.size()));
  return offsets;
}

std::string DescribeCharacter(const std::string& c) {
  char buffer[16];
  if (c.empty()) return "end of line";
  unsigned cp = 0;
  if (SequenceLength(c, 0, &cp) == 0) {
    std::snprintf(buffer, sizeof buffer, "byte 0x%02X", static_cast<unsigned>(static_cast<unsigned char>(c[0])));
    return buffer;
  }
  if (cp < 0x20 || cp == 0x7F || (cp >= 0x80 && cp < 0xA0)) {
    std::snprintf(buffer, sizeof buffer, "U+%04X", cp);
    return buffer;
  }
  return "'" + c + "'";
}

}  // namespace kse
