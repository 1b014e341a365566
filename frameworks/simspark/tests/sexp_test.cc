// Tests of the flat S-expression parser: structure, numbers, and errors on bad input.
#include "simspark/sexp.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "recorded.h"

namespace kse::simspark {
namespace {

TEST(Sexp, ParsesNestedListsIntoAFlatTree) {
  SexpDocument doc;
  ASSERT_TRUE(doc.Parse("(time (now 16.26))(HJ (n hj1) (ax -0.00))"));
  std::int32_t time = doc.First(SexpDocument::kRoot);
  EXPECT_EQ(doc.Head(time), "time");
  std::int32_t now = doc.FindChild(time, "now");
  EXPECT_EQ(doc.Text(doc.At(now, 1)), "16.26");
  std::int32_t hj = doc.Next(time);
  EXPECT_EQ(doc.Head(hj), "HJ");
  EXPECT_EQ(doc.Count(hj), 3);
  EXPECT_EQ(doc.Text(hj), "(HJ (n hj1) (ax -0.00))");
  EXPECT_EQ(doc.Next(hj), -1);
}

TEST(Sexp, AcceptsAnEmptyListAndEmptyInput) {
  SexpDocument doc;
  ASSERT_TRUE(doc.Parse("(See )"));
  EXPECT_EQ(doc.Count(doc.First(SexpDocument::kRoot)), 1);
  ASSERT_TRUE(doc.Parse(""));
  EXPECT_EQ(doc.First(SexpDocument::kRoot), -1);
}

TEST(Sexp, ReportsUnbalancedParenthesesWithTheirOffset) {
  SexpDocument doc;
  EXPECT_FALSE(doc.Parse("(time (now 1.0)"));
  EXPECT_EQ(doc.error(), "unterminated list (missing ')')");
  EXPECT_EQ(doc.error_offset(), 15u);
  EXPECT_FALSE(doc.Parse("(a))"));
  EXPECT_EQ(doc.error(), "unexpected ')'");
  EXPECT_EQ(doc.error_offset(), 3u);
}

TEST(Sexp, RejectsControlAndNonAsciiBytes) {
  SexpDocument doc;
  EXPECT_FALSE(doc.Parse(std::string("(a \0 b)", 7)));
  EXPECT_EQ(doc.error(), "unexpected byte 0");
  EXPECT_FALSE(doc.Parse("(a \xff)"));
  EXPECT_EQ(doc.error(), "unexpected byte 255");
}

TEST(Sexp, BoundsTheNestingDepth) {
  SexpDocument doc;
  std::string ok = std::string(32, '(') + std::string(32, ')');
  EXPECT_TRUE(doc.Parse(ok));
  std::string deep = std::string(10000, '(') + std::string(10000, ')');
  EXPECT_FALSE(doc.Parse(deep));
  EXPECT_EQ(doc.error(), "nesting deeper than 32 levels");
}

TEST(Sexp, NeverCrashesOnAnyPrefixOfARealMessage) {
  auto lines = testing::LoadRecorded("handshake.txt");
  ASSERT_FALSE(lines.empty());
  SexpDocument doc;
  const std::string& line = lines[0];
  int ok = 0;
  for (std::size_t n = 0; n <= line.size(); ++n) {
    if (doc.Parse(std::string_view(line).substr(0, n))) ++ok;
  }
  // Only prefixes ending right after a top-level expression are complete.
  EXPECT_GT(ok, 1);
  EXPECT_LT(ok, 40);
  EXPECT_TRUE(doc.Parse(line));
}

TEST(Sexp, NeverCrashesOnPseudoRandomGarbage) {
  std::uint32_t state = 12345;
  SexpDocument doc;
  std::string text;
  for (int round = 0; round < 2000; ++round) {
    text.clear();
    for (int k = 0; k < 64; ++k) {
      state = state * 1664525u + 1013904223u;
      static constexpr char kBytes[] = "(() )ab1.-\0\xff";
      text.push_back(kBytes[(state >> 24) % (sizeof kBytes)]);
    }
    if (!doc.Parse(text)) {
      EXPECT_FALSE(doc.error().empty());
    }
  }
}

TEST(Sexp, ParsesTheNumberFormatsTheServerPrints) {
  double v = 1;
  EXPECT_TRUE(ParseNumber("-0.00", &v));
  EXPECT_EQ(v, 0.0);
  EXPECT_TRUE(std::signbit(v));
  EXPECT_TRUE(ParseNumber("22.59", &v));
  EXPECT_DOUBLE_EQ(v, 22.59);
  EXPECT_TRUE(ParseNumber("-8.74228e-08", &v));
  EXPECT_DOUBLE_EQ(v, -8.74228e-08);
  EXPECT_TRUE(ParseNumber("30", &v));
  EXPECT_EQ(v, 30.0);
  EXPECT_FALSE(ParseNumber("1.0x", &v));
  EXPECT_FALSE(ParseNumber("", &v));
  EXPECT_FALSE(ParseNumber("nanny", &v));
  int i = 0;
  EXPECT_TRUE(ParseInt("11", &i));
  EXPECT_EQ(i, 11);
  EXPECT_FALSE(ParseInt("99999999999", &i));
  EXPECT_FALSE(ParseInt("1.5", &i));
}

TEST(Sexp, ParsesTheMonitorHeader) {
  auto lines = testing::LoadRecorded("monitor-header.txt");
  ASSERT_EQ(lines.size(), 1u);
  SexpDocument doc;
  ASSERT_TRUE(doc.Parse(lines[0])) << doc.error();
  EXPECT_EQ(doc.Count(SexpDocument::kRoot), 3);
  std::int32_t header = doc.First(SexpDocument::kRoot);
  double length = 0;
  ASSERT_TRUE(ParseNumber(doc.Text(doc.At(doc.FindChild(header, "FieldLength"), 1)), &length));
  EXPECT_EQ(length, 30.0);
}

}  // namespace
}  // namespace kse::simspark
