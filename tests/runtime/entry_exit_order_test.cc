// Rules: exit inner to outer up to the LCA, then the action, then entry outer to inner; self-transitions.
#include <gtest/gtest.h>

#include "test_chart.h"

namespace kse::rt::testing {
namespace {

TEST(EntryExitOrder, ExitInnerToOuterThenActionThenEntryOuterToInner) {
  ChartBuilder b("m");
  b.Events({"e"});
  const StateId root = b.Or(kNoState, "m");
  const StateId start = b.Add(Kind::kStart, root, "start");
  const StateId big_a = b.Or(root, "A");
  const StateId big_b = b.Or(root, "B");
  b.Add(Kind::kEnd, root, "end");
  b.Tr(start, big_a);
  const StateId as = b.Add(Kind::kStart, big_a, "start");
  const StateId a1 = b.Or(big_a, "A1");
  b.Tr(as, a1);
  const StateId a1s = b.Add(Kind::kStart, a1, "start");
  const StateId a = b.Basic(a1, "a");
  b.Tr(a1s, a);
  b.Add(Kind::kStart, big_b, "start");
  const StateId b1 = b.Or(big_b, "B1");
  b.Add(Kind::kStart, b1, "start");
  const StateId target = b.Basic(b1, "b", &Act<1>);
  b.Tr(a, target, nullptr, &Log<1>, 0);
  Recorder rec;
  TB bb;
  bb.log = &rec.lines;
  ManualClock clock;
  Machine<TB> m(b.Build(), bb, clock);
  m.Start();
  m.Step();
  EXPECT_EQ(Config(m), "m/A/A1/a");
  m.SetObserver(&rec);
  m.Post(0);
  m.Step();
  const std::vector<std::string> want = {
      "transition a->b", "exit m/A/A1/a", "exit m/A/A1", "exit m/A",    "action 1",
      "enter m/B",       "enter m/B/B1",  "enter m/B/B1/b", "event e consumed"};
  EXPECT_EQ(rec.lines, want);
  EXPECT_EQ(Config(m), "m/B/B1/b");  // explicit entry: B's and B1's STARTs are not entered
}

TEST(EntryExitOrder, SelfTransitionExitsAndReenters) {
  ChartBuilder b("m");
  b.Events({"e"});
  const StateId root = b.Or(kNoState, "m");
  const StateId x = b.Forever(root, "x");
  b.SetActivity(x, &Act<1>);
  b.On(x, x, 0);
  Recorder rec;
  TB bb;
  ManualClock clock;
  Machine<TB> m(b.Build(), bb, clock);
  m.Start();
  m.Step();
  m.SetObserver(&rec);
  m.Step();
  EXPECT_EQ(bb.runs[1], 1);  // no event: the loop waits
  m.Post(0);
  m.Step();
  EXPECT_EQ(bb.runs[1], 2);
  const std::vector<std::string> want = {"transition x->x", "exit m/x", "enter m/x", "event e consumed"};
  EXPECT_EQ(rec.lines, want);
}

TEST(EntryExitOrder, OrSelfLoopRestartsAtStart) {
  ChartBuilder b("m");
  b.Events({"e"});
  const StateId root = b.Or(kNoState, "m");
  const StateId x = b.Forever(root, "X", Kind::kOr);
  b.On(x, x, 0);
  const auto inner = b.Sequence(x, {"x1", "x2"});
  b.SetActivity(inner[0], &Act<1>);
  b.SetActivity(inner[1], &Act<2>);
  b.SetGuard(inner[1], b.Child(x, "end"), &Flag<15>);
  Recorder rec;
  TB bb;
  ManualClock clock;
  Machine<TB> m(b.Build(), bb, clock);
  m.Start();
  m.Step();
  m.Step();
  EXPECT_EQ(Config(m), "m/X/x2");
  m.SetObserver(&rec);
  m.Post(0);
  m.Step();
  const std::vector<std::string> want = {"transition X->X",     "exit m/X/x2",  "exit m/X",
                                         "enter m/X",           "enter m/X/start", "transition start->x1",
                                         "exit m/X/start",      "enter m/X/x1", "event e consumed"};
  EXPECT_EQ(rec.lines, want);
  EXPECT_EQ(Order(bb), "1 2 1");
}

TEST(EntryExitOrder, AndEntryInModelOrderExitInReverse) {
  ChartBuilder b("m");
  b.Events({"e"});
  const StateId root = b.Or(kNoState, "m");
  const StateId par = b.Or(root, "P");
  b.Tr(b.Add(Kind::kStart, root, "start"), par);
  b.Tr(par, b.Add(Kind::kEnd, root, "end"));
  const auto terms = b.Parallel(par, {"p", "q"});
  const StateId conj = b.Child(par, "parallel");
  b.On(conj, b.Child(par, "end"), 0);
  b.SetGuard(terms[0], b.Child(b.Child(conj, "region1"), "end"), &Flag<15>);
  b.SetGuard(terms[1], b.Child(b.Child(conj, "region2"), "end"), &Flag<15>);
  Recorder rec;
  TB bb;
  ManualClock clock;
  Machine<TB> m(b.Build(), bb, clock);
  m.SetObserver(&rec);
  m.Start();
  const std::vector<std::string> start = {"enter m", "enter m/start"};
  EXPECT_EQ(rec.lines, start);
  rec.lines.clear();
  m.Step();
  const std::vector<std::string> entry = {
      "transition start->P",
      "exit m/start",
      "enter m/P",
      "enter m/P/start",
      "transition start->parallel",
      "exit m/P/start",
      "enter m/P/parallel",
      "enter m/P/parallel/region1",
      "enter m/P/parallel/region1/start",
      "enter m/P/parallel/region2",
      "enter m/P/parallel/region2/start",
      "transition start->p",
      "exit m/P/parallel/region1/start",
      "enter m/P/parallel/region1/p",
      "transition start->q",
      "exit m/P/parallel/region2/start",
      "enter m/P/parallel/region2/q",
  };
  EXPECT_EQ(rec.lines, entry);
  rec.lines.clear();
  m.Post(0);
  m.Step();
  const std::vector<std::string> exit = {
      "transition parallel->end",
      "exit m/P/parallel/region2/q",
      "exit m/P/parallel/region2",
      "exit m/P/parallel/region1/p",
      "exit m/P/parallel/region1",
      "exit m/P/parallel",
      "enter m/P/end",
      "transition P->end",
      "exit m/P/end",
      "exit m/P",
      "enter m/end",
      "event e consumed",
  };
  EXPECT_EQ(rec.lines, exit);
}

TEST(EntryExitOrder, StopExitsEverythingInnerToOuter) {
  ChartBuilder b("m");
  const StateId root = b.Or(kNoState, "m");
  const StateId x = b.Forever(root, "X", Kind::kOr);
  b.Forever(x, "x");
  Recorder rec;
  TB bb;
  ManualClock clock;
  Machine<TB> m(b.Build(), bb, clock);
  m.Start();
  m.Step();
  m.SetObserver(&rec);
  m.Stop();
  const std::vector<std::string> want = {"exit m/X/x", "exit m/X", "exit m"};
  EXPECT_EQ(rec.lines, want);
  EXPECT_FALSE(m.IsRunning());
}

}  // namespace
}  // namespace kse::rt::testing
