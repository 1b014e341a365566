// ConfigurationStore on its own: the per-state arrays both engines share, and the tree walks over them.
#include <gtest/gtest.h>

#include <string>

#include "kse/runtime/configuration.h"
#include "test_chart.h"

namespace kse::rt::testing {
namespace {

// The store's interface is for the engines (protected); a test store opens it.
class OpenStore : public ConfigurationStore {
 public:
  using ConfigurationStore::active_;
  using ConfigurationStore::active_child_;
  using ConfigurationStore::ClearStamps;
  using ConfigurationStore::CollectLeaves;
  using ConfigurationStore::ConfigurationHeapBytes;
  using ConfigurationStore::entered_;
  using ConfigurationStore::ran_activity_;
  using ConfigurationStore::SetActiveLeaves;
  using ConfigurationStore::SizeConfiguration;
};

std::string Leaves(const OpenStore& store, const Chart<TB>& chart) {
  StateId out[64];
  const int n = store.CollectLeaves(chart.states, 0, out, 0, 64);
  std::string text;
  for (int i = 0; i < n; ++i) text += (i == 0 ? "" : ", ") + std::string(chart.states[out[i]].path);
  return text;
}

TEST(ConfigurationStore, SizedEmptyWithoutStamps) {
  OpenStore store;
  store.SizeConfiguration(5);
  ASSERT_EQ(store.active_.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(store.active_[i], 0);
    EXPECT_EQ(store.active_child_[i], kNoState);
    EXPECT_EQ(store.entered_[i], 0u);
    EXPECT_EQ(store.ran_activity_[i], 0u);
  }
  // Per state: the active child, the flag and two stamps.
  EXPECT_EQ(store.ConfigurationHeapBytes(), 5 * (sizeof(StateId) + 1 + 2 * sizeof(std::uint32_t)));
}

TEST(ConfigurationStore, LeavesAndAncestorsActiveUnlistedRegionsAtStart) {
  ChartBuilder b("m");
  const StateId root = b.Or(kNoState, "m");
  const auto t = b.Parallel(root, {"A", "B"}, {Kind::kOr, Kind::kOr});
  const auto a = b.Sequence(t[0], {"a1", "a2"});
  b.Sequence(t[1], {"b1"});
  const Chart<TB>& chart = b.Build();
  OpenStore store;
  store.SizeConfiguration(chart.state_count);
  ASSERT_TRUE(store.SetActiveLeaves(chart.states, chart.state_count, {a[1]}));
  EXPECT_EQ(store.active_child_[static_cast<std::size_t>(t[0])], a[1]);
  // The region of B (not listed) rests at its START: B is not entered.
  const std::string leaves = Leaves(store, chart);
  const std::string a2 = chart.states[a[1]].path;
  ASSERT_EQ(leaves.find(a2 + ", "), 0u) << leaves;
  const std::string rest = leaves.substr(a2.size() + 2);
  EXPECT_EQ(rest.substr(rest.size() - 6), "/start") << leaves;
  EXPECT_EQ(store.active_[static_cast<std::size_t>(t[1])], 0) << leaves;
  EXPECT_EQ(rest.find(','), std::string::npos) << leaves;
}

TEST(ConfigurationStore, SiblingLeavesAreRefusedAndLeaveNothingActive) {
  ChartBuilder b("m");
  const StateId root = b.Or(kNoState, "m");
  const auto c = b.Choice(root, {"x", "y"});
  const Chart<TB>& chart = b.Build();
  OpenStore store;
  store.SizeConfiguration(chart.state_count);
  EXPECT_FALSE(store.SetActiveLeaves(chart.states, chart.state_count, {c[0], c[1]}));
  for (std::size_t i = 0; i < store.active_.size(); ++i) {
    EXPECT_EQ(store.active_[i], 0) << i;
    EXPECT_EQ(store.active_child_[i], kNoState) << i;
  }
  EXPECT_FALSE(store.SetActiveLeaves(chart.states, chart.state_count, {static_cast<StateId>(chart.state_count)}));
}

TEST(ConfigurationStore, ClearStampsForgetsEnteredAndRanActivity) {
  OpenStore store;
  store.SizeConfiguration(3);
  store.entered_[1] = 7;
  store.ran_activity_[2] = 9;
  store.active_[1] = 1;
  store.ClearStamps();
  EXPECT_EQ(store.entered_[1], 0u);
  EXPECT_EQ(store.ran_activity_[2], 0u);
  EXPECT_EQ(store.active_[1], 1);  // the configuration stays
}

}  // namespace
}  // namespace kse::rt::testing
