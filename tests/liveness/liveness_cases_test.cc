// Parser and diagnostic tests for `.live` text: AST dumps with spans, and exact diagnostic text.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "casefile/case_file.h"
#include "model/source_files.h"
#include "parse/liveness_parser.h"

namespace kse {
namespace {

const char* KindName(LiveExpr::Kind kind) {
  switch (kind) {
    case LiveExpr::Kind::kName: return "name";
    case LiveExpr::Kind::kGroup: return "group";
    case LiveExpr::Kind::kOption: return "option";
    case LiveExpr::Kind::kSequence: return "sequence";
    case LiveExpr::Kind::kChoice: return "choice";
    case LiveExpr::Kind::kParallel: return "parallel";
    case LiveExpr::Kind::kZeroOrMore: return "zero_or_more";
    case LiveExpr::Kind::kOneOrMore: return "one_or_more";
    case LiveExpr::Kind::kForever: return "forever";
    case LiveExpr::Kind::kParallelCopies: return "parallel_copies";
  }
  return "?";
}

std::string Span(const SourceRange& r) {
  return std::to_string(r.begin.line) + ":" + std::to_string(r.begin.column) + "-" + std::to_string(r.end.column);
}

void DumpExpr(const LiveExpr& e, int depth, std::string& out) {
  out.append(static_cast<size_t>(depth) * 2, ' ');
  out += KindName(e.kind);
  if (e.kind == LiveExpr::Kind::kName) out += " " + e.name;
  if (e.kind == LiveExpr::Kind::kParallelCopies) out += " x" + std::to_string(e.copies);
  if (e.omega) out += " (written ω)";
  out += " @" + Span(e.range) + "\n";
  for (const LiveExpr& o : e.operands) DumpExpr(o, depth + 1, out);
}

std::string Dump(const LivenessAst& ast) {
  std::string out;
  for (const Formula& f : ast.formulas) {
    out += "formula " + f.name + " @" + Span(f.name_range) + " text " + (f.has_rhs ? LiveExprText(f.rhs) : "-") + "\n";
    if (f.has_rhs) DumpExpr(f.rhs, 1, out);
  }
  for (const LiveComment& c : ast.comments) {
    out += "comment @" + std::to_string(c.line) + ":" + std::to_string(c.column) + " " + c.text + "\n";
  }
  return out;
}

std::string Diagnostics(const testing::Case& c, const DiagnosticSink& sink) {
  SourceFiles sources;
  sources.Add("test.live", c.input);
  return RenderDiagnostics(sink, sources);
}

class ParseCase : public ::testing::TestWithParam<testing::Case> {};
class DiagnosticCase : public ::testing::TestWithParam<testing::Case> {};

TEST_P(ParseCase, AstDumpAndDiagnosticsMatchGolden) {
  const testing::Case& c = GetParam();
  DiagnosticSink sink;
  const LivenessAst ast = ParseLiveness(c.input, "test.live", sink);
  const std::string diff = testing::CheckCase(c, Dump(ast) + Diagnostics(c, sink));
  EXPECT_EQ(diff, "") << c.file << " case '" << c.name << "':\n" << diff;
}

TEST_P(DiagnosticCase, RenderedDiagnosticsMatchGolden) {
  const testing::Case& c = GetParam();
  DiagnosticSink sink;
  ParseLiveness(c.input, "test.live", sink);
  const std::string diff = testing::CheckCase(c, Diagnostics(c, sink));
  EXPECT_EQ(diff, "") << c.file << " case '" << c.name << "':\n" << diff;
}

std::string Name(const ::testing::TestParamInfo<testing::Case>& info) { return testing::CaseTestName(info.param); }

INSTANTIATE_TEST_SUITE_P(Liveness, ParseCase, ::testing::ValuesIn(testing::LoadCases(KSE_TEST_DIR "/parse.cases")),
                         Name);
INSTANTIATE_TEST_SUITE_P(Liveness, DiagnosticCase,
                         ::testing::ValuesIn(testing::LoadCases(KSE_TEST_DIR "/diagnostics.cases")), Name);

TEST(LivenessParser, SeveralErrorsAreReportedInOneRun) {
  DiagnosticSink sink;
  ParseLiveness("a = b.(c\nd = e.f|g\nh = \nh = i\n", "x.live", sink);
  EXPECT_EQ(sink.error_count(), 4);
}

TEST(LivenessParser, TenThousandNestedGroupsGiveAnErrorNotACrash) {
  std::string text = "a = " + std::string(10000, '(') + "b" + std::string(10000, ')') + "\n";
  DiagnosticSink sink;
  ParseLiveness(text, "deep.live", sink);
  ASSERT_EQ(sink.error_count(), 1);
  EXPECT_EQ(sink.diagnostics()[0].message, "formula nests deeper than 256 levels");
  EXPECT_EQ(sink.diagnostics()[0].range.begin.column, 5 + kMaxLivenessNesting);
}

TEST(LivenessParser, TenThousandSuffixesGiveAnErrorNotACrash) {
  DiagnosticSink sink;
  ParseLiveness("a = b" + std::string(10000, '+') + "\n", "deep.live", sink);
  ASSERT_EQ(sink.error_count(), 1);
  EXPECT_EQ(sink.diagnostics()[0].message, "formula nests deeper than 256 levels");
}

TEST(LivenessParser, NestingAtTheLimitIsAccepted) {
  const int n = kMaxLivenessNesting;
  DiagnosticSink sink;
  const LivenessAst ast = ParseLiveness(
      "a = " + std::string(static_cast<size_t>(n), '[') + "b" + std::string(static_cast<size_t>(n), ']') + "\n",
      "deep.live", sink);
  EXPECT_EQ(sink.error_count(), 0);
  ASSERT_EQ(ast.formulas.size(), 1u);
  EXPECT_TRUE(ast.formulas[0].has_rhs);
}

TEST(LivenessParser, CrLfLineEndingsParseLikeLf) {
  DiagnosticSink crlf_sink;
  DiagnosticSink lf_sink;
  const LivenessAst crlf = ParseLiveness("a = b.c\r\nc = d|e\r\n", "x.live", crlf_sink);
  const LivenessAst lf = ParseLiveness("a = b.c\nc = d|e\n", "x.live", lf_sink);
  EXPECT_EQ(Dump(crlf), Dump(lf));
  EXPECT_FALSE(crlf_sink.has_errors());
}

TEST(LivenessParser, ColumnsAfterOmegaCountBytesSoTheCaretLinesUp) {
  DiagnosticSink sink;
  ParseLiveness("a = bω.$\n", "x.live", sink);
  ASSERT_EQ(sink.error_count(), 1);
  // 'a = b' is 5 bytes, 'ω' 2 bytes, '.' 1: '$' is byte 9.
  EXPECT_EQ(sink.diagnostics()[0].range.begin.column, 9);
}

}  // namespace
}  // namespace kse
