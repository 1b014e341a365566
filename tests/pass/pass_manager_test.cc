// The pass manager: the registry's order, a stopping pass, the verifier between passes, the after-pass hook.
#include <gtest/gtest.h>

#include <string>
#include <string_view>
#include <vector>

#include "cli/pipeline_inputs.h"
#include "transform/pass_manager.h"
#include "transform/pass_registry.h"
#include "transform/pipeline_passes.h"

namespace kse {
namespace {

std::vector<std::string>& Ran() {
  static std::vector<std::string> ran;
  return ran;
}

bool Record(PipelineState&, DiagnosticSink&) {
  Ran().push_back("record");
  return true;
}

bool Stop(PipelineState&, DiagnosticSink&) {
  Ran().push_back("stop");
  return false;
}

/// A pass that breaks an invariant the verifier checks: a second START in the root.
bool Breaker(PipelineState& state, DiagnosticSink&) {
  state.chart->AddState(StateKind::kStart, "start2", "0.9", 0, {});
  return true;
}

PipelineState SmallModel(SourceFiles& sources) {
  PipelineState state;
  state.files.name = "m";
  state.files.live_display = "m.live";
  state.files.annotations_path = "/nonexistent/kse-pass-test/m.kse.yaml";
  state.files.folder = "/nonexistent/kse-pass-test";
  state.live_text = "m = a.b\n";
  state.sources = &sources;
  sources.Add("m.live", state.live_text);
  return state;
}

TEST(PassManager, TheRegistryPipelineHasEveryPassInRegistryOrder) {
  const PassPipeline pipeline = RegistryPipeline(PipelineInputPasses());
  ASSERT_EQ(pipeline.size(), std::size(kPasses));
  for (size_t i = 0; i < pipeline.size(); ++i) {
    EXPECT_EQ(pipeline[i].name, kPasses[i].name);
    EXPECT_NE(pipeline[i].run, nullptr) << kPasses[i].name;
  }
}

TEST(PassManager, RunsThePassesInOrderAndCallsTheHookAfterEach) {
  SourceFiles sources;
  PipelineState state = SmallModel(sources);
  DiagnosticSink sink;
  std::vector<std::string> seen;
  PassOptions options;
  options.after_pass = [&](std::string_view pass, const PipelineState&) { seen.emplace_back(pass); };
  EXPECT_TRUE(RunPasses(RegistryPipeline(PipelineInputPasses()), state, sink, options));
  EXPECT_EQ(seen, (std::vector<std::string>{"parse", "gaia", "load-annotations", "bind-annotations", "load-profile",
                                            "check-types", "check-behavior", "step-plan"}));
  ASSERT_TRUE(state.chart);
  EXPECT_EQ(state.chart->name, "m");
  EXPECT_EQ(sink.error_count(), 0);
  EXPECT_FALSE(state.chart->step_plan.empty()) << "step-plan did not run on a checked model";
}

TEST(PassManager, NoStepPlanForAModelWithErrorsInItsAnnotations) {
  SourceFiles sources;
  PipelineState state = SmallModel(sources);
  state.annotations = Annotations{};
  DiagnosticSink sink;
  const PassPipeline pipeline = RegistryPipeline(PipelineInputPasses());
  ASSERT_TRUE(RunPasses({pipeline[0], pipeline[1]}, state, sink));  // parse, gaia
  sink.Error({"m.kse.yaml", {1, 1}, {1, 1}}, "an error of the annotations");
  EXPECT_TRUE(RunStepPlanStep(state, sink));
  EXPECT_TRUE(state.chart->step_plan.empty());
}

TEST(PassManager, APassReturningFalseStopsThePipelineAfterItsHook) {
  Ran().clear();
  PipelineState state;
  DiagnosticSink sink;
  std::vector<std::string> seen;
  PassOptions options;
  options.after_pass = [&](std::string_view pass, const PipelineState&) { seen.emplace_back(pass); };
  EXPECT_FALSE(RunPasses({{"one", &Record}, {"two", &Stop}, {"three", &Record}}, state, sink, options));
  EXPECT_EQ(Ran(), (std::vector<std::string>{"record", "stop"}));
  EXPECT_EQ(seen, (std::vector<std::string>{"one", "two"}));
}

TEST(PassManager, TheVerifierBetweenPassesNamesThePassThatBrokeTheChart) {
  Ran().clear();
  SourceFiles sources;
  PipelineState state = SmallModel(sources);
  DiagnosticSink sink;
  PassOptions options;
  options.verify_each = true;
  const PassPipeline passes = {{"parse", &ParseStep}, {"gaia", &RunGaiaStep}, {"breaker", &Breaker},
                               {"after", &Record}};
  EXPECT_FALSE(RunPasses(passes, state, sink, options));
  EXPECT_TRUE(Ran().empty()) << "the pass after the broken one ran";
  ASSERT_EQ(sink.error_count(), 1);
  EXPECT_EQ(sink.diagnostics()[0].message.rfind("internal error: the statechart is invalid after pass 'breaker': ", 0),
            0u)
      << sink.diagnostics()[0].message;
}

TEST(PassManager, WithoutTheVerifierBetweenPassesABrokenChartGoesOn) {
  Ran().clear();
  SourceFiles sources;
  PipelineState state = SmallModel(sources);
  DiagnosticSink sink;
  PassOptions options;
  options.verify_each = false;
  const PassPipeline passes = {{"parse", &ParseStep}, {"gaia", &RunGaiaStep}, {"breaker", &Breaker},
                               {"after", &Record}};
  EXPECT_TRUE(RunPasses(passes, state, sink, options));
  EXPECT_EQ(Ran(), (std::vector<std::string>{"record"}));
  EXPECT_EQ(sink.error_count(), 0);
}

TEST(PassManager, TestBuildsVerifyBetweenPassesByDefault) {
  EXPECT_TRUE(kVerifyEachPassDefault);
  EXPECT_TRUE(PassOptions{}.verify_each);
}

}  // namespace
}  // namespace kse
