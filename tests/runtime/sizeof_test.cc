// Footprint: sizeof pins the per-instance object and the table rows; HeapBytes the construction-time storage.
#include <gtest/gtest.h>

#include "test_chart.h"
#include "thesis_charts.h"

namespace kse::rt::testing {
namespace {

// 64-bit targets. Raise a limit only on purpose, and say why in the commit.
// 40 and 48: the rows carry the step plan (chart.h), constant data shared by every instance, which
// replaced the per-instance index (16 bytes per state, 32 per transition) the engine used to build.
static_assert(sizeof(void*) != 8 || sizeof(State<TB>) <= 40, "a state row grew");
static_assert(sizeof(void*) != 8 || sizeof(Transition<TB>) <= 48, "a transition row grew");
static_assert(sizeof(Payload) <= 40, "payloads are copied on every post");
static_assert(sizeof(Event) <= 40, "events are copied on every post");
// 376: the engine executes the chart's step plan; it keeps no derived index of its own (it had two
// vectors of one, 424 bytes).
static_assert(sizeof(void*) != 8 || sizeof(Machine<TB>) <= 376, "the per-instance object grew");
static_assert(sizeof(void*) != 8 || sizeof(MessageHub) <= 3728, "the hub grew");

TEST(Sizeof, PerInstanceFootprint) {
  ChartBuilder b("wumpie");
  BuildWumpie(b);
  const Chart<TB>& chart = b.Build();
  TB bb;
  ManualClock clock;
  Options options;
  Machine<TB> m(chart, bb, clock, options);
  // Per state: active child, active flag, two stamps; nothing per transition (the step plan is the
  // chart's constant data, not the instance's).
  const std::size_t per_state = sizeof(StateId) + 1 + 2 * sizeof(std::uint32_t);
  const std::size_t queue = static_cast<std::size_t>(options.queue_capacity + 1) * sizeof(Event);
  EXPECT_EQ(m.HeapBytes(), static_cast<std::size_t>(chart.state_count) * per_state + queue);
  std::printf("sizeof(Machine)=%zu sizeof(State row)=%zu sizeof(Transition row)=%zu sizeof(Event)=%zu "
              "wumpie: %d states, heap %zu bytes\n",
              sizeof(Machine<TB>), sizeof(State<TB>), sizeof(Transition<TB>), sizeof(Event), chart.state_count,
              m.HeapBytes());
}

}  // namespace
}  // namespace kse::rt::testing
