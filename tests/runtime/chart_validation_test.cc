// Misuse: broken tables are rejected at construction (E100/E101); reentrant calls are reported (E201).
#include <gtest/gtest.h>

#include <utility>

#include "test_chart.h"
#include "thesis_charts.h"

namespace kse::rt::testing {
namespace {

/// A mutable copy of a chart's tables.
struct Copy {
  std::vector<State<TB>> states;
  std::vector<Transition<TB>> transitions;
  Chart<TB> chart;
  explicit Copy(const Chart<TB>& c)
      : states(c.states, c.states + c.state_count), transitions(c.transitions, c.transitions + c.transition_count),
        chart(c) {
    chart.states = states.data();
    chart.transitions = transitions.data();
  }
};

/// Constructs a machine over `chart` and returns the errors its construction reported.
std::vector<ErrorId> Construct(const Chart<TB>& chart, bool* valid = nullptr) {
  ErrorLog log;
  ScopedDefaultErrors scope(log);
  TB bb;
  ManualClock clock;
  Machine<TB> m(chart, bb, clock);
  m.Start();
  if (valid != nullptr) *valid = m.IsValid();
  EXPECT_EQ(m.IsRunning(), m.IsValid());
  if (!m.IsValid()) {
    EXPECT_EQ(m.Step().status, StepStatus::kNotRunning);
    EXPECT_TRUE(m.ActiveConfiguration().empty());
    EXPECT_FALSE(m.IsActive(0));
    EXPECT_FALSE(m.SetConfigurationForTest({0}));
  }
  return log.ids;
}

TEST(ChartValidation, AcceptsThesisCharts) {
  ChartBuilder w("wumpie");
  BuildWumpie(w);
  ChartBuilder l("LogicalAgent");
  BuildLogicalAgent(l);
  bool valid = false;
  EXPECT_TRUE(Construct(w.Build(), &valid).empty());
  EXPECT_TRUE(valid);
  EXPECT_TRUE(Construct(l.Build(), &valid).empty());
  EXPECT_TRUE(valid);
}

TEST(ChartValidation, RejectsOrWithoutStart) {
  ChartBuilder w("wumpie");
  const Wumpie ids = BuildWumpie(w);
  Copy c(w.Build());
  c.states[static_cast<size_t>(w.Child(ids.move, "start"))].kind = Kind::kBasic;
  bool valid = true;
  EXPECT_EQ(Construct(c.chart, &valid), std::vector<ErrorId>{ErrorId::kChartInvalid});
  EXPECT_FALSE(valid);
}

TEST(ChartValidation, RejectsTransitionsNotGroupedBySource) {
  ChartBuilder w("wumpie");
  BuildWumpie(w);
  Copy c(w.Build());
  std::swap(c.transitions[0], c.transitions[1]);
  EXPECT_EQ(Construct(c.chart), std::vector<ErrorId>{ErrorId::kChartInvalid});
}

TEST(ChartValidation, RejectsTransitionIntoStart) {
  ChartBuilder b("m");
  const StateId root = b.Or(kNoState, "m");
  const auto t = b.Sequence(root, {"a"});
  b.Tr(t[0], b.Child(root, "start"));
  EXPECT_EQ(Construct(b.Build()), std::vector<ErrorId>{ErrorId::kChartInvalid});
}

TEST(ChartValidation, RejectsBrokenChildChain) {
  ChartBuilder w("wumpie");
  const Wumpie ids = BuildWumpie(w);
  Copy c(w.Build());
  c.states[static_cast<size_t>(ids.init)].next_sibling = ids.percept;  // not a child of the root
  EXPECT_EQ(Construct(c.chart), std::vector<ErrorId>{ErrorId::kChartInvalid});
}

TEST(ChartValidation, RejectsChartTooDeep) {
  ChartBuilder b("m");
  StateId parent = b.Or(kNoState, "m");
  for (int depth = 1; depth <= kMaxDepth; ++depth) {
    b.Add(Kind::kStart, parent, "start");
    parent = b.Or(parent, "d" + std::to_string(depth));
  }
  b.Add(Kind::kStart, parent, "start");
  EXPECT_EQ(Construct(b.Build()), std::vector<ErrorId>{ErrorId::kChartTooDeep});
}

void StepInsideAction(TB& /*bb*/, Engine& k) { k.Step(); }
void StopInsideAction(TB& /*bb*/, Engine& k) { k.Stop(); }

TEST(ChartValidation, ReentrantStepIsReported) {
  ChartBuilder b("m");
  const StateId root = b.Or(kNoState, "m");
  const auto t = b.Sequence(root, {"a", "b"});
  b.SetAction(b.Child(root, "start"), t[0], &StepInsideAction);
  b.SetAction(t[0], t[1], &StopInsideAction);
  TB bb;
  ManualClock clock;
  ErrorLog errors;
  Machine<TB> m(b.Build(), bb, clock);
  errors.Attach(m);
  m.Start();
  m.Step();
  m.Step();
  EXPECT_EQ(errors.ids, (std::vector<ErrorId>{ErrorId::kReentrantStep, ErrorId::kReentrantStep}));
  EXPECT_EQ(m.Step().status, StepStatus::kFinished);  // the outer steps went on normally
}

TEST(ChartValidation, ErrorNamesAndModulesAreStable) {
  EXPECT_EQ(static_cast<int>(ErrorId::kLivelock), 200);
  EXPECT_STREQ(ErrorName(ErrorId::kLivelock), "livelock");
  EXPECT_STREQ(ErrorModule(ErrorId::kLivelock), "step");
  EXPECT_STREQ(ErrorModule(ErrorId::kClockWentBackwards), "time");
  EXPECT_STREQ(ErrorModule(ErrorId::kHubFull), "hub");
  EXPECT_STREQ(KindName(Kind::kCondition), "condition");
}

}  // namespace
}  // namespace kse::rt::testing
