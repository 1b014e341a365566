// Statechart verifier: each structural invariant broken once, with the exact message.
#include "model/statechart_verifier.h"

#include <gtest/gtest.h>

#include <string>

namespace kse {
namespace {

/// root OR with START -> a -> END.
Statechart Valid() {
  Statechart c;
  c.name = "r";
  c.live_file = "r.live";
  c.AddState(StateKind::kOr, "r", "0", kNoState, {});
  c.AddState(StateKind::kStart, "start", "0.1", 0, {});
  c.AddState(StateKind::kBasic, "a", "0.2", 0, {});
  c.AddState(StateKind::kEnd, "end", "0.3", 0, {});
  c.transitions.push_back(Transition{1, 2, 0, {}, std::nullopt, "", {}});
  c.transitions.push_back(Transition{2, 3, 0, {}, std::nullopt, "", {}});
  return c;
}

std::string Messages(const Statechart& c, bool* ok = nullptr) {
  DiagnosticSink sink;
  const bool result = VerifyStatechart(c, sink);
  if (ok != nullptr) *ok = result;
  std::string out;
  for (const Diagnostic& d : sink.diagnostics()) out += d.message + "\n";
  return out;
}

TEST(StatechartVerifier, AcceptsAValidChart) {
  bool ok = false;
  EXPECT_EQ(Messages(Valid(), &ok), "");
  EXPECT_TRUE(ok);
}

TEST(StatechartVerifier, RootMustBeAnOrState) {
  Statechart c = Valid();
  c.states[0].kind = StateKind::kAnd;
  EXPECT_NE(Messages(c).find("the root state 'r' must be an OR-state, found and\n"), std::string::npos);
}

TEST(StatechartVerifier, OnlyOneRoot) {
  Statechart c = Valid();
  c.AddState(StateKind::kOr, "other", "1", kNoState, {});
  EXPECT_EQ(Messages(c), "state 'other' has no parent: a statechart has exactly one root\n");
}

TEST(StatechartVerifier, OrNeedsExactlyOneStart) {
  Statechart c = Valid();
  c.states[1].kind = StateKind::kBasic;
  EXPECT_EQ(Messages(c), "OR-state 'r' (0) must have exactly one START, found 0\n");
}

TEST(StatechartVerifier, OrHasAtMostOneEnd) {
  Statechart c = Valid();
  c.states[2].kind = StateKind::kEnd;
  c.transitions.pop_back();
  c.transitions.pop_back();
  EXPECT_EQ(Messages(c), "OR-state 'r' (0) has 2 ENDs, at most one allowed\n");
}

TEST(StatechartVerifier, StartIsNeverATarget) {
  Statechart c = Valid();
  c.transitions.push_back(Transition{2, 1, 0, {}, std::nullopt, "", {}});
  EXPECT_EQ(Messages(c), "START 'r/start' (0.1) is the target of a transition from 'r/a' (0.2)\n");
}

TEST(StatechartVerifier, EndIsNeverASource) {
  Statechart c = Valid();
  c.transitions.push_back(Transition{3, 2, 0, {}, std::nullopt, "", {}});
  EXPECT_EQ(Messages(c), "END 'r/end' (0.3) is the source of a transition to 'r/a' (0.2)\n");
}

TEST(StatechartVerifier, AndChildrenAreOrStates) {
  Statechart c = Valid();
  c.states[2].kind = StateKind::kAnd;
  c.AddState(StateKind::kBasic, "b", "0.2.1", 2, {});
  EXPECT_EQ(Messages(c), "region 'r/a/b' (0.2.1) of AND-state 'a' must be an OR-state, found basic\n");
}

TEST(StatechartVerifier, ParentAndChildListsAgree) {
  Statechart c = Valid();
  c.states[2].parent = 1;
  EXPECT_NE(Messages(c).find("state 'r' lists child 2 whose parent is not this state"), std::string::npos);
}

TEST(StatechartVerifier, BasicStatesHaveNoChildren) {
  Statechart c = Valid();
  c.AddState(StateKind::kStart, "start", "0.2.1", 2, {});
  EXPECT_EQ(Messages(c), "basic state 'r/a' (0.2) cannot have children\n");
}

TEST(StatechartVerifier, TransitionAcrossParentsIsAWarning) {
  Statechart c = Valid();
  c.states[2].kind = StateKind::kOr;
  c.AddState(StateKind::kStart, "start", "0.2.1", 2, {});
  c.AddState(StateKind::kBasic, "b", "0.2.2", 2, {});
  c.transitions.push_back(Transition{5, 3, 0, {}, std::nullopt, "", {}});
  DiagnosticSink sink;
  EXPECT_TRUE(VerifyStatechart(c, sink));
  ASSERT_EQ(sink.warning_count(), 1);
  EXPECT_EQ(sink.diagnostics()[0].message,
            "transition 'r/a/b' (0.2.2) -> 'r/end' (0.3) joins states of different parents");
}

}  // namespace
}  // namespace kse
