// Rules: the observer sees entries, exits, transitions, events and timers; none is called when detached.
#include <gtest/gtest.h>

#include "test_chart.h"
#include "thesis_charts.h"

namespace kse::rt::testing {
namespace {

bool Expired(TB& /*bb*/, const Engine& k) { return k.TimeoutCheck(0); }
void Arm10(TB& /*bb*/, Engine& k) { k.TimeoutAction(0, 10); }

const Chart<TB>& Timed(ChartBuilder& b) {
  b.Events({"e"});
  b.Timers({"t"});
  const StateId root = b.Or(kNoState, "m");
  const auto t = b.Sequence(root, {"a", "b"});
  b.SetAction(b.Child(root, "start"), t[0], &Arm10);
  b.SetGuard(t[0], t[1], &Expired);
  b.SetGuard(t[1], b.Child(root, "end"), &Flag<15>);
  return b.Build();
}

TEST(Observer, ReportsEnteredExitedTransitionEventAndTimer) {
  ChartBuilder b("m");
  TB bb;
  ManualClock clock;
  Recorder rec;
  Machine<TB> m(Timed(b), bb, clock);
  m.SetObserver(&rec);
  m.Start();
  m.Step();
  clock.Advance(10);
  m.Post(0);
  m.Step();
  const std::vector<std::string> want = {
      "enter m", "enter m/start", "transition start->a", "exit m/start", "enter m/a",  // start, step 1
      "timer t", "transition a->b", "exit m/a", "enter m/b", "event e discarded",      // step 2
  };
  EXPECT_EQ(rec.lines, want);
}

TEST(Observer, TimerFiredOncePerArming) {
  ChartBuilder b("m");
  TB bb;
  ManualClock clock;
  Recorder rec;
  Machine<TB> m(Timed(b), bb, clock);
  m.Start();
  m.Step();
  m.SetObserver(&rec);
  for (int i = 0; i < 5; ++i) {
    clock.Advance(10);
    m.Step();
  }
  int timers = 0;
  for (const std::string& line : rec.lines) timers += line == "timer t";
  EXPECT_EQ(timers, 1);
  m.TimeoutAction(0, 10);
  clock.Advance(10);
  m.Step();
  timers = 0;
  for (const std::string& line : rec.lines) timers += line == "timer t";
  EXPECT_EQ(timers, 2);
}

TEST(Observer, DetachedObserverIsNotCalled) {
  ChartBuilder b("m");
  TB bb;
  ManualClock clock;
  Recorder rec;
  Machine<TB> m(Timed(b), bb, clock);
  m.SetObserver(&rec);
  m.Start();
  const size_t after_start = rec.lines.size();
  m.SetObserver(nullptr);
  m.Step();
  clock.Advance(10);
  m.Step();
  m.Stop();
  EXPECT_EQ(rec.lines.size(), after_start);
}

TEST(Observer, StepIsDeterministic) {
  auto run = [] {
    ChartBuilder b("wumpie");
    BuildWumpie(b);
    TB bb;
    ManualClock clock;
    Recorder rec;
    Machine<TB> m(b.Build(), bb, clock);
    m.SetObserver(&rec);
    m.Start();
    for (int i = 0; i < 6; ++i) {
      bb.flag[2] = i % 2 == 1;
      bb.flag[3] = i == 3;
      bb.flag[0] = i == 5;
      m.Step();
    }
    rec.lines.push_back(m.ConfigurationText());
    return rec.lines;
  };
  const std::vector<std::string> first = run();
  EXPECT_GT(first.size(), 50u);
  EXPECT_EQ(first, run());
}

}  // namespace
}  // namespace kse::rt::testing
