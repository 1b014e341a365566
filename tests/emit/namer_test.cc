// The namer: identifiers are validated (never mangled), strings and comments cannot break out.
#include "emit/namer.h"

#include <gtest/gtest.h>

#include "model/source_files.h"

namespace kse {
namespace {

TEST(Namer, UsesTheProfileSuffixes) {
  Profile p;
  p.naming.header_suffix = ".hpp";
  p.naming.source_suffix = ".cpp";
  Namer n(p);
  EXPECT_EQ(n.HeaderFile("wumpie_behavior"), "wumpie_behavior.hpp");
  EXPECT_EQ(n.SourceFile("wumpie_behavior"), "wumpie_behavior.cpp");
}

TEST(Namer, RejectsKeywordsReservedAndProfileReservedNames) {
  Profile p;
  p.naming.reserved = {"Agent"};
  Namer n(p);
  EXPECT_EQ(n.Problem("turnLeft"), "");
  EXPECT_EQ(n.Problem("Agent"), "'Agent' is reserved by the framework profile");
  EXPECT_EQ(n.Problem("delete"), "'delete' is a C++ keyword");
  DiagnosticSink sink;
  EXPECT_FALSE(n.Check("a; system(\"x\")", SourceRange{"m.live", {1, 5}, {1, 6}}, "activity", sink));
  EXPECT_EQ(RenderDiagnostics(sink, SourceFiles()),
            "m.live:1:5: error: activity 'a; system(\"x\")' is not a C++ identifier (letters, digits and '_', "
            "not starting with a digit)\n");
}

TEST(Namer, StringLiteralsEscapeEverythingThatCouldBreakOut) {
  EXPECT_EQ(Namer::StringLiteral("plain (Play|NoPlay)+"), "\"plain (Play|NoPlay)+\"");
  EXPECT_EQ(Namer::StringLiteral("a\"b\\c"), "\"a\\\"b\\\\c\"");
  EXPECT_EQ(Namer::StringLiteral("x\n#include <y>"), "\"x\\n#include <y>\"");
  EXPECT_EQ(Namer::StringLiteral("?\?/"), "\"\\?\\?/\"");
  EXPECT_EQ(Namer::StringLiteral("\xcf\x89"), "\"\\317\\211\"");
  EXPECT_EQ(Namer::StringLiteral(std::string("a\0b", 3)), "\"a\\000b\"");
}

TEST(Namer, CommentTextStaysOnOneLine) {
  EXPECT_EQ(Namer::CommentText("a\nb\r\n#include x"), "a b  #include x");
  EXPECT_EQ(Namer::CommentText("ends in splice \\"), "ends in splice");
  EXPECT_EQ(Namer::CommentText("what?\?/"), "what? ?/");
  EXPECT_EQ(Namer::CommentText("*/ is harmless in a line comment"), "*/ is harmless in a line comment");
}

TEST(Namer, LabelPart) { EXPECT_EQ(Namer::LabelPart("0.3.2.3"), "0_3_2_3"); }

}  // namespace
}  // namespace kse
