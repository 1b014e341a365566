// The test hook: set a configuration directly, then fire one event (STYLE rule 13).
#include <gtest/gtest.h>

#include "test_chart.h"
#include "thesis_charts.h"

namespace kse::rt::testing {
namespace {

TEST(TestHook, SetConfigurationThenFireOneEvent) {
  ChartBuilder b("m");
  b.Events({"e"});
  const StateId root = b.Or(kNoState, "m");
  const auto t = b.Sequence(root, {"X", "out"}, {Kind::kOr, Kind::kBasic});
  b.On(t[0], t[1], 0);
  b.SetActivity(t[1], &Act<2>);
  b.SetGuard(t[1], b.Child(root, "end"), &Flag<15>);
  const auto inner = b.Sequence(t[0], {"x1", "x2"});
  b.SetActivity(inner[0], &Act<1>);
  b.SetGuard(inner[1], b.Child(t[0], "end"), &Flag<15>);
  TB bb;
  ManualClock clock;
  Recorder rec;
  Machine<TB> m(b.Build(), bb, clock);
  m.SetObserver(&rec);
  ASSERT_TRUE(m.SetConfigurationForTest({inner[1]}));
  EXPECT_TRUE(m.IsRunning());
  EXPECT_EQ(Config(m), "m/X/x2");
  EXPECT_TRUE(rec.lines.empty());  // silent: no entries, no activities
  EXPECT_EQ(Order(bb), "");
  m.Post(0);
  m.Step();
  EXPECT_EQ(Config(m), "m/out");
  EXPECT_EQ(rec.lines.front(), "transition X->out");
  EXPECT_EQ(Order(bb), "2");
}

TEST(TestHook, UnlistedRegionsRestAtStartAndConflictsAreRefused) {
  ChartBuilder b("wumpie");
  const Wumpie w = BuildWumpie(b);
  TB bb;
  ManualClock clock;
  Machine<TB> m(b.Build(), bb, clock);
  ASSERT_TRUE(m.SetConfigurationForTest({w.play}));
  EXPECT_EQ(Config(m), "wumpie/(Play|NoPlay)+/(Play|NoPlay)/Play/start");
  EXPECT_FALSE(m.SetConfigurationForTest({w.moves[0], w.moves[1]}));  // siblings in Move
  EXPECT_FALSE(m.IsRunning());
  ASSERT_TRUE(m.SetConfigurationForTest({w.moves[1]}));  // turnLeft
  m.Step();
  // turnLeft's iteration unwinds, the + loop starts the next one (percept, forward), and
  // forward -> Move/end waits: Move/end was already entered in this step (rule 13).
  EXPECT_EQ(Config(m), "wumpie/(Play|NoPlay)+/(Play|NoPlay)/Play/Move/forward");
  EXPECT_EQ(Order(bb), "2 10");
}

}  // namespace
}  // namespace kse::rt::testing
