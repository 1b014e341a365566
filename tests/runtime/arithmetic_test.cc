// Checked division (arithmetic.h): what generated guards and actions compute for `a / b` and
// `a % b` when b is not a constant; a zero divisor is a reported error with a defined result.
#include <gtest/gtest.h>

#include <climits>
#include <cmath>
#include <cstdint>
#include <limits>

#include "test_chart.h"

namespace kse::rt::testing {
namespace {

// x -> x while flag 0: the guard divides counter by flag-indexed divisors, as generated code does.
int g_divisor = 0;
int g_quotient = -1;
int g_remainder = -1;
bool DividingGuard(TB& bb, const Engine& k) {
  g_quotient = bb.counter / k.Divisor(g_divisor);
  g_remainder = bb.counter % k.Divisor(g_divisor);
  return bb.flag[0];
}

const Chart<TB>& Dividing(ChartBuilder& b) {
  const StateId root = b.Or(kNoState, "m");
  const StateId x = b.Forever(root, "x");
  b.SetActivity(x, &Act<1>);
  b.SetGuard(x, x, &DividingGuard);
  return b.Build();
}

TEST(Arithmetic, DivisionByZeroInAGuardIsReportedAndIsZero) {
  ChartBuilder b("m");
  TB bb;
  bb.counter = 7;
  ManualClock clock;
  ErrorLog errors;
  Machine<TB> m(Dividing(b), bb, clock);
  errors.Attach(m);
  m.Start();
  g_divisor = 0;
  EXPECT_EQ(m.Step().status, StepStatus::kProgressed);  // START -> x; then the guard divides by 0
  m.Step();
  EXPECT_EQ(g_quotient, 0);
  EXPECT_EQ(g_remainder, 7);  // a % 0 is a: a == (a / b) * b + a % b still holds
  ASSERT_GE(errors.ids.size(), 2u);
  EXPECT_EQ(errors.ids[0], ErrorId::kDivisionByZero);
  EXPECT_EQ(errors.texts[0], "arithmetic: integer division by zero in a guard or action");
  EXPECT_TRUE(m.IsRunning());  // the machine goes on
  g_divisor = 2;
  errors.ids.clear();
  m.Step();
  EXPECT_EQ(g_quotient, 3);
  EXPECT_EQ(g_remainder, 1);
  EXPECT_TRUE(errors.ids.empty());
}

TEST(Arithmetic, LowestIntegerDividedByMinusOneIsReportedAndIsTheLowest) {
  ChartBuilder b("m");
  TB bb;
  ManualClock clock;
  ErrorLog errors;
  Machine<TB> m(Dividing(b), bb, clock);
  errors.Attach(m);
  const int lowest = std::numeric_limits<int>::min();
  EXPECT_EQ(lowest / m.Divisor(-1), lowest);
  EXPECT_EQ(errors.ids, (std::vector<ErrorId>{ErrorId::kDivisionOverflow}));
  EXPECT_EQ(lowest % m.Divisor(-1), 0);  // exact: no error
  EXPECT_EQ(errors.ids.size(), 1u);
  const std::int64_t lowest64 = std::numeric_limits<std::int64_t>::min();
  EXPECT_EQ(lowest64 / m.Divisor(std::int64_t{-1}), lowest64);
  EXPECT_EQ(errors.ids.size(), 2u);
}

TEST(Arithmetic, CheckedDivisionIsCppDivisionOtherwise) {
  ChartBuilder b("m");
  TB bb;
  ManualClock clock;
  ErrorLog errors;
  Machine<TB> m(Dividing(b), bb, clock);
  errors.Attach(m);
  const int values[] = {INT_MIN, INT_MIN + 1, -100, -7, -1, 0, 1, 3, 7, 100, INT_MAX - 1, INT_MAX};
  for (int a : values) {
    for (int d : values) {
      if (d == 0 || (a == INT_MIN && d == -1)) continue;
      EXPECT_EQ(a / m.Divisor(d), a / d) << a << " / " << d;
      EXPECT_EQ(a % m.Divisor(d), a % d) << a << " % " << d;
    }
  }
  // Mixed and floating types keep C++'s conversions; a floating zero divisor is IEEE, no error.
  EXPECT_DOUBLE_EQ(7 / m.Divisor(2.0), 3.5);
  EXPECT_DOUBLE_EQ(7.0 / m.Divisor(2), 3.5);
  EXPECT_TRUE(std::isinf(1.0 / m.Divisor(0.0)));
  EXPECT_EQ(std::int64_t{1} << 40, (std::int64_t{1} << 41) / m.Divisor(2));
  EXPECT_TRUE(errors.ids.empty());
  EXPECT_STREQ(ErrorName(ErrorId::kDivisionByZero), "division by zero");
  EXPECT_STREQ(ErrorModule(ErrorId::kDivisionOverflow), "arithmetic");
}

}  // namespace
}  // namespace kse::rt::testing
