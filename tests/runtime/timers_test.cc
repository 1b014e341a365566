// Rules: TimeoutAction arms, TimeoutCheck holds from expiry until re-armed; the injected clock.
#include <gtest/gtest.h>

#include <limits>

#include "test_chart.h"

namespace kse::rt::testing {
namespace {

constexpr std::int64_t kMax = std::numeric_limits<std::int64_t>::max();

bool Expired(TB& /*bb*/, const Engine& k) { return k.TimeoutCheck(0); }
void Arm250(TB& /*bb*/, Engine& k) { k.TimeoutAction(0, 250); }

/// The Kouretes idiom: START -> x : /TimeoutAction.t.250 ; x -> x : [TimeoutCheck(t)]/TimeoutAction.t.250
const Chart<TB>& Throttled(ChartBuilder& b) {
  b.Timers({"t"});
  const StateId root = b.Or(kNoState, "m");
  const StateId x = b.Forever(root, "x");
  b.SetActivity(x, &Act<1>);
  b.SetAction(b.Child(root, "start"), x, &Arm250);
  b.SetGuard(x, x, &Expired);
  b.SetAction(x, x, &Arm250);
  return b.Build();
}

TEST(Timers, TimeoutCheckFalseUntilArmedAndExpired) {
  ChartBuilder b("m");
  TB bb;
  ManualClock clock(1000);
  Machine<TB> m(Throttled(b), bb, clock);
  m.Start();
  EXPECT_FALSE(m.TimeoutCheck(0));  // never armed
  m.Step();                         // arms t at 1000 for 250 ms
  EXPECT_FALSE(m.TimeoutCheck(0));
  clock.Set(1249);
  m.Step();
  EXPECT_FALSE(m.TimeoutCheck(0));
}

TEST(Timers, TimeoutCheckHoldsFromExpiryUntilRearmed) {
  ChartBuilder b("m");
  b.Timers({"t"});
  const StateId root = b.Or(kNoState, "m");
  b.Forever(root, "x");
  b.SetGuard(b.Child(root, "x"), b.Child(root, "x"), &Flag<15>);
  TB bb;
  ManualClock clock;
  Machine<TB> m(b.Build(), bb, clock);
  m.Start();
  m.Step();
  m.TimeoutAction(0, 100);
  for (std::int64_t t : {99, 100, 101, 5000}) {
    clock.Set(t);
    m.Step();
    EXPECT_EQ(m.TimeoutCheck(0), t >= 100) << "at " << t;
  }
  m.TimeoutAction(0, 100);  // re-armed at 5000
  EXPECT_FALSE(m.TimeoutCheck(0));
  clock.Set(5100);
  m.Step();
  EXPECT_TRUE(m.TimeoutCheck(0));
}

TEST(Timers, TimerThrottlesLoop) {
  ChartBuilder b("m");
  TB bb;
  ManualClock clock;
  Machine<TB> m(Throttled(b), bb, clock);
  m.Start();
  for (int i = 0; i <= 20; ++i) {  // 0, 50, ..., 1000 ms
    m.Step();
    clock.Advance(50);
  }
  EXPECT_EQ(bb.runs[1], 5);  // entry at 0, then at 250, 500, 750, 1000
}

TEST(Timers, HugeTimeoutSaturatesInsteadOfOverflowing) {
  ChartBuilder b("m");
  TB bb;
  ManualClock clock(kMax - 10);
  Machine<TB> m(Throttled(b), bb, clock);
  m.Start();
  m.Step();  // arms for 250 ms: saturates at INT64_MAX
  clock.Set(kMax - 1);
  m.Step();
  EXPECT_FALSE(m.TimeoutCheck(0));
  clock.Advance(kMax);  // saturates too
  EXPECT_EQ(clock.NowMs(), kMax);
  m.Step();
  EXPECT_TRUE(m.TimeoutCheck(0));
  m.TimeoutAction(0, kMax);
  EXPECT_TRUE(m.TimeoutCheck(0));  // now == INT64_MAX == saturated expiry
  EXPECT_EQ(SaturatingAdd(kMax, 1), kMax);
  EXPECT_EQ(SaturatingAdd(std::numeric_limits<std::int64_t>::min(), -1), std::numeric_limits<std::int64_t>::min());
}

TEST(Timers, ClockGoingBackwardsIsReported) {
  ChartBuilder b("m");
  TB bb;
  ManualClock clock(100);
  ErrorLog errors;
  Machine<TB> m(Throttled(b), bb, clock);
  errors.Attach(m);
  m.Start();
  m.Step();
  clock.Set(50);
  m.Step();
  ASSERT_EQ(errors.ids.size(), 1u);
  EXPECT_EQ(errors.ids[0], ErrorId::kClockWentBackwards);
  EXPECT_EQ(m.NowMs(), 100);  // the engine keeps the later time
  clock.Set(350);
  m.Step();
  EXPECT_EQ(m.NowMs(), 350);
  EXPECT_EQ(bb.runs[1], 2);  // the timer armed at 100 expired at 350
}

TEST(Timers, NegativeTimeoutIsReportedAndExpiresImmediately) {
  ChartBuilder b("m");
  TB bb;
  ManualClock clock;
  ErrorLog errors;
  Machine<TB> m(Throttled(b), bb, clock);
  errors.Attach(m);
  m.Start();
  m.Step();
  m.TimeoutAction(0, -5);
  EXPECT_TRUE(errors.Has(ErrorId::kNegativeTimeout));
  EXPECT_TRUE(m.TimeoutCheck(0));
}

TEST(Timers, BadTimerIdIsReported) {
  ChartBuilder b("m");
  TB bb;
  ManualClock clock;
  ErrorLog errors;
  Machine<TB> m(Throttled(b), bb, clock);
  errors.Attach(m);
  m.TimeoutAction(1, 10);
  EXPECT_FALSE(m.TimeoutCheck(-1));
  EXPECT_EQ(errors.ids, (std::vector<ErrorId>{ErrorId::kBadTimerId, ErrorId::kBadTimerId}));
}

TEST(Timers, StopDisarmsTimers) {
  ChartBuilder b("m");
  TB bb;
  ManualClock clock;
  Machine<TB> m(Throttled(b), bb, clock);
  m.Start();
  m.Step();
  clock.Advance(1000);
  m.Step();
  EXPECT_FALSE(m.TimeoutCheck(0));  // the loop fired and re-armed
  clock.Advance(1000);
  m.Stop();
  m.Start();
  EXPECT_FALSE(m.TimeoutCheck(0));
}

class CountingClock final : public Clock {
 public:
  mutable int reads = 0;
  std::int64_t NowMs() const override { return ++reads; }
};

TEST(Timers, OneClockReadPerStep) {
  ChartBuilder b("m");
  TB bb;
  CountingClock clock;
  Machine<TB> m(Throttled(b), bb, clock);
  m.Start();
  const int after_start = clock.reads;
  for (int i = 0; i < 10; ++i) m.Step();
  EXPECT_EQ(clock.reads - after_start, 10);
}

TEST(Timers, SteadyClockNeverGoesBackwards) {
  SteadyClock clock;
  std::int64_t last = clock.NowMs();
  for (int i = 0; i < 1000; ++i) {
    const std::int64_t now = clock.NowMs();
    ASSERT_GE(now, last);
    last = now;
  }
}

}  // namespace
}  // namespace kse::rt::testing
