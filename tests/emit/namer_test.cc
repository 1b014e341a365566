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

TEST(Namer, StateNamesAreTheShortestUniqueTailOfThePath) {
  Statechart c;
  c.name = "wumpie";
  const StateId root = c.AddState(StateKind::kOr, "wumpie", "0", kNoState, {});
  c.AddState(StateKind::kStart, "start", "0.1", root, {});
  const StateId plus = c.AddState(StateKind::kOr, "(Play|NoPlay)+", "0.2", root, {});
  c.AddState(StateKind::kStart, "start", "0.2.1", plus, {});
  const StateId choice = c.AddState(StateKind::kOr, "(Play|NoPlay)", "0.2.2", plus, {});
  c.AddState(StateKind::kStart, "start", "0.2.2.1", choice, {});
  c.AddState(StateKind::kBasic, "turnLeft", "0.2.2.2", choice, {});
  c.AddState(StateKind::kBasic, "a#2", "0.2.2.3", choice, {});
  c.AddState(StateKind::kBasic, "States", "0.2.2.4", choice, {});
  c.AddState(StateKind::kBasic, "Event_x", "0.2.2.5", choice, {});
  const std::vector<std::string> names = Namer::StateNames(c, {"kStates"}, {"kEvent_"});
  EXPECT_EQ(names, (std::vector<std::string>{"Wumpie", "Wumpie_start", "Play_or_NoPlay_plus", "Play_or_NoPlay_plus_start",
                                             "Play_or_NoPlay", "Play_or_NoPlay_start", "TurnLeft", "A_2",
                                             "Play_or_NoPlay_States", "Play_or_NoPlay_Event_x"}));
}

}  // namespace
}  // namespace kse
