// The step-plan pass on charts the Gaia pass makes: exits, entries, candidates, completion, passes.
#include "transform/step_plan.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "parse/liveness_parser.h"
#include "transform/gaia_pass.h"

namespace kse {
namespace {

struct Planned {
  Statechart chart;
  StepPlan plan;
  StateId Find(const std::string& path) const {
    const StateId s = chart.FindByPath(path);
    EXPECT_NE(s, kNoState) << path;
    return s;
  }
  /// The transition source -> target (paths), its index.
  int Transition(const std::string& source, const std::string& target) const {
    const StateId s = Find(source), t = Find(target);
    for (size_t i = 0; i < chart.transitions.size(); ++i) {
      if (chart.transitions[i].source == s && chart.transitions[i].target == t) return static_cast<int>(i);
    }
    ADD_FAILURE() << "no transition " << source << " -> " << target;
    return 0;
  }
  const SegmentPlan& Segment(const std::string& source, const std::string& target) const {
    return plan.segments[static_cast<size_t>(Transition(source, target))];
  }
  const StatePlan& State(const std::string& path) const { return plan.states[static_cast<size_t>(Find(path))]; }
  /// "a b c": the paths of `ids` without the root's name.
  std::string Names(const std::vector<int>& ids) const {
    std::string out;
    for (int id : ids) out += (out.empty() ? "" : " ") + chart.Path(id).substr(chart.name.size() + 1);
    return out;
  }
};

Planned Plan(const std::string& live) {
  DiagnosticSink sink;
  const LivenessAst ast = ParseLiveness(live, "m.live", sink);
  std::optional<Statechart> chart = RunGaiaPass(ast, sink);
  EXPECT_FALSE(sink.has_errors());
  Planned p{*chart, {}};
  p.plan = PlanSteps(p.chart);
  return p;
}

TEST(StepPlan, SequenceExitsTheSourceAndEntersTheTarget) {
  const Planned p = Plan("m = a . b\n");
  const SegmentPlan& ab = p.Segment("m/a", "m/b");
  EXPECT_EQ(ab.lca, 0);
  EXPECT_EQ(ab.exit, p.Find("m/a"));
  EXPECT_EQ(p.Names(ab.path), "b");
  EXPECT_EQ(p.Names(ab.entry), "b");
  EXPECT_EQ(ab.activity_region, 0);
  EXPECT_TRUE(ab.unconditional);
  EXPECT_TRUE(p.State("m").pass_may_fire);
  EXPECT_TRUE(p.State("m/a").visited_by_pass);
  EXPECT_FALSE(p.State("m/end").visited_by_pass);
}

TEST(StepPlan, EnteringAnAndEntersEveryRegionAtItsStartInModelOrder) {
  const Planned p = Plan("m = x . (a || b)\n");
  const SegmentPlan& into = p.Segment("m/(a||b)/start", "m/(a||b)/a||b");
  EXPECT_EQ(p.Names(into.entry),
            "(a||b)/a||b (a||b)/a||b/region1 (a||b)/a||b/region1/start (a||b)/a||b/region2 "
            "(a||b)/a||b/region2/start");
  EXPECT_EQ(p.Names(into.path), "(a||b)/a||b");
  EXPECT_EQ(into.activity_region, -1);
  // The AND completes when both regions rest at their END: the test names both ORs.
  const StatePlan& both = p.State("m/(a||b)/a||b");
  EXPECT_TRUE(both.can_complete);
  EXPECT_EQ(p.Names(both.completion), "(a||b)/a||b/region1 (a||b)/a||b/region2");
  // A pass walks into the AND's regions (their STARTs have eventless transitions).
  EXPECT_TRUE(p.State("m/(a||b)/a||b/region1").pass_may_fire);
  EXPECT_TRUE(p.State("m/(a||b)/a||b").visited_by_pass);
}

TEST(StepPlan, StartEntersTheRootThenItsStart) {
  const Planned p = Plan("m = a . (b | c)+\n");
  ASSERT_EQ(p.plan.start_entry.size(), 2u);
  EXPECT_EQ(p.plan.start_entry[0], 0);
  EXPECT_EQ(p.Names({p.plan.start_entry[1]}), "start");
}

TEST(StepPlan, CandidatesAreGuardedFirstThenModelOrder) {
  Planned p = Plan("m = a . (b | c)\n");
  // Guard the second branch: it moves ahead of the first (rule 8).
  const StateId choice = p.Find("m/(b|c)/choice");
  std::vector<int> out;
  for (size_t i = 0; i < p.chart.transitions.size(); ++i) {
    if (p.chart.transitions[i].source == choice) out.push_back(static_cast<int>(i));
  }
  ASSERT_EQ(out.size(), 2u);
  TransExpr guard;
  guard.guard = Expr{};
  p.chart.transitions[static_cast<size_t>(out[1])].expr = guard;
  p.plan = PlanSteps(p.chart);
  const StatePlan& sp = p.plan.states[static_cast<size_t>(choice)];
  EXPECT_EQ(sp.branches, (std::vector<int>{out[1], out[0]}));
  EXPECT_TRUE(sp.event_candidates.empty());
  EXPECT_TRUE(p.plan.any_condition);
}

TEST(StepPlan, ASegmentOutOfAConditionExitsNothing) {
  const Planned p = Plan("m = a . (b | c)\n");
  const SegmentPlan& branch = p.Segment("m/(b|c)/choice", "m/(b|c)/b");
  EXPECT_EQ(branch.exit, -1);
  const SegmentPlan& into = p.Segment("m/(b|c)/start", "m/(b|c)/choice");
  EXPECT_EQ(into.branches_of, p.Find("m/(b|c)/choice"));
  EXPECT_FALSE(into.unconditional);
  EXPECT_TRUE(into.entry.empty());  // a CONDITION is never entered; its parent is already active
}

TEST(StepPlan, OrSelfLoopExitsAndReentersAtItsStart) {
  const Planned p = Plan("m = (a . b)+\n");
  const SegmentPlan& loop = p.Segment("m/(a.b)", "m/(a.b)");
  EXPECT_EQ(loop.exit, p.Find("m/(a.b)"));
  EXPECT_EQ(p.Names(loop.entry), "(a.b) (a.b)/start");
  EXPECT_TRUE(p.State("m/(a.b)").stamp_entered);
  EXPECT_TRUE(p.State("m/(a.b)").can_complete);
  EXPECT_EQ(p.Names(p.State("m/(a.b)").completion), "(a.b)");
}

TEST(StepPlan, RowsAreGroupedBySourceInModelOrder) {
  const Planned p = Plan("m = a . (b | c) . d\n");
  ASSERT_EQ(p.plan.rows.size(), p.chart.transitions.size());
  for (size_t r = 1; r < p.plan.rows.size(); ++r) {
    const auto& prev = p.chart.transitions[static_cast<size_t>(p.plan.rows[r - 1])];
    const auto& next = p.chart.transitions[static_cast<size_t>(p.plan.rows[r])];
    EXPECT_TRUE(prev.source < next.source || (prev.source == next.source && p.plan.rows[r - 1] < p.plan.rows[r]));
    EXPECT_EQ(p.plan.segments[static_cast<size_t>(p.plan.rows[r])].row, static_cast<int>(r));
  }
}

}  // namespace
}  // namespace kse
