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
  std::vector<TransitionId> candidates;
  std::vector<StateId> lists;
  Chart<TB> chart;
  explicit Copy(const Chart<TB>& c)
      : states(c.states, c.states + c.state_count), transitions(c.transitions, c.transitions + c.transition_count),
        candidates(c.candidates, c.candidates + c.transition_count), lists(c.lists, c.lists + c.list_count),
        chart(c) {
    chart.states = states.data();
    chart.transitions = transitions.data();
    chart.candidates = candidates.data();
    chart.lists = lists.data();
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

// The step plan is checked, not derived: each broken part is E100 and the machine never starts.
TEST(ChartValidation, RejectsBrokenStepPlan) {
  ChartBuilder w("wumpie");
  const Wumpie ids = BuildWumpie(w);
  const Chart<TB>& good = w.Build();
  const size_t move = static_cast<size_t>(ids.move);
  const size_t choice = static_cast<size_t>(w.Child(ids.move, "condition"));
  const std::vector<std::pair<const char*, void (*)(Copy&, size_t, size_t)>> breaks = {
      {"no candidates", [](Copy& c, size_t, size_t) { c.chart.candidates = nullptr; }},
      {"a candidate of another state",
       [](Copy& c, size_t, size_t ch) {
         std::swap(c.candidates[0], c.candidates[static_cast<size_t>(c.states[ch].first_transition)]);
       }},
      {"a candidate twice", [](Copy& c, size_t, size_t ch) {
         const size_t k = static_cast<size_t>(c.states[ch].first_transition);
         c.candidates[k + 1] = c.candidates[k];
       }},
      {"a candidate out of range", [](Copy& c, size_t, size_t) { c.candidates[0] = 999; }},
      {"more event candidates than rows", [](Copy& c, size_t m, size_t) { c.states[m].event_candidates = 5; }},
      {"an eventless row among the event ones", [](Copy& c, size_t, size_t) { c.states[1].event_candidates = 1; }},
      {"no START", [](Copy& c, size_t m, size_t) { c.states[m].start = kNoState; }},
      {"a START that is not its child", [](Copy& c, size_t m, size_t) { c.states[m].start = 1; }},
      {"a completion range past the lists",
       [](Copy& c, size_t m, size_t) { c.states[m].completion_first = c.chart.list_count; }},
      {"a completion test naming a basic state",
       [](Copy& c, size_t m, size_t) { c.lists[static_cast<size_t>(c.states[m].completion_first)] = 2; }},
      {"a negative completion count", [](Copy& c, size_t m, size_t) { c.states[m].completion_count = -2; }},
      {"ready_weight 2", [](Copy& c, size_t m, size_t) { c.states[m].ready_weight = 2; }},
      {"a list entry out of range", [](Copy& c, size_t, size_t) { c.lists[0] = 999; }},
      {"an exit out of range", [](Copy& c, size_t, size_t) { c.transitions[0].exit = 999; }},
      {"an exit at the root", [](Copy& c, size_t, size_t) { c.transitions[0].exit = 0; }},
      {"an entry range past the lists",
       [](Copy& c, size_t, size_t) { c.transitions[0].entry_count = static_cast<std::int16_t>(c.chart.list_count); }},
      {"a negative list offset", [](Copy& c, size_t, size_t) { c.transitions[0].list_first = -1; }},
      {"an activity region out of range", [](Copy& c, size_t, size_t) { c.transitions[0].activity_region = 999; }},
      {"into_condition on a plain target", [](Copy& c, size_t, size_t) { c.transitions[0].into_condition = true; }},
      {"a negative list count", [](Copy& c, size_t, size_t) { c.chart.list_count = -1; }},
  };
  for (const auto& [what, apply] : breaks) {
    Copy c(good);
    apply(c, move, choice);
    bool valid = true;
    EXPECT_EQ(Construct(c.chart, &valid), std::vector<ErrorId>{ErrorId::kChartInvalid}) << what;
    EXPECT_FALSE(valid) << what;
  }
  Copy intact(good);
  EXPECT_TRUE(Construct(intact.chart).empty());
}

// The engine enters what the plan lists, in its order, and exits the plan's state: it derives
// neither (a plan that enters c for a -> b is followed to the letter).
TEST(ChartValidation, TheEngineExecutesThePlansExitAndEntries) {
  ChartBuilder b("m");
  const StateId root = b.Or(kNoState, "m");
  const auto t = b.Sequence(root, {"a", "b", "c"});
  Copy c(b.Build());
  Transition<TB>* a_to_b = nullptr;
  for (Transition<TB>& row : c.transitions) {
    if (row.source == t[0]) a_to_b = &row;
  }
  ASSERT_NE(a_to_b, nullptr);
  ASSERT_EQ(a_to_b->path_count, 1);
  ASSERT_EQ(a_to_b->entry_count, 1);
  c.lists[static_cast<size_t>(a_to_b->list_first)] = t[2];
  c.lists[static_cast<size_t>(a_to_b->list_first + 1)] = t[2];
  TB bb;
  ManualClock clock;
  Machine<TB> m(c.chart, bb, clock);
  ASSERT_TRUE(m.IsValid());
  Recorder rec;
  m.SetObserver(&rec);
  m.Start();
  m.Step();  // start -> a; a -> b waits (rule 13(a))
  rec.lines.clear();
  m.Step();
  ASSERT_GE(rec.lines.size(), 3u);
  EXPECT_EQ(rec.lines[0], "transition a->b");
  EXPECT_EQ(rec.lines[1], "exit m/a");
  EXPECT_EQ(rec.lines[2], "enter m/c");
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
