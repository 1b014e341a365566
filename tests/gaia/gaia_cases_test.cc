// Gaia pass tests: one golden per operator, one per fixed original bug, and the five bundled models.
#include <gtest/gtest.h>

#include <optional>
#include <string>

#include "casefile/case_file.h"
#include "model/source_files.h"
#include "model/statechart_printer.h"
#include "model/statechart_verifier.h"
#include "parse/liveness_parser.h"
#include "transform/gaia_pass.h"

namespace kse {
namespace {

/// Liveness text -> dump of the statechart (when it could be built), then every diagnostic.
std::string BuildAndDump(const std::string& text, const std::string& file,
                         std::optional<Statechart>* chart_out = nullptr) {
  DiagnosticSink sink;
  const LivenessAst ast = ParseLiveness(text, file, sink);
  std::string out;
  std::optional<Statechart> chart;
  if (!sink.has_errors()) chart = RunGaiaPass(ast, sink);
  if (chart) {
    VerifyStatechart(*chart, sink);
    out = PrintStatechart(*chart);
  }
  SourceFiles sources;
  sources.Add(file, text);
  if (chart_out != nullptr) *chart_out = chart;
  return out + RenderDiagnostics(sink, sources);
}

class GaiaCase : public ::testing::TestWithParam<testing::Case> {};

TEST_P(GaiaCase, DumpMatchesGolden) {
  const testing::Case& c = GetParam();
  const std::string diff = testing::CheckCase(c, BuildAndDump(c.input, "test.live"));
  EXPECT_EQ(diff, "") << c.file << " case '" << c.name << "':\n" << diff;
}

std::string Name(const ::testing::TestParamInfo<testing::Case>& info) { return testing::CaseTestName(info.param); }

INSTANTIATE_TEST_SUITE_P(Operators, GaiaCase, ::testing::ValuesIn(testing::LoadCases(KSE_TEST_DIR "/operators.cases")),
                         Name);
INSTANTIATE_TEST_SUITE_P(FixedBugs, GaiaCase, ::testing::ValuesIn(testing::LoadCases(KSE_TEST_DIR "/bugs.cases")),
                         Name);
INSTANTIATE_TEST_SUITE_P(Names, GaiaCase, ::testing::ValuesIn(testing::LoadCases(KSE_TEST_DIR "/names.cases")), Name);

class ModelGolden : public ::testing::TestWithParam<std::string> {};

TEST_P(ModelGolden, LabelTreeMatchesGolden) {
  const std::string model = GetParam();
  const std::string live = std::string(KSE_SOURCE_DIR) + "/models/" + model + "/" + model + ".live";
  const std::string text = testing::ReadFile(live);
  ASSERT_FALSE(text.empty()) << live;
  const std::string diff = testing::CheckGoldenFile(std::string(KSE_TEST_DIR) + "/models/" + model + ".golden",
                                                    BuildAndDump(text, model + ".live"));
  EXPECT_EQ(diff, "") << model << ":\n" << diff;
}

INSTANTIATE_TEST_SUITE_P(Thesis, ModelGolden,
                         ::testing::Values("wumpie", "LogicalAgent", "starcraft_bot", "behavior", "Goalie"));

TEST(GaiaWumpie, MoveConditionAndTurnLeftHaveTheThesisLabels) {
  std::optional<Statechart> chart;
  BuildAndDump(testing::ReadFile(std::string(KSE_SOURCE_DIR) + "/models/wumpie/wumpie.live"), "wumpie.live", &chart);
  ASSERT_TRUE(chart.has_value());
  const StateId move = chart->FindByPath("wumpie/(Play|NoPlay)+/(Play|NoPlay)/Play/Move");
  const StateId choice = chart->FindByPath("wumpie/(Play|NoPlay)+/(Play|NoPlay)/Play/Move/choice");
  const StateId turn_left = chart->FindByPath("wumpie/(Play|NoPlay)+/(Play|NoPlay)/Play/Move/turnLeft");
  ASSERT_NE(move, kNoState);
  ASSERT_NE(choice, kNoState);
  ASSERT_NE(turn_left, kNoState);
  EXPECT_EQ(chart->state(move).label, "0.3.2.3.3");
  EXPECT_EQ(chart->state(choice).label, "0.3.2.3.3.2");
  EXPECT_EQ(chart->state(choice).kind, StateKind::kCondition);
  EXPECT_EQ(chart->state(turn_left).label, "0.3.2.3.3.4");
  bool thesis_transition = false;  // the thesis's `0.3.2.3.3.2TOturnLeft`
  for (const Transition& t : chart->transitions) thesis_transition |= t.source == choice && t.target == turn_left;
  EXPECT_TRUE(thesis_transition);
}

TEST(GaiaNames, AnUnrelatedEditDoesNotRenameStates) {
  std::optional<Statechart> before;
  std::optional<Statechart> after;
  BuildAndDump("a = x.(p|q)+\n", "a.live", &before);
  BuildAndDump("a = w.x.(p|q)+\n", "a.live", &after);  // a new first term shifts every label
  ASSERT_TRUE(before && after);
  const StateId q_before = before->FindByPath("a/(p|q)+/(p|q)/q");
  const StateId q_after = after->FindByPath("a/(p|q)+/(p|q)/q");
  ASSERT_NE(q_before, kNoState);
  ASSERT_NE(q_after, kNoState);
  EXPECT_NE(before->state(q_before).label, after->state(q_after).label);
}

TEST(GaiaLimits, ExponentialCapabilityUseStopsWithAnError) {
  std::string text = "a0 = a1.a1.a1.a1\n";
  for (int i = 1; i < 12; ++i) {
    text += "a" + std::to_string(i) + " = a" + std::to_string(i + 1) + ".a" + std::to_string(i + 1) + ".a" +
            std::to_string(i + 1) + ".a" + std::to_string(i + 1) + "\n";
  }
  DiagnosticSink sink;
  const LivenessAst ast = ParseLiveness(text, "big.live", sink);
  ASSERT_FALSE(sink.has_errors());
  GaiaLimits limits;
  limits.max_states = 5000;  // the default (200 000) works the same, only slower
  EXPECT_FALSE(RunGaiaPass(ast, sink, limits).has_value());
  ASSERT_EQ(sink.error_count(), 1);
  EXPECT_EQ(sink.diagnostics()[0].message,
            "statechart grows beyond 5000 states here (a capability expands once per use)");
}

TEST(GaiaLimits, LongCapabilityChainStopsWithAnError) {
  std::string text;
  for (int i = 0; i < 400; ++i) text += "c" + std::to_string(i) + " = x.c" + std::to_string(i + 1) + "\n";
  DiagnosticSink sink;
  const LivenessAst ast = ParseLiveness(text, "chain.live", sink);
  ASSERT_FALSE(sink.has_errors());
  EXPECT_FALSE(RunGaiaPass(ast, sink).has_value());
  ASSERT_EQ(sink.error_count(), 1);
  EXPECT_NE(sink.diagnostics()[0].message.find("nests deeper than 256"), std::string::npos);
}

TEST(GaiaPurity, TwoRunsGiveTheSameDump) {
  const std::string text = testing::ReadFile(std::string(KSE_SOURCE_DIR) + "/models/Goalie/Goalie.live");
  EXPECT_EQ(BuildAndDump(text, "Goalie.live"), BuildAndDump(text, "Goalie.live"));
}

}  // namespace
}  // namespace kse
