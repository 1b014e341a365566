// Rules: AND regions step independently (one activity each per step), |x~|n, AND completion and exit.
#include <gtest/gtest.h>

#include "test_chart.h"

namespace kse::rt::testing {
namespace {

TEST(AndStates, ReplicatedForeverRunsOneActivityPerRegionPerStep) {
  // team = |player~|3, wrapped as the root's whole right-hand side: root start -> R -> end, R = AND.
  ChartBuilder b("team");
  const StateId root = b.Or(kNoState, "team");
  const auto r = b.Sequence(root, {"|player~|3"}, {Kind::kOr});
  const auto copies = b.Replicate(r[0], "player", 3);
  b.SetActivity(copies[0], &Act<1>);
  b.SetActivity(copies[1], &Act<2>);
  b.SetActivity(copies[2], &Act<3>);
  TB bb;
  ManualClock clock;
  Machine<TB> m(b.Build(), bb, clock);
  m.Start();
  for (int i = 0; i < 4; ++i) EXPECT_EQ(m.Step().status, StepStatus::kProgressed);
  EXPECT_EQ(Order(bb), "1 2 3 1 2 3 1 2 3 1 2 3");
  EXPECT_EQ(Config(m, "team/|player~|3/"), "player#1/player, player#2/player, player#3/player");
}

TEST(AndStates, ParallelCompletesWhenEveryRegionEnds) {
  ChartBuilder b("m");
  const StateId root = b.Or(kNoState, "m");
  const auto terms = b.Parallel(root, {"x", "y"});
  const StateId conj = b.Child(root, "parallel");
  b.SetGuard(terms[0], b.Child(b.Child(conj, "region1"), "end"), &Flag<0>);
  b.SetGuard(terms[1], b.Child(b.Child(conj, "region2"), "end"), &Flag<1>);
  TB bb;
  ManualClock clock;
  Machine<TB> m(b.Build(), bb, clock);
  m.Start();
  m.Step();
  bb.flag[0] = true;
  m.Step();
  EXPECT_EQ(Config(m), "m/parallel/region1/end, m/parallel/region2/y");  // region 1 done: not enough
  bb.flag[1] = true;
  EXPECT_EQ(m.Step().status, StepStatus::kFinished);
}

TEST(AndStates, OneEventFiresInEveryRegion) {
  ChartBuilder b("m");
  b.Events({"go"});
  const StateId root = b.Or(kNoState, "m");
  const auto terms = b.Parallel(root, {"x", "y"});
  const StateId conj = b.Child(root, "parallel");
  b.On(terms[0], b.Child(b.Child(conj, "region1"), "end"), 0);
  b.On(terms[1], b.Child(b.Child(conj, "region2"), "end"), 0);
  TB bb;
  ManualClock clock;
  Machine<TB> m(b.Build(), bb, clock);
  m.Start();
  m.Step();
  m.Post(0);
  EXPECT_EQ(m.Step().status, StepStatus::kFinished);
}

TEST(AndStates, TransitionOutOfRegionExitsWholeAnd) {
  ChartBuilder b("m");
  b.Events({"e"});
  const StateId root = b.Or(kNoState, "m");
  const StateId start = b.Add(Kind::kStart, root, "start");
  const StateId conj = b.Add(Kind::kAnd, root, "P");
  const StateId out = b.Basic(root, "out", &Act<9>);
  b.Add(Kind::kEnd, root, "end");
  b.Tr(start, conj);
  StateId p = kNoState;
  for (int k = 1; k <= 2; ++k) {
    const StateId region = b.Or(conj, "r" + std::to_string(k));
    const StateId x = b.Forever(region, "x");
    b.SetActivity(x, k == 1 ? &Act<1> : &Act<2>);
    if (k == 1) p = x;
  }
  b.Tr(p, out, nullptr, nullptr, 0);
  TB bb;
  ManualClock clock;
  Recorder rec;
  Machine<TB> m(b.Build(), bb, clock);
  m.Start();
  m.Step();
  m.SetObserver(&rec);
  m.Post(0);
  m.Step();
  EXPECT_EQ(Config(m), "m/out");
  const std::vector<std::string> want = {"transition x->out", "exit m/P/r2/x", "exit m/P/r2", "exit m/P/r1/x",
                                         "exit m/P/r1",       "exit m/P",      "enter m/out", "event e consumed"};
  EXPECT_EQ(rec.lines, want);
  EXPECT_EQ(Order(bb), "1 2 9");  // region 2 did not step after the AND was left
}

}  // namespace
}  // namespace kse::rt::testing
