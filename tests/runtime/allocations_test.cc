// Rule: no heap allocation in Start(), Step(), Stop(), Post(), timers or message delivery after construction.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "test_chart.h"
#include "thesis_charts.h"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace

// g++ 12 flags free() in the replaced operator delete once it inlines it next to a new-expression.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif

// A counting global allocator for this test binary (counts only inside a Counting scope). Every
// replaceable form is replaced, so no memory crosses between this allocator and the library's.
namespace {
void* CountedAlloc(std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(size == 0 ? 1 : size);
}
}  // namespace
void* operator new(std::size_t size) {
  void* p = CountedAlloc(size);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}
void* operator new[](std::size_t size) {
  void* p = CountedAlloc(size);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}
void* operator new(std::size_t size, const std::nothrow_t& /*tag*/) noexcept { return CountedAlloc(size); }
void* operator new[](std::size_t size, const std::nothrow_t& /*tag*/) noexcept { return CountedAlloc(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t /*size*/) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t /*size*/) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t& /*tag*/) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t& /*tag*/) noexcept { std::free(p); }

namespace kse::rt::testing {
namespace {

class Counting {
 public:
  Counting() {
    g_allocations = 0;
    g_counting = true;
  }
  ~Counting() { g_counting = false; }
  long count() const { return g_allocations.load(); }
};

TEST(Allocations, CounterSeesAllocations) {
  Counting counting;
  auto* p = new int(7);  // makes sure the counter can fail the real test
  EXPECT_EQ(counting.count(), 1);
  delete p;
}

bool Expired(TB& /*bb*/, const Engine& k) { return k.TimeoutCheck(0); }
void Arm20(TB& /*bb*/, Engine& k) {
  k.TimeoutAction(0, 20);
  k.Send(kAnyRole, 0, Payload::Of(k.NowMs()));
}

TEST(Allocations, NoHeapAllocationInStep) {
  ChartBuilder wb("wumpie");
  BuildWumpie(wb);
  ChartBuilder tb("timed");
  tb.Events({"ping"});
  tb.Timers({"t"});
  const StateId root = tb.Or(kNoState, "timed");
  const StateId x = tb.Forever(root, "x");
  tb.SetActivity(x, &Act<1>);
  tb.SetGuard(x, x, &Expired);
  tb.SetAction(x, x, &Arm20);
  tb.SetAction(tb.Child(root, "start"), x, &Arm20);
  const StateId y = tb.Basic(root, "y", &Act<2>);
  tb.Tr(x, y, nullptr, nullptr, 0);
  tb.Tr(y, x);

  TB w1, w2, t1, t2;
  w1.record = w2.record = t1.record = t2.record = false;
  ManualClock clock;
  Machine<TB> a(wb.Build(), w1, clock), b(wb.Build(), w2, clock);
  Machine<TB> c(tb.Build(), t1, clock), d(tb.Build(), t2, clock);
  MessageHub hub;
  hub.Join(c, 1);
  hub.Join(d, 2);
  Recorder* no_observer = nullptr;
  a.SetObserver(no_observer);

  Counting counting;
  for (int round = 0; round < 3; ++round) {
    a.Start();
    b.Start();
    c.Start();
    d.Start();
    for (int i = 0; i < 300; ++i) {
      w1.flag[2] = i % 3 == 0;
      w1.flag[3] = i % 7 == 0;
      w2.flag[1] = i % 2 == 0;
      w1.flag[0] = i == 299;
      a.Step();
      b.Step();
      hub.StepAll();
      if (i % 5 == 0) c.Post(0);
      clock.Advance(7);
    }
    a.Stop();
    b.Stop();
    c.Stop();
    d.Stop();
  }
  EXPECT_EQ(counting.count(), 0);
  EXPECT_GT(w1.runs[10] + w1.runs[11] + w1.runs[13], 100);  // the loop really ran
  EXPECT_GT(t1.runs[1], 50);
  EXPECT_GT(t1.runs[2] + t2.runs[2], 10);  // pings (posted and sent through the hub) arrived
}

}  // namespace
}  // namespace kse::rt::testing
