// DiffModels on hand-built charts: matching by name, renames by label and shape, what counts as behavior.
#include "model/model_diff.h"

#include <gtest/gtest.h>

#include <string>

namespace kse {
namespace {

/// r = start -> X(start -> leaf -> end) -> end, with `composite` and `leaf` as names.
Statechart Chart(const std::string& composite, const std::string& leaf, bool second_leaf = false) {
  Statechart chart;
  chart.name = "r";
  const StateId root = chart.AddState(StateKind::kOr, "r", "0", kNoState, {});
  const StateId start = chart.AddState(StateKind::kStart, "start", "0.1", root, {});
  const StateId box = chart.AddState(StateKind::kOr, composite, "0.2", root, {});
  const StateId end = chart.AddState(StateKind::kEnd, "end", "0.3", root, {});
  const StateId inner_start = chart.AddState(StateKind::kStart, "start", "0.2.1", box, {});
  const StateId a = chart.AddState(StateKind::kBasic, leaf, "0.2.2", box, {});
  StateId last = a;
  if (second_leaf) last = chart.AddState(StateKind::kBasic, "extra", "0.2.3", box, {});
  const StateId inner_end = chart.AddState(StateKind::kEnd, "end", second_leaf ? "0.2.4" : "0.2.3", box, {});
  auto edge = [&](StateId s, StateId t) {
    Transition tr;
    tr.source = s;
    tr.target = t;
    chart.transitions.push_back(tr);
  };
  edge(start, box);
  edge(box, end);
  edge(inner_start, a);
  if (second_leaf) edge(a, last);
  edge(last, inner_end);
  chart.variables.push_back(Variable{"v", "int", std::string("1"), "a counter", {}});
  return chart;
}

TEST(ModelDiff, IdenticalChartsHaveNoChange) {
  const ModelDiff diff = DiffModels(Chart("Box", "a"), Chart("Box", "a"));
  EXPECT_TRUE(diff.changes.empty());
  EXPECT_FALSE(diff.behavior_changed());
}

TEST(ModelDiff, ARenamedCompositeOfTheSameShapeIsOneChangeWithoutBehavior) {
  const ModelDiff diff = DiffModels(Chart("Box", "a"), Chart("Crate", "a"));
  ASSERT_EQ(diff.changes.size(), 1u);
  const ModelChange& c = diff.changes[0];
  EXPECT_EQ(c.subject, ModelChange::Subject::kState);
  EXPECT_EQ(c.what, "r/Crate");
  EXPECT_EQ(c.aspect, "name");
  EXPECT_EQ(c.before, "Box");
  EXPECT_EQ(c.after, "Crate");
  EXPECT_FALSE(diff.behavior_changed());
}

TEST(ModelDiff, ARenamedBasicStateChangesBehaviorItRunsAnotherActivity) {
  const ModelDiff diff = DiffModels(Chart("Box", "a"), Chart("Box", "b"));
  ASSERT_EQ(diff.changes.size(), 1u);
  EXPECT_EQ(diff.changes[0].what, "r/Box/b");
  EXPECT_TRUE(diff.behavior_changed());
}

TEST(ModelDiff, ACompositeRenamedWhileItsShapeChangedIsRemovedAndAddedWithItsInside) {
  const ModelDiff diff = DiffModels(Chart("Box", "a"), Chart("Crate", "a", true));
  ASSERT_EQ(diff.changes.size(), 6u);
  EXPECT_EQ(diff.changes[0].kind, ModelChange::Kind::kRemoved);
  EXPECT_EQ(diff.changes[0].what, "r/Box");
  EXPECT_EQ(diff.changes[0].before, "or, 3 states inside");
  EXPECT_EQ(diff.changes[1].kind, ModelChange::Kind::kAdded);
  EXPECT_EQ(diff.changes[1].after, "or, 4 states inside");
  // The edges into and out of the composite change; the ones inside come with it.
  EXPECT_EQ(diff.changes[2].what, "r: start -> Crate");
  EXPECT_EQ(diff.changes[2].kind, ModelChange::Kind::kAdded);
  EXPECT_EQ(diff.changes[3].what, "r: Crate -> end");
  EXPECT_EQ(diff.changes[4].what, "r: start -> Box");
  EXPECT_EQ(diff.changes[4].kind, ModelChange::Kind::kRemoved);
  EXPECT_EQ(diff.changes[5].what, "r: Box -> end");
}

TEST(ModelDiff, AVariableDocIsNoBehaviorItsInitIs) {
  Statechart doc = Chart("Box", "a");
  doc.variables[0].doc = "another text";
  EXPECT_FALSE(DiffModels(Chart("Box", "a"), doc).behavior_changed());
  Statechart init = Chart("Box", "a");
  init.variables[0].init = std::nullopt;
  const ModelDiff diff = DiffModels(Chart("Box", "a"), init);
  ASSERT_EQ(diff.changes.size(), 1u);
  EXPECT_EQ(diff.changes[0].before, "1");
  EXPECT_EQ(diff.changes[0].after, "(none)");
  EXPECT_TRUE(diff.behavior_changed());
}

}  // namespace
}  // namespace kse
