// UTF-8 helpers the liveness facade relies on: strict validation and byte columns of code points.
#include "parse/utf8.h"

#include <gtest/gtest.h>

namespace kse {
namespace {

TEST(Utf8, AcceptsAsciiAndMultiByteCharacters) {
  EXPECT_EQ(FirstInvalidUtf8Byte("a = xω"), -1);
  EXPECT_EQ(FirstInvalidUtf8Byte("\xF0\x9F\x98\x80"), -1);  // U+1F600
}

TEST(Utf8, RejectsStrayOverlongSurrogateAndTruncatedSequences) {
  EXPECT_EQ(FirstInvalidUtf8Byte("ab\xFF"), 2);
  EXPECT_EQ(FirstInvalidUtf8Byte("\xC0\xAF"), 0);          // overlong '/'
  EXPECT_EQ(FirstInvalidUtf8Byte("x\xED\xA0\x80"), 1);     // surrogate U+D800
  EXPECT_EQ(FirstInvalidUtf8Byte("xy\xE2\x82"), 2);        // truncated
  EXPECT_EQ(FirstInvalidUtf8Byte("\xF4\x90\x80\x80"), 0);  // above U+10FFFF
}

TEST(Utf8, CodePointOffsetsAreByteOffsetsPlusTheEnd) {
  const std::vector<int> expected{0, 1, 3, 4};
  EXPECT_EQ(CodePointOffsets("aωb"), expected);
}

TEST(Utf8, DescribeCharacterQuotesPrintablesAndNamesTheRest) {
  EXPECT_EQ(DescribeCharacter("$"), "'$'");
  EXPECT_EQ(DescribeCharacter("ω"), "'ω'");
  EXPECT_EQ(DescribeCharacter(std::string(1, '\0')), "U+0000");
  EXPECT_EQ(DescribeCharacter("\xFF"), "byte 0xFF");
}

}  // namespace
}  // namespace kse
