// The step plan: what one Step() does on a chart, decided once per chart (docs/semantics.md).
//
// The `step-plan` pass (transform/step_plan.h) computes it from a checked chart; both engines
// execute it and neither derives it again: the C++ emitter prints it as the compiled step, and it
// emits it as the table engine's constant data. Every fact here is decidable without running the
// chart: per transition the states it exits and enters (rule 10) and what rule 13 compares; per
// state its candidates in rule-8 order and its completion test (rule 7); per region whether a pass
// through it can fire anything (rule 6). Ids are those of the Statechart the plan was made from.
#pragma once

#include <vector>

namespace kse {

/// One transition as a step tries and fires it (one segment of a compound transition, rule 9).
struct SegmentPlan {
  int row = 0;             // its row in the table order (StepPlan::rows)
  bool has_event = false;  // triggered by an event (or a message)
  bool guarded = false;    // a guard, or a message trigger that tests its payload
  int lca = -1;            // the least common proper ancestor of source and target, never an AND
  /// The active state to exit with its active descendants, inner to outer: the source's ancestor
  /// (or itself) just below `lca`. -1 when the source is a CONDITION (never active: a segment out
  /// of one exits nothing).
  int exit = -1;
  /// The states on the explicit entry path, outer to inner: from just below `lca` down to the
  /// target (a CONDITION target: its parent, since a CONDITION is never entered). Rule 13(b)
  /// defers the segment when one of them was already entered in this step.
  std::vector<int> path;
  /// Every state the segment enters, in order: the path, an AND's other regions by default entry
  /// in model order where the path crosses it, then the target's default entry (an OR at its
  /// START, an AND in every region; none for a CONDITION target). Exactly the engines' calls.
  std::vector<int> entry;
  int activity_region = -1;  // a basic target's parent: rule 13(a) defers when it ran an activity this step
  int branches_of = -1;      // the target when it is a CONDITION: its branches continue the chain
  /// Fires whenever it is tried: no event, no guard, into a plain state (the candidates after it
  /// in the same list can never fire).
  bool unconditional = false;
};

/// What a step needs to know about one state.
struct StatePlan {
  std::vector<int> event_candidates;      // transitions out of it with an event, rule-8 order
  std::vector<int> eventless_candidates;  // eventless ones, rule-8 order
  std::vector<int> branches;              // a CONDITION: all its transitions, rule-8 order
  int start = -1;                         // an OR's START
  int end = -1;                           // an OR's END, -1 if none
  /// Rule 7: whether it can complete, and the OR states that must rest at their END for it (empty
  /// when it always has: a basic state, a START).
  bool can_complete = false;
  std::vector<int> completion;
  /// Rule 6 for a pass: an OR region through which a pass can try some candidate (a region for
  /// which this is false is never walked); as a child of a region, whether the pass has anything
  /// to do when it is the active child.
  bool pass_may_fire = false;
  bool visited_by_pass = false;
  /// Which rule-13 stamps some segment reads (a stamp nobody reads is never written by the
  /// compiled step): entered (it is on some segment's path), ran an activity (some segment's
  /// activity_region).
  bool stamp_entered = false;
  bool stamp_activity = false;
  /// The table engine's count of active, completed states with eventless transitions (a pass is
  /// skipped when it is 0 and no event is left): what entering this state adds to the count (a
  /// basic state or START with eventless transitions; an END whose OR has some), and whether it is
  /// an END in a region of an AND with eventless transitions, which may then complete too.
  int ready_weight = 0;
  bool ready_and = false;
};

/// The whole plan of one chart.
struct StepPlan {
  std::vector<int> rows;              // transition indices in table order: grouped by source, model order inside
  std::vector<SegmentPlan> segments;  // per transition index
  std::vector<StatePlan> states;      // per state id
  bool any_condition = false;         // some transition enters a CONDITION (compound transitions exist)
  std::vector<int> start_entry;       // every state Start() enters, in order: the root, then its default entry

  bool empty() const { return states.empty(); }
};

}  // namespace kse
