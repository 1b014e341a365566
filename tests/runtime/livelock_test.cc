// Rules: a step fires a bounded number of transitions; exceeding the bound is reported (E200) and
// leaves a consistent machine; an activity-free loop advances one iteration per step instead of spinning.
#include <gtest/gtest.h>

#include "test_chart.h"

namespace kse::rt::testing {
namespace {

/// m = X* with X = [y], where y is not taken: X completes at once, so its loop would spin without
/// ever running an activity; the "no state entered twice in one step" rule stops it.
const Chart<TB>& Spinner(ChartBuilder& b) {
  const StateId root = b.Or(kNoState, "m");
  const StateId x = b.Star(root, "X", Kind::kOr);
  b.SetGuard(b.Child(root, "condition"), x, &True);
  b.SetGuard(x, x, &NotFlag<15>);
  b.SetGuard(x, b.Child(root, "end"), &Flag<15>);
  const StateId y = b.Option(x, "y");
  b.SetGuard(b.Child(x, "condition"), y, &Flag<14>);
  return b.Build();
}

/// Twenty empty composites in sequence: all complete in one step, 41 transitions.
const Chart<TB>& LongChain(ChartBuilder& b) {
  const StateId root = b.Or(kNoState, "m");
  std::vector<std::string> names;
  std::vector<Kind> kinds;
  for (int i = 0; i < 20; ++i) {
    names.push_back("c" + std::to_string(i));
    kinds.push_back(Kind::kOr);
  }
  const auto cs = b.Sequence(root, names, kinds);
  for (StateId c : cs) b.Tr(b.Add(Kind::kStart, c, "start"), b.Add(Kind::kEnd, c, "end"));
  return b.Build();
}

TEST(Livelock, ActivityFreeLoopAdvancesOneIterationPerStep) {
  ChartBuilder b("m");
  TB bb;
  ManualClock clock;
  ErrorLog errors;
  Recorder rec;
  Machine<TB> m(Spinner(b), bb, clock);
  errors.Attach(m);
  m.SetObserver(&rec);
  m.Start();
  for (int i = 0; i < 5; ++i) EXPECT_EQ(m.Step().status, StepStatus::kProgressed);
  int loops = 0;
  for (const std::string& line : rec.lines) loops += line == "transition X->X";
  EXPECT_EQ(loops, 4);  // step 1 enters X; steps 2..5 loop once each
  EXPECT_TRUE(errors.ids.empty());
  bb.flag[15] = true;
  EXPECT_EQ(m.Step().status, StepStatus::kFinished);
}

TEST(Livelock, LongLegalChainIsNotLivelock) {
  ChartBuilder b("m");
  TB bb;
  ManualClock clock;
  ErrorLog errors;
  Machine<TB> m(LongChain(b), bb, clock);
  errors.Attach(m);
  m.Start();
  const StepResult r = m.Step();
  EXPECT_EQ(r.status, StepStatus::kFinished);
  EXPECT_EQ(r.fired, 41);
  EXPECT_TRUE(errors.ids.empty());
}

TEST(Livelock, LivelockIsReported) {
  ChartBuilder b("m");
  TB bb;
  ManualClock clock;
  ErrorLog errors;
  Options options;
  options.max_microsteps = 10;
  Machine<TB> m(LongChain(b), bb, clock, options);
  errors.Attach(m);
  m.Start();
  const StepResult r = m.Step();
  EXPECT_EQ(r.status, StepStatus::kError);
  EXPECT_EQ(r.fired, 10);
  ASSERT_EQ(errors.ids, std::vector<ErrorId>{ErrorId::kLivelock});
  EXPECT_NE(errors.texts[0].find("more than 10 transitions in one step"), std::string::npos) << errors.texts[0];
}

TEST(Livelock, MachineStaysConsistentAfterLivelock) {
  ChartBuilder b("m");
  TB bb;
  ManualClock clock;
  ErrorLog errors;
  Options options;
  options.max_microsteps = 10;
  Machine<TB> m(LongChain(b), bb, clock, options);
  errors.Attach(m);
  m.Start();
  m.Step();
  EXPECT_TRUE(m.IsRunning());
  ASSERT_EQ(m.ActiveConfiguration().size(), 1u);
  EXPECT_EQ(Config(m), "m/c4/end");  // 10 transitions: start->c0, then c0..c4 entered and completed
  int steps = 1;
  while (m.Step().status == StepStatus::kError && steps < 10) ++steps;  // the rest, 10 at a time
  EXPECT_EQ(steps, 4);
  EXPECT_TRUE(m.IsFinished());
}

}  // namespace
}  // namespace kse::rt::testing
