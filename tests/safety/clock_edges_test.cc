// Timer edge cases tests/runtime/timers_test.cc leaves out (docs/semantics.md rules 16-17): a zero
// timeout, a clock at INT64_MIN, and a clock that jumps from INT64_MAX back to INT64_MIN.
#include <gtest/gtest.h>

#include <limits>

#include "test_chart.h"

namespace kse::rt::testing {
namespace {

constexpr std::int64_t kMin = std::numeric_limits<std::int64_t>::min();
constexpr std::int64_t kMax = std::numeric_limits<std::int64_t>::max();

/// One forever state `x` with one timer `t`: the machine only keeps time.
const Chart<TB>& Clocked(ChartBuilder& b) {
  b.Timers({"t"});
  const StateId root = b.Or(kNoState, "m");
  b.Forever(root, "x");
  return b.Build();
}

TEST(ClockEdges, ZeroTimeoutHasExpiredAtOnce) {
  ChartBuilder b("m");
  TB bb;
  ManualClock clock(500);
  ErrorLog errors;
  Machine<TB> m(Clocked(b), bb, clock);
  errors.Attach(m);
  m.Start();
  m.Step();
  m.TimeoutAction(0, 0);
  EXPECT_TRUE(m.TimeoutCheck(0));
  EXPECT_TRUE(errors.ids.empty());
}

TEST(ClockEdges, ClockAtInt64MinArmsAndExpiresWithoutOverflow) {
  ChartBuilder b("m");
  TB bb;
  ManualClock clock(kMin);
  Machine<TB> m(Clocked(b), bb, clock);
  m.Start();
  m.Step();
  m.TimeoutAction(0, 250);
  clock.Set(kMin + 249);
  m.Step();
  EXPECT_FALSE(m.TimeoutCheck(0));
  clock.Set(kMin + 250);
  m.Step();
  EXPECT_TRUE(m.TimeoutCheck(0));
  m.TimeoutAction(0, kMax);  // (kMin + 250) + kMax does not overflow: expires at 249
  clock.Set(248);
  m.Step();
  EXPECT_FALSE(m.TimeoutCheck(0));
  clock.Set(249);
  m.Step();
  EXPECT_TRUE(m.TimeoutCheck(0));
}

TEST(ClockEdges, ClockJumpingFromInt64MaxToInt64MinIsReportedAndTimeStays) {
  ChartBuilder b("m");
  TB bb;
  ManualClock clock(kMax);
  ErrorLog errors;
  Machine<TB> m(Clocked(b), bb, clock);
  errors.Attach(m);
  m.Start();
  m.Step();
  m.TimeoutAction(0, 1000);  // saturates at kMax: expired now
  clock.Set(kMin);
  m.Step();
  EXPECT_TRUE(errors.Has(ErrorId::kClockWentBackwards));
  EXPECT_EQ(m.NowMs(), kMax);
  EXPECT_TRUE(m.TimeoutCheck(0));
}

}  // namespace
}  // namespace kse::rt::testing
