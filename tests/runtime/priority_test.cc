// Rules: guarded before unguarded, model order, event transitions from the highest level down.
#include <gtest/gtest.h>

#include "test_chart.h"

namespace kse::rt::testing {
namespace {

struct Fork {
  ChartBuilder b{"m"};
  StateId root, a, x, y, end;
  Fork() {
    root = b.Or(kNoState, "m");
    const StateId start = b.Add(Kind::kStart, root, "start");
    a = b.Basic(root, "a", &Act<1>);
    x = b.Basic(root, "x", &Act<2>);
    y = b.Basic(root, "y", &Act<3>);
    end = b.Add(Kind::kEnd, root, "end");
    b.Tr(start, a);
    b.Tr(x, end);
    b.Tr(y, end);
  }
};

TEST(Priority, GuardedBeforeUnguarded) {
  Fork f;
  f.b.Tr(f.a, f.x);             // unguarded, first in model order
  f.b.Tr(f.a, f.y, &Flag<0>);  // guarded: tried first
  const Chart<TB>& chart = f.b.Build();
  ManualClock clock;
  TB on;
  on.flag[0] = true;
  Machine<TB> m1(chart, on, clock);
  m1.Start();
  m1.Step();
  m1.Step();
  EXPECT_EQ(Order(on), "1 3");
  TB off;
  Machine<TB> m2(chart, off, clock);
  m2.Start();
  m2.Step();
  m2.Step();
  EXPECT_EQ(Order(off), "1 2");
}

TEST(Priority, ModelOrderAmongEquals) {
  Fork f;
  f.b.Tr(f.a, f.y, &True);
  f.b.Tr(f.a, f.x, &True);
  TB bb;
  ManualClock clock;
  Machine<TB> m(f.b.Build(), bb, clock);
  m.Start();
  m.Step();
  m.Step();
  EXPECT_EQ(Order(bb), "1 3");
}

TEST(Priority, EventTransitionBeforeEventlessOfSameState) {
  Fork f;
  f.b.Tr(f.a, f.x, &Flag<0>);
  f.b.Tr(f.a, f.y, nullptr, nullptr, 0);
  f.b.Events({"e"});
  TB bb;
  ManualClock clock;
  Machine<TB> m(f.b.Build(), bb, clock);
  m.Start();
  m.Step();
  bb.flag[0] = true;
  m.Post(0);
  m.Step();
  EXPECT_EQ(Order(bb), "1 3");
}

// m: start -> X -> out; X = start -> x1 -(e)-> x2 -> end; X -(e or f)-> out.
struct Nested {
  ChartBuilder b{"m"};
  StateId root, big, out, x1, x2;
  explicit Nested(EventId outer_event) {
    b.Events({"e", "f"});
    root = b.Or(kNoState, "m");
    const StateId start = b.Add(Kind::kStart, root, "start");
    big = b.Or(root, "X");
    out = b.Basic(root, "out", &Act<3>);
    const StateId end = b.Add(Kind::kEnd, root, "end");
    b.Tr(start, big);
    b.Tr(big, out, nullptr, nullptr, outer_event);
    b.Tr(out, end, &Flag<15>);
    const StateId xs = b.Add(Kind::kStart, big, "start");
    x1 = b.Basic(big, "x1", &Act<1>);
    x2 = b.Basic(big, "x2", &Act<2>);
    const StateId xe = b.Add(Kind::kEnd, big, "end");
    b.Tr(xs, x1);
    b.Tr(x1, x2, nullptr, nullptr, 0);
    b.Tr(x2, xe, &Flag<15>);
  }
};

TEST(Priority, OuterEventTransitionPreemptsInside) {
  Nested n(/*outer_event=*/0);
  TB bb;
  ManualClock clock;
  Machine<TB> m(n.b.Build(), bb, clock);
  m.Start();
  m.Step();
  EXPECT_EQ(Config(m), "m/X/x1");
  m.Post(0);
  m.Step();
  EXPECT_EQ(Config(m), "m/out");  // X -(e)-> out won over x1 -(e)-> x2, although X had not completed
  EXPECT_EQ(Order(bb), "1 3");
}

TEST(Priority, InnerEventTransitionFiresWhenOuterDoesNotMatch) {
  Nested n(/*outer_event=*/1);
  TB bb;
  ManualClock clock;
  Machine<TB> m(n.b.Build(), bb, clock);
  m.Start();
  m.Step();
  m.Post(0);
  m.Step();
  EXPECT_EQ(Config(m), "m/X/x2");
  m.Post(1);
  m.Step();
  EXPECT_EQ(Config(m), "m/out");
  EXPECT_EQ(Order(bb), "1 2 3");
}

}  // namespace
}  // namespace kse::rt::testing
