// Tests of the canonical `.kse.yaml` layout: section order, comments with their keys, model order
// of transitions, values and block scalars untouched, idempotence.
#include "format/annotations_formatter.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "parse/yaml_layout_reader.h"

namespace kse {
namespace {

AnnotationsFormat FormatWith(const std::string& text, const std::vector<int>& ranks = {}) {
  const std::optional<AnnotationsLayout> layout = ReadAnnotationsLayout(text);
  EXPECT_TRUE(layout.has_value()) << text;
  return FormatAnnotations(text, layout.value_or(AnnotationsLayout{}), ranks);
}

std::string Format(const std::string& text, const std::vector<int>& ranks = {}) {
  const AnnotationsFormat result = FormatWith(text, ranks);
  EXPECT_EQ(result.unsupported, "");
  return result.text;
}

TEST(FormatAnnotations, SortsSectionsAndMovesEachCommentWithTheKeyItPrecedes) {
  EXPECT_EQ(Format("# header\n\n# the activities\nactivities:\n  a:\n# the vars\nvariables:\n  x: int\n"
                   "framework: console  # inline\n"),
            "# header\n\nframework: console  # inline\n\n# the vars\nvariables:\n  x: int\n\n"
            "# the activities\nactivities:\n  a:\n");
}

TEST(FormatAnnotations, HeaderWithoutBlankLineGoesWithTheFirstKeyButTheModelineStays) {
  EXPECT_EQ(Format("# yaml-language-server: $schema=kse.schema.json\n# about events\nevents:\nframework: x\n"),
            "# yaml-language-server: $schema=kse.schema.json\nframework: x\n\n# about events\nevents:\n");
}

TEST(FormatAnnotations, ACommentBeforeAKeyMovesWithItAndTheLastCommentsStayAtTheEnd) {
  EXPECT_EQ(Format("transitions:\n  \"a -> b\": \"\"\n# about framework\nframework: x\n\n\n# the end\n"),
            "# about framework\nframework: x\n\ntransitions:\n  \"a -> b\": \"\"\n\n# the end\n");
}

TEST(FormatAnnotations, SortsTransitionsByRankWithTheirComments) {
  const std::string text =
      "transitions:\n"
      "  # about the section\n"
      "\n"
      "  # c first\n"
      "  \"c -> d\": \"[x]\"\n"
      "  \"a -> b\": \"\"   # inline stays\n"
      "\n"
      "\n"
      "  # about e\n"
      "  \"e -> f\": \"\"\n"
      "  # closing remark\n";
  EXPECT_EQ(Format(text, {2, 0, 1}),
            "transitions:\n"
            "  # about the section\n"
            "\n"
            "  \"a -> b\": \"\"   # inline stays\n"
            "\n"
            "  # about e\n"
            "  \"e -> f\": \"\"\n"
            "  # c first\n"
            "  \"c -> d\": \"[x]\"\n"
            "  # closing remark\n");
}

TEST(FormatAnnotations, AKeyNamingNoTransitionStaysAfterTheOneItFollowed) {
  const std::string text = "transitions:\n  \"b -> c\": \"\"\n  \"stale -> x\": \"\"\n  \"a -> b\": \"\"\n";
  EXPECT_EQ(Format(text, {1, -1, 0}), "transitions:\n  \"a -> b\": \"\"\n  \"b -> c\": \"\"\n  \"stale -> x\": \"\"\n");
}

TEST(FormatAnnotations, ReindentsEntriesToTwoBlanksAndKeepsBlockScalarsExact) {
  const std::string text =
      "transitions:\n"
      "    \"a -> b\": |\n"
      "      [x]   \n"
      "\n"
      "      # inside the scalar\n"
      "      /y = 1\n"
      "    \"b -> c\": \"\"   \n";
  EXPECT_EQ(Format(text, {1, 0}),
            "transitions:\n"
            "  \"b -> c\": \"\"\n"
            "  \"a -> b\": |\n"
            "    [x]   \n"
            "\n"
            "    # inside the scalar\n"
            "    /y = 1\n");
}

TEST(FormatAnnotations, FlowSectionsAndIndentlessListsAreLeftAsWritten) {
  EXPECT_EQ(Format("transitions: {\"a -> b\": \"\", \"c -> d\": \"\"}\nevents:\n- bump\n- tick\n", {1, 0}),
            "events:\n- bump\n- tick\n\ntransitions: {\"a -> b\": \"\", \"c -> d\": \"\"}\n");
}

TEST(FormatAnnotations, MultiLineFlowValuesMoveWithTheirKey) {
  const std::string text = "variables:\n  x: {type: int,\n     init: 1}\n  # y\n  y: bool\nframework: f\n";
  EXPECT_EQ(Format(text), "framework: f\n\nvariables:\n  x: {type: int,\n     init: 1}\n  # y\n  y: bool\n");
}

TEST(FormatAnnotations, IsIdempotent) {
  const std::string text =
      "# h\n\n\nactivities:\n    a: A\n\n# t\ntransitions:\n    \"x -> y\": \"\"\n    # z\n    \"y -> z\": \"\"\n"
      "framework: f\n# end\n";
  const std::string once = Format(text, {1, 0});
  EXPECT_EQ(Format(once, {0, 1}), once);
}

TEST(FormatAnnotations, CommentOnlyAndEmptyFiles) {
  EXPECT_EQ(Format(""), "");
  EXPECT_EQ(Format("\n# just a note   \n\n\n# more\n\n"), "# just a note\n\n# more\n");
}

TEST(FormatAnnotations, CrlfBecomesLf) {
  EXPECT_EQ(Format("events:\r\nframework: f\r\n"), "framework: f\n\nevents:\n");
}

TEST(FormatAnnotations, ASecondDocumentIsNotSupported) {
  const AnnotationsFormat result = FormatWith("framework: f\n---\nevents:\n");
  EXPECT_NE(result.unsupported, "");
  EXPECT_EQ(result.text, "framework: f\n---\nevents:\n");
}

TEST(TopLevelKeyRank, FollowsTheDocumentedOrder) {
  EXPECT_LT(TopLevelKeyRank("framework"), TopLevelKeyRank("variables"));
  EXPECT_LT(TopLevelKeyRank("variables"), TopLevelKeyRank("events"));
  EXPECT_LT(TopLevelKeyRank("events"), TopLevelKeyRank("transitions"));
  EXPECT_LT(TopLevelKeyRank("transitions"), TopLevelKeyRank("activities"));
  EXPECT_LT(TopLevelKeyRank("activities"), TopLevelKeyRank("other"));
}

}  // namespace
}  // namespace kse
