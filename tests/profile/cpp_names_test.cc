// Identifier validation and "did you mean" suggestions.
#include "model/cpp_names.h"

#include <gtest/gtest.h>

namespace kse {
namespace {

TEST(CppNames, AcceptsPlainIdentifiers) {
  EXPECT_EQ(CppIdentifierProblem("turnLeft"), "");
  EXPECT_EQ(CppIdentifierProblem("x_1"), "");
}

TEST(CppNames, RejectsKeywordsAndAlternativeTokens) {
  EXPECT_EQ(CppIdentifierProblem("class"), "'class' is a C++ keyword");
  EXPECT_TRUE(IsCppKeyword("and"));
  EXPECT_TRUE(IsCppKeyword("co_await"));
  EXPECT_FALSE(IsCppKeyword("Class"));
}

TEST(CppNames, RejectsReservedNames) {
  EXPECT_TRUE(IsReservedCppName("_Upper"));
  EXPECT_TRUE(IsReservedCppName("a__b"));
  EXPECT_TRUE(IsReservedCppName("main"));
  EXPECT_FALSE(IsReservedCppName("_lower"));
}

TEST(CppNames, RejectsInjectionAndNonAscii) {
  EXPECT_FALSE(IsCppIdentifierSyntax("a; system(\"x\")"));
  EXPECT_FALSE(IsCppIdentifierSyntax("*/"));
  EXPECT_FALSE(IsCppIdentifierSyntax("\n#include"));
  EXPECT_FALSE(IsCppIdentifierSyntax("caf\xc3\xa9"));
  EXPECT_FALSE(IsCppIdentifierSyntax("1x"));
  EXPECT_FALSE(IsCppIdentifierSyntax(""));
}

TEST(CppNames, SuggestsTheClosestName) {
  EXPECT_EQ(ClosestName("instnces", {"includes", "instances"}), "instances");
  EXPECT_EQ(ClosestName("zzz", {"includes", "instances"}), "");
  EXPECT_EQ(EditDistance("kitten", "sitting"), 3);
}

}  // namespace
}  // namespace kse
