// The C++ emitter's compiled step: NAME::CompiledMachine, the chart's Start/Stop/Step as straight-line code.
//
// It writes the algorithm of the table engine kse::rt::Machine (runtime/include/kse/runtime/
// machine_impl.h, docs/semantics.md) with everything the tables fix decided here, at generation
// time: per OR region a `switch` on its active child; per state its candidates in rule-8 order with
// the guards and actions as direct calls; per transition its exit, action and entry as straight-line
// calls (the least common ancestor, the state to exit and the entry path computed once, here); the
// deferral stamps (rule 13) compared only for the states an entry path contains; completion tests
// only where a state has eventless transitions. tests/step_equivalence checks that it behaves as the
// table engine on every bundled model.
#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "emit/cpp/cpp_model.h"

namespace kse::cpp {
namespace {

std::string Id(int x) { return std::to_string(x); }

class StepWriter {
 public:
  StepWriter(const Statechart& chart, const Plan& plan) : chart_(chart), plan_(plan), steps_(chart.step_plan) {
    const int n = static_cast<int>(steps_.rows.size());
    rows_.resize(static_cast<size_t>(n));
    for (int r = 0; r < n; ++r) {
      Row& row = rows_[static_cast<size_t>(r)];
      row.index = static_cast<size_t>(steps_.rows[static_cast<size_t>(r)]);
      const Transition& t = chart.transitions[row.index];
      const SegmentPlan& seg = steps_.segments[row.index];
      row.source = t.source;
      row.target = t.target;
      row.event = plan.transition_event[row.index];
      row.lca = seg.lca;
      row.path.assign(seg.path.rbegin(), seg.path.rend());
      if (seg.branches_of != kNoState) chain_rows_.insert(r);
      if (Kind(t.source) == StateKind::kCondition) chain_rows_.insert(r);
    }
  }

  std::string Write();

 private:
  struct Row {
    size_t index = 0;  // the model transition
    StateId source = kNoState, target = kNoState, lca = kNoState;
    int event = -1;
    std::vector<StateId> path;  // entered states, inner (first) to outer (just below lca)
  };
  enum class Phase { kEvent, kEventless, kBranch };

  StateKind Kind(StateId s) const { return chart_.state(s).kind; }
  StateId Parent(StateId s) const { return chart_.state(s).parent; }
  const std::vector<StateId>& Children(StateId s) const { return chart_.state(s).children; }
  std::string Path(StateId s) const { return Namer::CommentText(chart_.Path(s)); }

  const StatePlan& At(StateId s) const { return steps_.states[static_cast<size_t>(s)]; }

  /// A state's rows in trial order (rule 8), from the step plan.
  std::vector<int> Candidates(StateId s, Phase phase) const {
    const StatePlan& sp = At(s);
    const std::vector<int>& list = phase == Phase::kEvent       ? sp.event_candidates
                                   : phase == Phase::kEventless ? sp.eventless_candidates
                                                                : sp.branches;
    std::vector<int> out;
    for (int t : list) out.push_back(steps_.segments[static_cast<size_t>(t)].row);
    return out;
  }

  StateId Start(StateId s) const { return At(s).start; }

  /// Rule 7 as a C++ condition ("" = never completes).
  std::string Completed(StateId s) const {
    const StatePlan& sp = At(s);
    if (!sp.can_complete) return "";
    std::string all;
    for (StateId o : sp.completion) {
      all += (all.empty() ? "" : " && ") + std::string("active_child_[") + Id(o) + "] == " + Id(At(o).end);
    }
    return all.empty() ? "true" : all;
  }

  /// Whether a pass through region `s` (an OR) can try any candidate.
  bool PassNeeded(StateId s) const { return At(s).pass_may_fire; }
  /// A CONDITION is never active; its rows are branches, tried by Branches<c>.
  bool ChildNeeded(StateId c) const { return At(c).visited_by_pass; }

  std::string RowComment(int r) const {
    const Row& row = rows_[static_cast<size_t>(r)];
    const Transition& t = chart_.transitions[row.index];
    std::string text = "row " + Id(r) + ": " + chart_.state(t.source).name + " -> " + chart_.state(t.target).name;
    if (!t.expr_text.empty()) text += "  " + t.expr_text;
    return "// " + Namer::CommentText(text) + "\n";
  }

  /// The rule-13 test of one segment: it would enter a state already entered in this step ("" = never).
  std::string EntersTwice(int r) const {
    std::string out;
    for (StateId x : rows_[static_cast<size_t>(r)].path) {
      out += (out.empty() ? "" : " || ") + std::string("entered_[") + Id(x) + "] == stamp_";
    }
    return out;
  }
  /// The rule-13 test of the last segment: its basic target's region already ran an activity.
  std::string RanActivity(int r) const {
    const Row& row = rows_[static_cast<size_t>(r)];
    if (Kind(row.target) != StateKind::kBasic) return "";
    return "ran_activity_[" + Id(Parent(row.target)) + "] == stamp_";
  }
  static std::string Or(const std::string& a, const std::string& b) {
    if (a.empty()) return b;
    if (b.empty()) return a;
    return a + " || " + b;
  }

  /// The enabling test of a row in a phase: its event, then its guard ("" = always).
  std::string Enabled(int r, Phase phase) const {
    const Row& row = rows_[static_cast<size_t>(r)];
    std::string test;
    if (row.event >= 0 && phase != Phase::kEventless) {
      test = "pass_event_ == kEvent_" + plan_.events[static_cast<size_t>(row.event)];
    }
    if (!plan_.guards[row.index].name.empty()) test += (test.empty() ? "" : " && ") + plan_.guards[row.index].name + "(*bb_, *this)";
    return test;
  }

  void Line(const std::string& indent, const std::string& text) { out_ += indent + text + "\n"; }

  /// The candidates of state `s` in one phase, inside Pass<region>'s `case s:`. True when the code
  /// written always returns (its last candidate is unconditional).
  bool WritePhase(StateId s, Phase phase, const std::string& in) {
    const bool event = phase == Phase::kEvent;
    for (int r : Candidates(s, phase)) {
      const Row& row = rows_[static_cast<size_t>(r)];
      out_ += in + RowComment(r);
      const std::string enabled = Enabled(r, phase);
      const bool always = enabled.empty() && Kind(row.target) != StateKind::kCondition;
      std::string body = in;
      if (!always) {
        Line(in, enabled.empty() ? "{" : "if (" + enabled + ") {");
        body += "  ";
      }
      const std::string deferred = event ? "DeferEvent();\n" + body + "  return false;" : "return false;";
      if (Kind(row.target) == StateKind::kCondition) {
        Line(body, "chain_[0] = " + Id(r) + ";");
        const std::string twice = EntersTwice(r);
        Line(body, "const Try t = Branches<" + Id(row.target) + ">(1, " + (twice.empty() ? "false" : twice) + ");");
        Line(body, "if (t == Try::kDeferred) {");
        Line(body, "  " + deferred);
        Line(body, "}");
        Line(body, "if (t == Try::kFire) {");
        if (event) Line(body, "  event_fired_in_pass_ = true;");
        Line(body, "  FireChain();");
        Line(body, "  return true;");
        Line(body, "}");
      } else {
        const std::string defer = Or(EntersTwice(r), RanActivity(r));
        if (!defer.empty()) {
          Line(body, "if (" + defer + ") {");
          Line(body, "  " + deferred);
          Line(body, "}");
        }
        if (event) Line(body, "event_fired_in_pass_ = true;");
        Line(body, "if (MayFire(" + Id(r) + ")) Fire<" + Id(r) + ">();");
        Line(body, "return true;");
      }
      // An unconditional candidate with a plain target always returns: the rest are unreachable.
      if (always) return true;
      Line(in, "}");
    }
    return false;
  }

  void WritePass(StateId region) {
    out_ += "// Rule 6 in region " + Path(region) + ": per active child, its event transitions, its inside,\n"
            "// then its eventless transitions once it has completed.\n";
    Line("", "template <>");
    Line("", "inline bool CompiledMachine::Pass<" + Id(region) + ">() {");
    Line("", "  switch (active_child_[" + Id(region) + "]) {");
    for (StateId c : Children(region)) {
      if (!ChildNeeded(c)) continue;
      Line("    ", "case " + Id(c) + ": {  // " + Path(c));
      const std::string in = "      ";
      WritePhase(c, Phase::kEvent, in);
      if (Kind(c) == StateKind::kOr && PassNeeded(c)) {
        Line(in, "if (Pass<" + Id(c) + ">()) return true;");
      } else if (Kind(c) == StateKind::kAnd) {
        std::vector<StateId> regions;
        for (StateId r : Children(c)) {
          if (PassNeeded(r)) regions.push_back(r);
        }
        if (!regions.empty()) {
          Line(in, "{");
          Line(in, "  // Every region in model order; a transition out of the AND ends the pass.");
          Line(in, "  bool any = false;");
          for (StateId r : regions) {
            Line(in, "  if (Pass<" + Id(r) + ">()) any = true;");
            Line(in, "  if (livelock_ || active_[" + Id(c) + "] == 0) return true;");
          }
          Line(in, "  if (any) return true;");
          Line(in, "}");
        }
      }
      const std::string completed = Completed(c);
      const std::vector<int> eventless = Candidates(c, Phase::kEventless);
      bool returned = false;
      if (!eventless.empty() && !completed.empty()) {
        if (completed == "true") {
          returned = WritePhase(c, Phase::kEventless, in);
        } else {
          Line(in, "if (" + completed + ") {");
          WritePhase(c, Phase::kEventless, in + "  ");
          Line(in, "}");
        }
      }
      if (!returned) Line(in, "return false;");
      Line("    ", "}");
    }
    Line("    ", "default:");
    Line("    ", "  return false;");
    Line("  ", "}");
    Line("", "}");
    Line("", "");
  }

  void WriteBranches(StateId cond) {
    out_ += "// The branches of " + Path(cond) + " (rule 9), after the segments in chain_[0..depth).\n";
    Line("", "template <>");
    Line("", "inline CompiledMachine::Try CompiledMachine::Branches<" + Id(cond) + ">(int depth, [[maybe_unused]] bool twice) {");
    Line("  ", "if (depth >= kse::rt::kMaxDepth) return Try::kNo;  // a chain longer than any template makes");
    for (int r : Candidates(cond, Phase::kBranch)) {
      const Row& row = rows_[static_cast<size_t>(r)];
      out_ += "  " + RowComment(r);
      const std::string enabled = Enabled(r, Phase::kBranch);
      Line("  ", enabled.empty() ? "{" : "if (" + enabled + ") {");
      Line("    ", "chain_[depth] = " + Id(r) + ";");
      const std::string twice = Or("twice", EntersTwice(r));
      if (Kind(row.target) == StateKind::kCondition) {
        Line("    ", "const Try t = Branches<" + Id(row.target) + ">(depth + 1, " + twice + ");");
        Line("    ", "if (t != Try::kNo) return t;");
      } else {
        Line("    ", "chain_len_ = depth + 1;");
        Line("    ", "return " + Or(twice, RanActivity(r)) + " ? Try::kDeferred : Try::kFire;");
      }
      Line("  ", "}");
      if (enabled.empty() && Kind(row.target) != StateKind::kCondition) break;
    }
    Line("  ", "return Try::kNo;");
    Line("", "}");
    Line("", "");
  }

  /// Entry along a path (rule 10): outer to inner, an AND's other regions by default in model order.
  void WriteEnterPath(const Row& row, int j, bool default_at_end, const std::string& in) {
    const StateId x = row.path[static_cast<size_t>(j)];
    Line(in, "Enter<" + Id(x) + ">();");
    if (j == 0) {
      if (default_at_end) WriteEnterInside(x, in);
      return;
    }
    if (Kind(x) == StateKind::kAnd) {
      for (StateId r : Children(x)) {
        if (r == row.path[static_cast<size_t>(j - 1)]) {
          WriteEnterPath(row, j - 1, default_at_end, in);
        } else {
          Line(in, EnterDefaultCall(r));
        }
      }
    } else {
      WriteEnterPath(row, j - 1, default_at_end, in);
    }
  }
  void WriteEnterInside(StateId s, const std::string& in) {
    if (Kind(s) == StateKind::kOr) {
      Line(in, EnterDefaultCall(Start(s)));
    } else if (Kind(s) == StateKind::kAnd) {
      for (StateId r : Children(s)) Line(in, EnterDefaultCall(r));
    }
  }
  std::string EnterDefaultCall(StateId s) const {
    const bool composite = Kind(s) == StateKind::kOr || Kind(s) == StateKind::kAnd;
    return (composite ? "EnterDefault<" : "Enter<") + Id(s) + ">();";
  }

  void WriteFire(int r) {
    const Row& row = rows_[static_cast<size_t>(r)];
    const Transition& t = chart_.transitions[row.index];
    out_ += RowComment(r);
    Line("", "template <>");
    Line("", "inline void CompiledMachine::Fire<" + Id(r) + ">() {");
    Line("  ", "if (observer_ != nullptr) observer_->OnTransition(*this, " + Id(r) + ");");
    // A CONDITION is never active: a segment out of one exits nothing.
    const SegmentPlan& seg = steps_.segments[row.index];
    if (seg.exit != kNoState) Line("  ", "Exit<" + Id(seg.exit) + ">();");
    if (!plan_.actions[row.index].name.empty()) Line("  ", plan_.actions[row.index].name + "(*bb_, *this);");
    if (!row.path.empty()) {
      WriteEnterPath(row, static_cast<int>(row.path.size()) - 1, Kind(t.target) != StateKind::kCondition, "  ");
    }
    Line("", "}");
    Line("", "");
  }

  void WriteEnter(StateId s) {
    const StateId p = Parent(s);
    out_ += "// Entering " + Path(s) + ".\n";
    Line("", "template <>");
    Line("", "inline void CompiledMachine::Enter<" + Id(s) + ">() {");
    Line("  ", "active_[" + Id(s) + "] = 1;");
    if (At(s).stamp_entered) Line("  ", "entered_[" + Id(s) + "] = stamp_;");
    if (p != kNoState && Kind(p) == StateKind::kOr) Line("  ", "active_child_[" + Id(p) + "] = " + Id(s) + ";");
    Line("  ", "if (observer_ != nullptr) observer_->OnEntered(*this, " + Id(s) + ");");
    if (Kind(s) == StateKind::kBasic) {
      if (At(p).stamp_activity) Line("  ", "ran_activity_[" + Id(p) + "] = stamp_;");
      const std::string activity = ActivityOf(chart_.state(s));
      if (plan_.activity_index.count(activity) != 0) Line("  ", "Act_" + activity + "(*bb_, *this);");
    }
    if (Kind(s) == StateKind::kEnd && p == 0) Line("  ", "Finish();");
    Line("", "}");
    Line("", "");
    if (Kind(s) == StateKind::kOr || Kind(s) == StateKind::kAnd) {
      Line("", "template <>");
      Line("", "inline void CompiledMachine::EnterDefault<" + Id(s) + ">() {");
      Line("  ", "Enter<" + Id(s) + ">();");
      WriteEnterInside(s, "  ");
      Line("", "}");
      Line("", "");
    }
  }

  void WriteExit(StateId s) {
    const StateId p = Parent(s);
    out_ += "// Exiting " + Path(s) + ", inner to outer.\n";
    Line("", "template <>");
    Line("", "inline void CompiledMachine::Exit<" + Id(s) + ">() {");
    if (Kind(s) == StateKind::kOr) {
      Line("  ", "switch (active_child_[" + Id(s) + "]) {");
      for (StateId c : Children(s)) {
        if (Kind(c) == StateKind::kCondition) continue;  // never active
        Line("    ", "case " + Id(c) + ":");
        Line("    ", "  Exit<" + Id(c) + ">();");
        Line("    ", "  break;");
      }
      Line("    ", "default:");
      Line("    ", "  break;");
      Line("  ", "}");
    } else if (Kind(s) == StateKind::kAnd) {
      const std::vector<StateId>& regions = Children(s);
      for (auto it = regions.rbegin(); it != regions.rend(); ++it) {
        Line("  ", "if (active_[" + Id(*it) + "] != 0) Exit<" + Id(*it) + ">();");
      }
    }
    Line("  ", "active_[" + Id(s) + "] = 0;");
    if (p != kNoState && Kind(p) == StateKind::kOr) Line("  ", "active_child_[" + Id(p) + "] = kNone;");
    Line("  ", "if (observer_ != nullptr) observer_->OnExited(*this, " + Id(s) + ");");
    Line("", "}");
    Line("", "");
  }

  const Statechart& chart_;
  const Plan& plan_;
  const StepPlan& steps_;
  std::vector<Row> rows_;
  std::set<int> chain_rows_;   // rows into or out of a CONDITION: fired by FireChain
  std::string out_;
};

std::string StepWriter::Write() {
  const int state_count = static_cast<int>(chart_.states.size());
  std::vector<StateId> regions, conditions, states;
  for (StateId s = 0; s < state_count; ++s) {
    if (Kind(s) == StateKind::kOr && PassNeeded(s)) regions.push_back(s);
    if (Kind(s) == StateKind::kCondition) {
      conditions.push_back(s);
    } else {
      states.push_back(s);
    }
  }
  out_ += "// ---- The compiled step: the rules of docs/semantics.md as straight-line code. ----\n"
          "// The same rules as the table engine kse::rt::Machine<Blackboard> over kChart (tests/step_equivalence\n"
          "// compares them); every id below is a row of kStates or kTransitions. The specializations are\n"
          "// `inline` so that the compiler folds each region's pass into its parent's (one call per level saved).\n\n";
  for (StateId s : regions) Line("", "template <> inline bool CompiledMachine::Pass<" + Id(s) + ">();");
  for (StateId s : conditions) Line("", "template <> inline CompiledMachine::Try CompiledMachine::Branches<" + Id(s) + ">(int, bool);");
  for (StateId s : states) {
    Line("", "template <> inline void CompiledMachine::Enter<" + Id(s) + ">();");
    if (Kind(s) == StateKind::kOr || Kind(s) == StateKind::kAnd) {
      Line("", "template <> inline void CompiledMachine::EnterDefault<" + Id(s) + ">();");
    }
    Line("", "template <> inline void CompiledMachine::Exit<" + Id(s) + ">();");
  }
  for (size_t r = 0; r < rows_.size(); ++r) Line("", "template <> inline void CompiledMachine::Fire<" + Id(static_cast<int>(r)) + ">();");
  Line("", "");

  Line("", "CompiledMachine::CompiledMachine(Blackboard& bb, kse::rt::Clock& clock, const kse::rt::Options& options)");
  Line("", "    : kse::rt::CompiledMachine<Blackboard>(kChart, bb, clock, options) {}");
  Line("", "");
  Line("", "void CompiledMachine::Start() {");
  Line("  ", "if (!MayStart()) return;");
  Line("  ", "if (active_[0] != 0) Exit<0>();  // a finished run still shows root/END");
  Line("  ", "Started();");
  Line("  ", "EnterDefault<0>();");
  Line("", "}");
  Line("", "");
  Line("", "void CompiledMachine::Stop() {");
  Line("  ", "if (!MayStop()) return;");
  Line("  ", "if (active_[0] != 0) Exit<0>();");
  Line("  ", "Stopped();");
  Line("", "}");
  Line("", "");
  out_ += "// Passes until one fires nothing (rule 6); the event is spent after the pass that used it (rule 14).\n";
  Line("", "kse::rt::StepResult CompiledMachine::Step() {");
  Line("  ", "kse::rt::StepResult result;");
  Line("  ", "if (!BeginCompiledStep(&result)) return result;");
  if (PassNeeded(0)) {
    Line("  ", "do {");
    Line("  ", "  BeginPass();");
    Line("  ", "} while (EndPass(Pass<0>()));");
  } else {
    Line("  ", "BeginPass();  // nothing in this chart can fire");
    Line("  ", "EndPass(false);");
  }
  Line("  ", "return EndCompiledStep();");
  Line("", "}");
  Line("", "");

  if (steps_.any_condition) {
    out_ += "// A compound transition (rule 9): its segments in order, each exit, action and entry.\n";
    Line("", "void CompiledMachine::FireChain() {");
    Line("  ", "if (!MayFire(chain_[0])) return;");
    Line("  ", "for (int k = 0; k < chain_len_; ++k) {");
    Line("  ", "  switch (chain_[k]) {");
    for (int r : chain_rows_) {
      Line("  ", "    case " + Id(r) + ":");
      Line("  ", "      Fire<" + Id(r) + ">();");
      Line("  ", "      break;");
    }
    Line("  ", "    default:");
    Line("  ", "      break;");
    Line("  ", "  }");
    Line("  ", "  if (!running_) return;  // the root reached its END");
    Line("  ", "}");
    Line("", "}");
  } else {
    Line("", "void CompiledMachine::FireChain() {}  // no CONDITION in this chart");
  }
  Line("", "");

  for (StateId s : regions) WritePass(s);
  for (StateId s : conditions) WriteBranches(s);
  for (size_t r = 0; r < rows_.size(); ++r) WriteFire(static_cast<int>(r));
  for (StateId s : states) {
    WriteEnter(s);
    WriteExit(s);
  }
  return std::move(out_);
}

}  // namespace

std::string PrintCompiledStep(const Statechart& chart, const Plan& plan) { return StepWriter(chart, plan).Write(); }

}  // namespace kse::cpp
