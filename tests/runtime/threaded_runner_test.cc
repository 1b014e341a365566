// Rules: the optional threaded runner steps at a fixed period, takes events from other threads, stops cleanly.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "test_chart.h"

namespace kse::rt::testing {
namespace {

using std::chrono::milliseconds;

void Count(TB& bb, Engine& /*k*/) { ++bb.counter; }

const Chart<TB>& Counter(ChartBuilder& b) {
  b.Events({"tick"});
  const StateId root = b.Or(kNoState, "m");
  const StateId x = b.Forever(root, "x");
  b.On(x, x, 0);
  b.SetAction(x, x, &Count);
  return b.Build();
}

/// Waits (bounded) until pred() holds under the runner's lock.
template <class Pred>
bool WaitFor(ThreadedRunner& runner, Pred pred) {
  for (int i = 0; i < 500; ++i) {
    if (runner.WithLock(pred)) return true;
    std::this_thread::sleep_for(milliseconds(10));
  }
  return false;
}

TEST(ThreadedRunner, StepsAtFixedPeriod) {
  ChartBuilder b("m");
  TB bb;
  SteadyClock clock;
  Machine<TB> m(Counter(b), bb, clock);
  ThreadedRunner runner(m, milliseconds(5));
  const auto t0 = std::chrono::steady_clock::now();
  runner.Start();
  EXPECT_TRUE(runner.IsRunning());
  std::this_thread::sleep_for(milliseconds(100));
  runner.Stop();
  const auto elapsed = std::chrono::duration_cast<milliseconds>(std::chrono::steady_clock::now() - t0).count();
  const std::int64_t steps = runner.Steps();
  EXPECT_GE(steps, 3);                 // loose: a loaded CI machine may be slow
  EXPECT_LE(steps, elapsed / 5 + 2);  // never faster than the period: no catch-up bursts
  EXPECT_EQ(m.StepCount(), steps);
}

TEST(ThreadedRunner, PostFromAnotherThreadIsConsumed) {
  ChartBuilder b("m");
  TB bb;
  SteadyClock clock;
  Machine<TB> m(Counter(b), bb, clock);
  ThreadedRunner runner(m, milliseconds(1));
  runner.Start();
  std::thread producer([&runner] {
    for (int i = 0; i < 20; ++i) {
      while (!runner.Post(0)) std::this_thread::sleep_for(milliseconds(1));
      std::this_thread::sleep_for(milliseconds(1));
    }
  });
  producer.join();
  EXPECT_TRUE(WaitFor(runner, [&] { return bb.counter == 20; }));
  runner.Stop();
  EXPECT_EQ(bb.counter, 20);
}

TEST(ThreadedRunner, StopJoinsAndStopsEngine) {
  ChartBuilder b("m");
  TB bb;
  SteadyClock clock;
  Machine<TB> m(Counter(b), bb, clock);
  {
    ThreadedRunner runner(m, milliseconds(2));
    runner.Start();
    EXPECT_TRUE(WaitFor(runner, [&] { return m.StepCount() >= 2; }));
    EXPECT_TRUE(runner.WithLock([&] { return m.IsRunning(); }));
    runner.Stop();
    EXPECT_FALSE(runner.IsRunning());
    EXPECT_FALSE(m.IsRunning());
    const std::int64_t steps = m.StepCount();
    std::this_thread::sleep_for(milliseconds(20));
    EXPECT_EQ(m.StepCount(), steps);
    runner.Start();  // restartable
  }  // the destructor stops it
  EXPECT_FALSE(m.IsRunning());
}

}  // namespace
}  // namespace kse::rt::testing
