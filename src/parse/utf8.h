// UTF-8 helpers for the parsers: validation before ANTLR sees a line, and byte columns of code points.
#pragma once

#include <string>
#include <vector>

namespace kse {

/// Byte index of the first byte that is not part of valid UTF-8 (strict: no overlong forms,
/// surrogates or code points above U+10FFFF), or -1 when `text` is valid.
int FirstInvalidUtf8Byte(const std::string& text);

/// For valid UTF-8: the byte offset of each code point, plus one entry for the end of `text`.
std::vector<int> CodePointOffsets(const std::string& text);

/// How a message quotes one character: 'x' when printable, otherwise U+0000 or byte 0xFF.
std::string DescribeCharacter(const std::string& utf8_character);

}  // namespace kse
