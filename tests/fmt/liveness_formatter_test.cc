// Tests of the canonical `.live` layout: spacing, comments, blank lines, idempotence.
#include "format/liveness_formatter.h"

#include <gtest/gtest.h>

#include <string>

#include "model/source_files.h"
#include "parse/liveness_parser.h"

namespace kse {
namespace {

std::string Format(const std::string& text) {
  DiagnosticSink sink;
  const LivenessAst ast = ParseLiveness(text, "m.live", sink);
  EXPECT_FALSE(sink.has_errors()) << RenderDiagnostics(sink, SourceFiles());
  return FormatLiveness(ast);
}

TEST(FormatLiveness, OperatorSpacing) {
  EXPECT_EQ(Format("m=  init . ( Play|NoPlay ) +\nPlay=x||y ||z\n"), "m = init.(Play | NoPlay)+\nPlay = x || y || z\n");
}

TEST(FormatLiveness, KeepsGroupsOmegaOptionsAndCopies) {
  EXPECT_EQ(Format("m = ((a)) . [ b* ] . c\xCF\x89 . | d~ | 3\n"), "m = ((a)).[b*].c\xCF\x89.|d~|3\n");
}

TEST(FormatLiveness, CopiesOfCopiesKeepTheBlankBetweenTheirBars) {
  const std::string once = Format("m = | |x~|2~ |3\n");
  EXPECT_EQ(once, "m = | |x~|2~|3\n");
  EXPECT_EQ(Format(once), once);
}

TEST(FormatLiveness, CommentsStayOnTheirLinesAndBlankRunsCollapse) {
  EXPECT_EQ(Format("\n\n   # head  \nm = a.b   # the root\t\n\n\n\n  # between\nb = c|d\n\n\n"),
            "# head\nm = a.b  # the root\n\n# between\nb = c | d\n");
}

TEST(FormatLiveness, CrlfBecomesLf) { EXPECT_EQ(Format("m = a.b\r\n# c\r\n"), "m = a.b\n# c\n"); }

TEST(FormatLiveness, IsIdempotentAndKeepsTheContentDump) {
  const std::string text = "# x\nm=a.(b|c)+ # y\n\nb = [d]*.e~\n";
  DiagnosticSink sink;
  const LivenessAst before = ParseLiveness(text, "m.live", sink);
  const std::string once = FormatLiveness(before);
  const LivenessAst after = ParseLiveness(once, "m.live", sink);
  EXPECT_EQ(LivenessContentDump(after), LivenessContentDump(before));
  EXPECT_EQ(FormatLiveness(after), once);
  EXPECT_FALSE(sink.has_errors());
}

TEST(LivenessContentDump, SeesEveryDifferenceAFormatterCouldMake) {
  auto dump = [](const std::string& text) {
    DiagnosticSink sink;
    return LivenessContentDump(ParseLiveness(text, "m.live", sink));
  };
  EXPECT_EQ(dump("m = a.b # c\n"), dump("m=a . b   # c   \n")) << "blanks do not matter";
  EXPECT_NE(dump("m = (a).b\n"), dump("m = a.b\n"));
  EXPECT_NE(dump("m = a~\n"), dump("m = a\xCF\x89\n"));
  EXPECT_NE(dump("m = a.b # c\n"), dump("m = a.b # d\n"));
  EXPECT_NE(dump("m = |a~|2\n"), dump("m = |a~|3\n"));
}

}  // namespace
}  // namespace kse
