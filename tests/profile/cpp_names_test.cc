// Identifier validation and "did you mean" suggestions.
#include "model/cpp_names.h"

#include <gtest/gtest.h>

#include <string>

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
  // Reserved at global scope, and compilers define macros of this form (`_mips`, `_cdecl`).
  EXPECT_TRUE(IsReservedCppName("_lower"));
  EXPECT_FALSE(IsReservedCppName("lower_"));
}

TEST(CppNames, RejectsMacrosOfTheCompilersAndTheStandardHeaders) {
  for (const char* name : {"unix", "linux", "i386", "mips", "SIZE_MAX", "RAND_MAX", "EOF", "NULL", "errno", "assert",
                           "stdout", "INT_MAX", "M_PI", "alloca", "KSE_RT_STEP_INLINE"}) {
    EXPECT_TRUE(IsCppMacroName(name)) << name;
    EXPECT_EQ(CppIdentifierProblem(name), "'" + std::string(name) + "' is a macro of the C++ compiler or standard library");
  }
  for (const char* name : {"Unix", "size_max", "eof", "value", "printf"}) EXPECT_FALSE(IsCppMacroName(name)) << name;
}

TEST(CppNames, ABehaviorNameMustNotBeAGlobalNameOfTheStandardHeaders) {
  EXPECT_EQ(CppNamespaceProblem("snprintf"), "'snprintf' is declared in the global namespace by the C++ standard library");
  EXPECT_TRUE(IsCppGlobalName("tm"));
  EXPECT_TRUE(IsCppGlobalName("size_t"));
  EXPECT_EQ(CppNamespaceProblem("class"), "'class' is a C++ keyword");
  EXPECT_EQ(CppNamespaceProblem("wumpie"), "");
  EXPECT_EQ(CppIdentifierProblem("snprintf"), "");  // a variable or activity may: it is not global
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

// One rule for every "did you mean": the profile reader's ClosestName once allowed only one edit
// below six characters, so a profile's 'tpye' got no hint where an annotations file's did.
TEST(Suggest, ClosestNameAndDidYouMeanFollowOneRule) {
  EXPECT_EQ(ClosestName("tpye", {"doc", "type"}), "type");
  EXPECT_EQ(DidYouMean("tpye", {"doc", "type"}), "; did you mean 'type'?");
  EXPECT_EQ(ClosestName("ab", {"xy"}), "");
  EXPECT_EQ(ClosestName("abc", {"abd", "abx"}), "abd");  // the first of a tie
  EXPECT_EQ(ClosestName("type", {"type"}), "");           // never the word itself
  for (const char* word : {"a", "tpye", "instnces", "header_sufix", "zzzzzzzzzzzz"}) {
    const std::vector<std::string> names = {"type", "instances", "header_suffix", "b"};
    const std::string best = ClosestName(word, names);
    EXPECT_EQ(DidYouMean(word, names), best.empty() ? "" : "; did you mean '" + best + "'?") << word;
  }
}

}  // namespace
}  // namespace kse
