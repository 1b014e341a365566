// Rules: activities once per entry, completion of composites, one activity per region per step, finishing.
#include <gtest/gtest.h>

#include "test_chart.h"
#include "thesis_charts.h"

namespace kse::rt::testing {
namespace {

TEST(Completion, StartEntersRootStartWithoutFiring) {
  ChartBuilder b("m");
  const StateId root = b.Or(kNoState, "m");
  const auto t = b.Sequence(root, {"a"});
  b.SetActivity(t[0], &Act<1>);
  TB bb;
  ManualClock clock;
  Machine<TB> m(b.Build(), bb, clock);
  m.Start();
  EXPECT_TRUE(m.IsRunning());
  EXPECT_EQ(Config(m), "m/start");
  EXPECT_EQ(bb.runs[1], 0);
  EXPECT_EQ(m.Step().status, StepStatus::kFinished);
  EXPECT_EQ(bb.runs[1], 1);
}

TEST(Completion, ActivityRunsOncePerEntry) {
  ChartBuilder b("m");
  const StateId root = b.Or(kNoState, "m");
  const auto t = b.Sequence(root, {"a"});
  b.SetActivity(t[0], &Act<1>);
  b.SetGuard(t[0], b.Child(root, "end"), &Flag<0>);
  TB bb;
  ManualClock clock;
  Machine<TB> m(b.Build(), bb, clock);
  m.Start();
  for (int i = 0; i < 5; ++i) EXPECT_EQ(m.Step().status, i == 0 ? StepStatus::kProgressed : StepStatus::kIdle);
  EXPECT_EQ(bb.runs[1], 1);
  EXPECT_EQ(Config(m), "m/a");
  bb.flag[0] = true;
  EXPECT_EQ(m.Step().status, StepStatus::kFinished);
  EXPECT_EQ(bb.runs[1], 1);
}

TEST(Completion, BasicStateCompletesOnEntry) {
  ChartBuilder b("m");
  const StateId root = b.Or(kNoState, "m");
  b.Sequence(root, {"a"});
  TB bb;
  ManualClock clock;
  Machine<TB> m(b.Build(), bb, clock);
  m.Start();
  const StepResult r = m.Step();
  EXPECT_EQ(r.status, StepStatus::kFinished);
  EXPECT_EQ(r.fired, 2);  // start->a, a->end
}

TEST(Completion, EventlessTransitionOutOfCompositeWaitsForEnd) {
  ChartBuilder b("m");
  const StateId root = b.Or(kNoState, "m");
  const auto t = b.Sequence(root, {"X", "b"}, {Kind::kOr, Kind::kBasic});
  const auto inner = b.Sequence(t[0], {"x1"});
  b.SetGuard(inner[0], b.Child(t[0], "end"), &Flag<0>);
  b.SetActivity(inner[0], &Act<1>);
  b.SetActivity(t[1], &Act<2>);
  TB bb;
  ManualClock clock;
  Machine<TB> m(b.Build(), bb, clock);
  m.Start();
  m.Step();
  EXPECT_EQ(Config(m), "m/X/x1");
  for (int i = 0; i < 3; ++i) m.Step();
  EXPECT_EQ(Config(m), "m/X/x1");  // X has not completed: X->b waits
  EXPECT_EQ(bb.runs[2], 0);
  bb.flag[0] = true;
  EXPECT_EQ(m.Step().status, StepStatus::kFinished);  // x1->end, X->b (b runs), b->end
  EXPECT_EQ(Order(bb), "1 2");
}

TEST(Completion, OneActivityPerRegionPerStep) {
  ChartBuilder b("m");
  const StateId root = b.Or(kNoState, "m");
  const auto t = b.Sequence(root, {"a", "b", "c"});
  b.SetActivity(t[0], &Act<1>);
  b.SetActivity(t[1], &Act<2>);
  b.SetActivity(t[2], &Act<3>);
  TB bb;
  ManualClock clock;
  Machine<TB> m(b.Build(), bb, clock);
  m.Start();
  m.Step();
  EXPECT_EQ(Order(bb), "1");
  EXPECT_EQ(Config(m), "m/a");
  m.Step();
  EXPECT_EQ(Order(bb), "1 2");
  EXPECT_EQ(m.Step().status, StepStatus::kFinished);  // c runs, then c->end needs no activity
  EXPECT_EQ(Order(bb), "1 2 3");
}

TEST(Completion, NestedRegionsEachRunOneActivityPerStep) {
  ChartBuilder b("wumpie");
  const Wumpie w = BuildWumpie(b);
  TB bb;
  ManualClock clock;
  Machine<TB> m(b.Build(), bb, clock);
  m.Start();
  m.Step();
  // init (root region), percept (Play's region) and forward (Move's region) in the first step; the
  // + loop's next iteration waits: (Play|NoPlay) was already entered in this step.
  EXPECT_EQ(Order(bb), "1 2 10");
  EXPECT_EQ(Config(m, "wumpie/(Play|NoPlay)+/(Play|NoPlay)/"), "end");
  m.Step();
  EXPECT_EQ(Order(bb), "1 2 10 2 10");
  (void)w;
}

TEST(Completion, RootEndFinishesMachine) {
  ChartBuilder b("m");
  const StateId root = b.Or(kNoState, "m");
  b.Sequence(root, {"a"});
  TB bb;
  ManualClock clock;
  Machine<TB> m(b.Build(), bb, clock);
  m.Start();
  EXPECT_EQ(m.Step().status, StepStatus::kFinished);
  EXPECT_FALSE(m.IsRunning());
  EXPECT_TRUE(m.IsFinished());
  EXPECT_EQ(Config(m), "m/end");
  const StepResult again = m.Step();
  EXPECT_EQ(again.status, StepStatus::kFinished);
  EXPECT_EQ(again.fired, 0);
  m.Stop();
  EXPECT_EQ(Config(m), "");
  EXPECT_EQ(m.Step().status, StepStatus::kNotRunning);
}

TEST(Completion, PlusLoopAdvancesOneIterationPerStep) {
  ChartBuilder b("m");
  const StateId root = b.Or(kNoState, "m");
  const StateId x = b.Plus(root, "x");
  b.SetActivity(x, &Act<1>);
  b.SetGuard(x, x, &NotFlag<0>);
  b.SetGuard(x, b.Child(root, "end"), &Flag<0>);
  TB bb;
  ManualClock clock;
  Machine<TB> m(b.Build(), bb, clock);
  m.Start();
  for (int i = 0; i < 5; ++i) EXPECT_EQ(m.Step().status, StepStatus::kProgressed);
  EXPECT_EQ(bb.runs[1], 5);
  bb.flag[0] = true;
  EXPECT_EQ(m.Step().status, StepStatus::kFinished);
  EXPECT_EQ(bb.runs[1], 5);
}

TEST(Completion, StarLoopAdvancesOneIterationPerStep) {
  ChartBuilder b("m");
  const StateId root = b.Or(kNoState, "m");
  const StateId x = b.Star(root, "x");
  const StateId cond = b.Child(root, "condition");
  const StateId end = b.Child(root, "end");
  b.SetActivity(x, &Act<1>);
  b.SetGuard(cond, x, &NotFlag<0>);
  b.SetGuard(x, x, &NotFlag<0>);
  b.SetGuard(x, end, &Flag<0>);
  TB bb;
  ManualClock clock;
  Machine<TB> m(b.Build(), bb, clock);
  m.Start();
  for (int i = 0; i < 4; ++i) m.Step();
  EXPECT_EQ(bb.runs[1], 4);
  bb.flag[0] = true;
  EXPECT_EQ(m.Step().status, StepStatus::kFinished);
  EXPECT_EQ(bb.runs[1], 4);
  // Zero iterations: the condition's else branch goes straight to END.
  TB bb2;
  bb2.flag[0] = true;
  Machine<TB> m2(b.Build(), bb2, clock);
  m2.Start();
  EXPECT_EQ(m2.Step().status, StepStatus::kFinished);
  EXPECT_EQ(bb2.runs[1], 0);
}

TEST(Completion, ForeverLoopAdvancesOneIterationPerStep) {
  ChartBuilder b("m");
  const StateId root = b.Or(kNoState, "m");
  const StateId x = b.Forever(root, "x");
  b.SetActivity(x, &Act<1>);
  TB bb;
  ManualClock clock;
  Machine<TB> m(b.Build(), bb, clock);
  m.Start();
  for (int i = 0; i < 10; ++i) {
    const StepResult r = m.Step();
    EXPECT_EQ(r.status, StepStatus::kProgressed);
    EXPECT_EQ(r.fired, 1);
  }
  EXPECT_EQ(bb.runs[1], 10);
}

TEST(Completion, DeferredTransitionBlocksLowerPriority) {
  ChartBuilder b("m");
  const StateId root = b.Or(kNoState, "m");
  const StateId x = b.Plus(root, "x");
  b.SetActivity(x, &Act<1>);
  b.SetGuard(x, x, &NotFlag<0>);  // x -> end stays unguarded: the else
  TB bb;
  ManualClock clock;
  Machine<TB> m(b.Build(), bb, clock);
  m.Start();
  for (int i = 0; i < 3; ++i) {
    m.Step();
    EXPECT_EQ(Config(m), "m/x") << "the deferred loop must not fall through to END";
  }
  EXPECT_EQ(bb.runs[1], 3);
  bb.flag[0] = true;
  EXPECT_EQ(m.Step().status, StepStatus::kFinished);
}

TEST(Completion, CompositeLoopAdvancesOneActivityPerRegionPerStep) {
  ChartBuilder b("m");
  const StateId root = b.Or(kNoState, "m");
  const StateId x = b.Plus(root, "(a.b)", Kind::kOr);
  const auto ab = b.Sequence(x, {"a", "b"});
  b.SetActivity(ab[0], &Act<1>);
  b.SetActivity(ab[1], &Act<2>);
  b.SetGuard(x, x, &NotFlag<0>);
  TB bb;
  ManualClock clock;
  Machine<TB> m(b.Build(), bb, clock);
  m.Start();
  for (int i = 0; i < 4; ++i) m.Step();
  EXPECT_EQ(Order(bb), "1 2 1 2");
  EXPECT_EQ(Config(m), "m/(a.b)/start");  // b->end, loop, and the next a waits for the next step
}

}  // namespace
}  // namespace kse::rt::testing
