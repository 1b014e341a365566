// Rules: instances of one chart in one process have their own blackboards, timers, queues and configurations.
#include <gtest/gtest.h>

#include "test_chart.h"
#include "thesis_charts.h"

namespace kse::rt::testing {
namespace {

bool Expired(TB& /*bb*/, const Engine& k) { return k.TimeoutCheck(0); }
void Arm100(TB& /*bb*/, Engine& k) { k.TimeoutAction(0, 100); }

TEST(MultipleInstances, TwoInstancesDoNotInterfere) {
  ChartBuilder b("m");
  b.Events({"e"});
  b.Timers({"t"});
  const StateId root = b.Or(kNoState, "m");
  const auto t = b.Sequence(root, {"a", "b", "c"});
  b.SetActivity(t[0], &Act<1>);
  b.SetActivity(t[1], &Act<2>);
  b.SetActivity(t[2], &Act<3>);
  b.On(t[0], t[1], 0);
  b.SetAction(t[0], t[1], &Arm100);
  b.SetGuard(t[1], t[2], &Expired);
  b.SetGuard(t[2], b.Child(root, "end"), &Flag<15>);
  const Chart<TB>& chart = b.Build();
  TB bb1, bb2;
  ManualClock clock;
  Machine<TB> one(chart, bb1, clock);
  Machine<TB> two(chart, bb2, clock);
  one.Start();
  two.Start();
  one.Step();
  two.Step();
  one.Post(0);  // only `one` gets the event and arms its timer
  one.Step();
  two.Step();
  EXPECT_EQ(Config(one), "m/b");
  EXPECT_EQ(Config(two), "m/a");
  clock.Advance(100);
  one.Step();
  two.Step();
  EXPECT_EQ(Config(one), "m/c");
  EXPECT_EQ(Config(two), "m/a");
  EXPECT_FALSE(two.TimeoutCheck(0));
  EXPECT_EQ(Order(bb1), "1 2 3");
  EXPECT_EQ(Order(bb2), "1");
}

TEST(MultipleInstances, TwoWumpiesShareOneChartTable) {
  ChartBuilder b("wumpie");
  const Wumpie w = BuildWumpie(b);
  const Chart<TB>& chart = b.Build();
  TB bb1, bb2;
  bb2.flag[1] = true;  // the second agent does not play
  ManualClock clock;
  Machine<TB> one(chart, bb1, clock);
  Machine<TB> two(chart, bb2, clock);
  EXPECT_EQ(&one.chart(), &two.chart());
  one.Start();
  two.Start();
  for (int i = 0; i < 3; ++i) {
    one.Step();
    two.Step();
  }
  EXPECT_EQ(bb1.runs[10], 3);  // forward, once per step
  EXPECT_EQ(bb1.runs[3], 0);
  EXPECT_EQ(bb2.runs[3], 3);  // NoPlay, once per step
  EXPECT_EQ(bb2.runs[10], 0);
  EXPECT_EQ(bb1.runs[2], 3);  // percept
  EXPECT_EQ(bb2.runs[2], 0);
  EXPECT_TRUE(one.IsActive(w.play_or_no_play));
  EXPECT_TRUE(two.IsActive(w.play_or_no_play));
}

}  // namespace
}  // namespace kse::rt::testing
