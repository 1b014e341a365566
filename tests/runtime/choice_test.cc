// Rules: a compound transition through a CONDITION fires only with an enabled branch; branch order; [x].
#include <gtest/gtest.h>

#include "test_chart.h"

namespace kse::rt::testing {
namespace {

void SetFlag0(TB& bb, Engine& /*k*/) { bb.flag[0] = true; }

struct ChoiceAB {
  ChartBuilder b{"m"};
  StateId root, cond, a, c;
  ChoiceAB() {
    root = b.Or(kNoState, "m");
    const auto t = b.Choice(root, {"a", "b"});
    a = t[0];
    c = t[1];
    cond = b.Child(root, "condition");
    b.SetActivity(a, &Act<1>);
    b.SetActivity(c, &Act<2>);
  }
};

TEST(Choice, ConditionFiresOnlyWithEnabledBranch) {
  ChoiceAB x;
  x.b.SetGuard(x.cond, x.a, &Flag<0>);
  x.b.SetGuard(x.cond, x.c, &Flag<1>);
  TB bb;
  ManualClock clock;
  Machine<TB> m(x.b.Build(), bb, clock);
  m.Start();
  EXPECT_EQ(m.Step().status, StepStatus::kIdle);
  EXPECT_EQ(Config(m), "m/start");  // start->condition did not fire: no branch was enabled
  bb.flag[1] = true;
  EXPECT_EQ(m.Step().status, StepStatus::kFinished);
  EXPECT_EQ(Order(bb), "2");
}

TEST(Choice, GuardedBranchesInModelOrder) {
  ChoiceAB x;
  x.b.SetGuard(x.cond, x.a, &Flag<0>);
  x.b.SetGuard(x.cond, x.c, &Flag<1>);
  TB bb;
  bb.flag[0] = bb.flag[1] = true;
  ManualClock clock;
  Machine<TB> m(x.b.Build(), bb, clock);
  m.Start();
  m.Step();
  EXPECT_EQ(Order(bb), "1");
}

TEST(Choice, UnguardedBranchIsElse) {
  ChoiceAB x;
  x.b.SetGuard(x.cond, x.c, &Flag<1>);  // a, first in model order, stays unguarded
  const Chart<TB>& chart = x.b.Build();
  ManualClock clock;
  TB with;
  with.flag[1] = true;
  Machine<TB> m1(chart, with, clock);
  m1.Start();
  m1.Step();
  EXPECT_EQ(Order(with), "2");
  TB without;
  Machine<TB> m2(chart, without, clock);
  m2.Start();
  m2.Step();
  EXPECT_EQ(Order(without), "1");
}

TEST(Choice, CompoundGuardsEvaluatedBeforeActions) {
  ChoiceAB x;
  x.b.SetAction(x.b.Child(x.root, "start"), x.cond, &SetFlag0);
  x.b.SetGuard(x.cond, x.c, &Flag<0>);  // sees flag 0 as it was before start->condition's action
  TB bb;
  ManualClock clock;
  Machine<TB> m(x.b.Build(), bb, clock);
  m.Start();
  m.Step();
  EXPECT_TRUE(bb.flag[0]);
  EXPECT_EQ(Order(bb), "1");
}

TEST(Choice, CompoundTransitionRunsSegmentsInOrder) {
  ChoiceAB x;
  x.b.SetAction(x.b.Child(x.root, "start"), x.cond, &Log<1>);
  x.b.SetAction(x.cond, x.a, &Log<2>);
  x.b.SetGuard(x.b.Child(x.root, "start"), x.cond, &True);
  Recorder rec;
  TB bb;
  bb.log = &rec.lines;
  ManualClock clock;
  Machine<TB> m(x.b.Build(), bb, clock);
  m.Start();
  rec.lines.clear();
  m.SetObserver(&rec);
  m.Step();
  const std::vector<std::string> want = {"transition start->condition", "exit m/start", "action 1",
                                         "transition condition->a",     "action 2",     "enter m/a",
                                         "transition a->end",           "exit m/a",     "enter m/end"};
  EXPECT_EQ(rec.lines, want);
}

TEST(Choice, BranchIntoConditionNeedsItsOwnBranch) {
  ChartBuilder b("m");
  const StateId root = b.Or(kNoState, "m");
  const StateId start = b.Add(Kind::kStart, root, "start");
  const StateId c1 = b.Add(Kind::kCondition, root, "c1");
  const StateId c2 = b.Add(Kind::kCondition, root, "c2");
  const StateId a = b.Basic(root, "a", &Act<1>);
  const StateId other = b.Basic(root, "b", &Act<2>);
  const StateId end = b.Add(Kind::kEnd, root, "end");
  b.Tr(start, c1);
  b.Tr(c1, c2, &Flag<0>);
  b.Tr(c1, other);
  b.Tr(c2, a, &Flag<1>);
  b.Tr(a, end);
  b.Tr(other, end);
  const Chart<TB>& chart = b.Build();
  ManualClock clock;
  TB dead_end;
  dead_end.flag[0] = true;  // c1->c2 holds, but c2 has no enabled branch: c1 takes its else
  Machine<TB> m1(chart, dead_end, clock);
  m1.Start();
  m1.Step();
  EXPECT_EQ(Order(dead_end), "2");
  TB through;
  through.flag[0] = through.flag[1] = true;
  Machine<TB> m2(chart, through, clock);
  m2.Start();
  m2.Step();
  EXPECT_EQ(Order(through), "1");
}

TEST(Choice, OptionalTemplateSkipsOrEnters) {
  ChartBuilder b("m");
  const StateId root = b.Or(kNoState, "m");
  const StateId x = b.Option(root, "x");
  b.SetActivity(x, &Act<1>);
  b.SetGuard(b.Child(root, "condition"), x, &Flag<0>);
  const Chart<TB>& chart = b.Build();
  ManualClock clock;
  TB skip;
  Machine<TB> m1(chart, skip, clock);
  m1.Start();
  EXPECT_EQ(m1.Step().status, StepStatus::kFinished);
  EXPECT_EQ(skip.runs[1], 0);
  TB enter;
  enter.flag[0] = true;
  Machine<TB> m2(chart, enter, clock);
  m2.Start();
  EXPECT_EQ(m2.Step().status, StepStatus::kFinished);
  EXPECT_EQ(enter.runs[1], 1);
}

}  // namespace
}  // namespace kse::rt::testing
