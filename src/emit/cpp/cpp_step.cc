// The C++ emitter's compiled step: NAME::CompiledMachine, the chart's step plan printed as plain, named code.
//
// It prints what the step plan (model/step_plan.h) decided, and decides nothing itself: per OR
// region a function with a `switch` on its active child; per child its candidates in the plan's
// rule-8 order with the guards and actions as direct calls; per transition the plan's exit, the
// action and the plan's flattened entry as straight-line calls; the deferral stamps (rule 13)
// written and compared only where the plan says some transition reads them. States are enumerators
// named after their paths (Namer::StateNames), functions are named after their states and
// transitions, and each state's and transition's code follows a comment with its origin.
// tests/step_equivalence checks that it behaves as the table engine on every bundled model.
#include <string>
#include <vector>

#include "emit/cpp/cpp_model.h"

namespace kse::cpp {
namespace {

std::string Id(int x) { return std::to_string(x); }

class StepWriter {
 public:
  StepWriter(const Statechart& chart, const Plan& plan) : chart_(chart), plan_(plan), steps_(chart.step_plan) {}

  std::string Write();
  std::string Declarations();

 private:
  enum class Phase { kEvent, kEventless, kBranch };

  StateKind Kind(StateId s) const { return chart_.state(s).kind; }
  StateId Parent(StateId s) const { return chart_.state(s).parent; }
  const std::vector<StateId>& Children(StateId s) const { return chart_.state(s).children; }
  bool Composite(StateId s) const { return Kind(s) == StateKind::kOr || Kind(s) == StateKind::kAnd; }
  const StatePlan& At(StateId s) const { return steps_.states[static_cast<size_t>(s)]; }
  const SegmentPlan& Seg(int t) const { return steps_.segments[static_cast<size_t>(t)]; }
  const Transition& Tr(int t) const { return chart_.transitions[static_cast<size_t>(t)]; }

  /// A state's identifier (Pass_Move) and enumerator (kMove).
  const std::string& Name(StateId s) const { return plan_.state_names[static_cast<size_t>(s)]; }
  std::string K(StateId s) const { return "k" + Name(s); }
  /// Activate's and Deactivate's second argument: the parent when it is an OR.
  std::string OrParent(StateId s) const {
    const StateId p = Parent(s);
    return p != kNoState && Kind(p) == StateKind::kOr ? K(p) : "kNone";
  }
  /// "wumpie.live:5:31": where the state's formula text is.
  std::string StateOrigin(StateId s) const {
    const SourceRange& at = chart_.state(s).origin;
    if (!at.known()) return plan_.live_file;
    return BaseName(at.file) + ":" + Id(at.begin.line) + ":" + Id(at.begin.column);
  }
  std::string Path(StateId s) const { return Namer::CommentText(chart_.Path(s)); }
  bool IsChainSegment(int t) const {
    return Seg(t).branches_of != kNoState || Kind(Tr(t).source) == StateKind::kCondition;
  }
  const std::vector<int>& Candidates(StateId s, Phase phase) const {
    const StatePlan& sp = At(s);
    return phase == Phase::kEvent ? sp.event_candidates : phase == Phase::kEventless ? sp.eventless_candidates : sp.branches;
  }

  /// "// wumpie.kse.yaml:53  turnLeft -> end  [guard]/action" before a transition's code.
  std::string TransitionComment(int t) const {
    const Transition& tr = Tr(t);
    std::string text = plan_.transition_source[static_cast<size_t>(t)] + "  " + chart_.state(tr.source).name + " -> " +
                       chart_.state(tr.target).name;
    if (!tr.expr_text.empty()) text += "  " + tr.expr_text;
    return "// " + Namer::CommentText(text) + "\n";
  }

  /// Rule 7 as a C++ condition ("" = never completes).
  std::string Completed(StateId s) const {
    const StatePlan& sp = At(s);
    if (!sp.can_complete) return "";
    std::string all;
    for (StateId o : sp.completion) all += (all.empty() ? "" : " && ") + ("active_child_[" + K(o) + "] == " + K(At(o).end));
    return all.empty() ? "true" : all;
  }
  /// Rule 13(b): the segment would enter a state already entered in this step ("" = never).
  std::string EntersTwice(int t) const {
    std::string out;
    for (StateId x : Seg(t).path) out += (out.empty() ? "" : " || ") + ("entered_[" + K(x) + "] == stamp_");
    return out;
  }
  /// Rule 13(a): the basic target's region already ran an activity in this step ("" = never).
  std::string RanActivity(int t) const {
    const int region = Seg(t).activity_region;
    return region == kNoState ? "" : "ran_activity_[" + K(region) + "] == stamp_";
  }
  static std::string Or(const std::string& a, const std::string& b) {
    if (a.empty()) return b;
    if (b.empty()) return a;
    return a + " || " + b;
  }
  /// The enabling test of a transition in a phase: its event, then its guard ("" = always).
  std::string Enabled(int t, Phase phase) const {
    std::string test;
    const int event = plan_.transition_event[static_cast<size_t>(t)];
    if (event >= 0 && phase != Phase::kEventless) test = "pass_event_ == kEvent_" + plan_.events[static_cast<size_t>(event)];
    const std::string& guard = plan_.guards[static_cast<size_t>(t)].name;
    if (!guard.empty()) test += (test.empty() ? "" : " && ") + guard + "(*bb_, *this)";
    return test;
  }

  void Line(const std::string& indent, const std::string& text) { out_ += indent + text + "\n"; }

  /// Entering one state of a segment's (or Start's) entry: its flags, stamps, activity, the root's END.
  void WriteEnter(StateId s, const std::string& in) {
    Line(in, (At(s).stamp_entered ? "ActivateMarked(" : "Activate(") + K(s) + ", " + OrParent(s) + ");");
    const StateId p = Parent(s);
    if (Kind(s) == StateKind::kBasic) {
      const std::string activity = ActivityOf(chart_.state(s));
      if (plan_.activity_index.count(activity) != 0) {
        Line(in, "RunActivity(&Act_" + activity + ", " + (At(p).stamp_activity ? K(p) : "kNone") + ");");
      } else if (At(p).stamp_activity) {
        Line(in, "ran_activity_[" + K(p) + "] = stamp_;");
      }
    }
    if (Kind(s) == StateKind::kEnd && p == 0) Line(in, "Finish();");
  }
  /// One transition's exit, action and entry, from the plan.
  void WriteBody(int t, const std::string& in) {
    const SegmentPlan& seg = Seg(t);
    if (seg.exit != kNoState) {
      Line(in, Composite(seg.exit) ? "Exit_" + Name(seg.exit) + "();" : "Deactivate(" + K(seg.exit) + ", " + OrParent(seg.exit) + ");");
    }
    const std::string& action = plan_.actions[static_cast<size_t>(t)].name;
    if (!action.empty()) Line(in, action + "(*bb_, *this);");
    for (StateId s : seg.entry) WriteEnter(s, in);
  }

  /// The candidates of state `s` in one phase, inside its region's `case`. True when the code
  /// written always returns (its last candidate is unconditional).
  bool WritePhase(StateId s, Phase phase, const std::string& in) {
    const bool event = phase == Phase::kEvent;
    for (int t : Candidates(s, phase)) {
      const SegmentPlan& seg = Seg(t);
      out_ += in + TransitionComment(t);
      const std::string enabled = Enabled(t, phase);
      const bool chain = seg.branches_of != kNoState;
      const bool always = enabled.empty() && !chain;
      const std::string body = enabled.empty() ? in : in + "  ";
      if (!enabled.empty()) Line(in, "if (" + enabled + ") {");
      if (chain) {
        const std::string twice = EntersTwice(t);
        Line(body, "chain_[0] = " + Id(seg.row) + ";");
        Line(body, "if (const Try t = Branches_" + Name(seg.branches_of) + "(1, " + (twice.empty() ? "false" : twice) +
                       "); t != Try::kNo) return Chosen(t, " + (event ? "true" : "false") + ") && FireChain();");
      } else {
        const std::string defer = Or(EntersTwice(t), RanActivity(t));
        if (!defer.empty()) Line(body, "if (" + defer + ") return " + (event ? "DeferredEvent();" : "false;"));
        if (event) Line(body, "event_fired_in_pass_ = true;");
        Line(body, "if (!Fires(" + Id(seg.row) + ")) return true;  // rule 15 ended the step");
        WriteBody(t, body);
        Line(body, "return true;");
      }
      if (!enabled.empty()) Line(in, "}");
      // An unconditional candidate with a plain target always returns: the rest are unreachable.
      if (always) return true;
    }
    return false;
  }

  /// Rule 6 at one active child `c` of a region: its event candidates, its inside, then its
  /// eventless candidates once it has completed. The code returns whether the pass fired.
  void WriteChild(StateId c, const std::string& in) {
    bool returned = WritePhase(c, Phase::kEvent, in);
    if (!returned && Kind(c) == StateKind::kOr && At(c).pass_may_fire) {
      Line(in, "if (Pass_" + Name(c) + "()) return true;");
    } else if (!returned && Kind(c) == StateKind::kAnd) {
      std::vector<StateId> regions;
      for (StateId r : Children(c)) {
        if (At(r).pass_may_fire) regions.push_back(r);
      }
      if (!regions.empty()) {
        Line(in, "{");
        Line(in, "  // Every region in model order; a transition out of the AND ends the pass.");
        Line(in, "  bool any = false;");
        for (StateId r : regions) {
          Line(in, "  if (Pass_" + Name(r) + "()) any = true;");
          Line(in, "  if (livelock_ || active_[" + K(c) + "] == 0) return true;");
        }
        Line(in, "  if (any) return true;");
        Line(in, "}");
      }
    }
    const std::string completed = Completed(c);
    if (!returned && !Candidates(c, Phase::kEventless).empty() && !completed.empty()) {
      if (completed != "true") Line(in, "if (!(" + completed + ")) return false;  // not completed (rule 7)");
      returned = WritePhase(c, Phase::kEventless, in);
    }
    if (!returned) Line(in, "return false;");
  }

  /// A region of more than this many children gets one function per child (Try_S5) beside its
  /// `switch`: g++ -O2 takes time superlinear in a function's size (W4's ring of 1000 states in one
  /// function: 36 CPU s), and linear in the number of small ones.
  static constexpr size_t kInlineChildren = 32;
  bool SplitRegion(StateId region) const { return Children(region).size() > kInlineChildren; }

  void WritePass(StateId region) {
    out_ += "// Rule 6 in " + Path(region) + " (" + StateOrigin(region) + "): per active child, its event, inner, eventless steps.\n";
    // Each region's pass is called from one place (its parent's pass, or Step): always inlined, it
    // costs no code and saves a call per level (W2: the root's pass folded into Step).
    Line("", "KSE_RT_STEP_INLINE bool CompiledMachine::Pass_" + Name(region) + "() {");
    Line("  ", "switch (active_child_[" + K(region) + "]) {");
    const bool split = SplitRegion(region);
    for (StateId c : Children(region)) {
      if (!At(c).visited_by_pass) continue;
      if (split) {
        Line("    ", "case " + K(c) + ": return Try_" + Name(c) + "();");
        continue;
      }
      Line("    ", "case " + K(c) + ":  // " + StateOrigin(c));
      WriteChild(c, "      ");
    }
    Line("    ", "default:");
    Line("    ", "  return false;");
    Line("  ", "}");
    Line("", "}");
    Line("", "");
    if (!split) return;
    for (StateId c : Children(region)) {
      if (!At(c).visited_by_pass) continue;
      Line("", "bool CompiledMachine::Try_" + Name(c) + "() {  // " + StateOrigin(c) + "  " + Path(c));
      WriteChild(c, "  ");
      Line("", "}");
      Line("", "");
    }
  }

  void WriteBranches(StateId cond) {
    const std::vector<int>& branches = Candidates(cond, Phase::kBranch);
    out_ += "// The branches of " + Path(cond) + " (" + StateOrigin(cond) + "), after the segments in chain_[0..depth) (rule 9).\n";
    Line("", "inline CompiledMachine::Try CompiledMachine::Branches_" + Name(cond) + "(int depth, " +
                 (branches.empty() ? "[[maybe_unused]] " : "") + "bool twice) {");
    Line("  ", "if (depth >= kse::rt::kMaxDepth) return Try::kNo;  // a chain longer than the runtime's bound");
    bool returned = false;
    for (int t : branches) {
      const SegmentPlan& seg = Seg(t);
      out_ += "  " + TransitionComment(t);
      const std::string enabled = Enabled(t, Phase::kBranch);
      const std::string twice = Or("twice", EntersTwice(t));
      if (seg.branches_of == kNoState) {
        const std::string branch = "return Branch(depth, " + Id(seg.row) + ", " + Or(twice, RanActivity(t)) + ");";
        Line("  ", enabled.empty() ? branch : "if (" + enabled + ") " + branch);
        if (enabled.empty()) {
          returned = true;
          break;
        }
        continue;
      }
      const std::string in = enabled.empty() ? "  " : "    ";
      if (!enabled.empty()) Line("  ", "if (" + enabled + ") {");
      Line(in, "chain_[depth] = " + Id(seg.row) + ";");
      Line(in, "if (const Try t = Branches_" + Name(seg.branches_of) + "(depth + 1, " + twice + "); t != Try::kNo) return t;");
      if (!enabled.empty()) Line("  ", "}");
    }
    if (!returned) Line("  ", "return Try::kNo;");
    Line("", "}");
    Line("", "");
  }

  /// Exiting a composite state: its active descendants inner to outer, then itself.
  void WriteExit(StateId s) {
    Line("", "inline void CompiledMachine::Exit_" + Name(s) + "() {  // " + StateOrigin(s) + "  " + Path(s));
    if (Kind(s) == StateKind::kOr) {
      std::vector<StateId> composite;
      for (StateId c : Children(s)) {
        if (Composite(c)) composite.push_back(c);
      }
      if (composite.empty()) {
        Line("  ", "DeactivateChild(" + K(s) + ");");
      } else if (composite.size() == 1) {
        Line("  ", "if (active_child_[" + K(s) + "] == " + K(composite[0]) + ") Exit_" + Name(composite[0]) + "(); else DeactivateChild(" + K(s) + ");");
      } else {
        Line("  ", "switch (active_child_[" + K(s) + "]) {");
        for (StateId c : composite) {
          Line("    ", "case " + K(c) + ":");
          Line("    ", "  Exit_" + Name(c) + "();");
          Line("    ", "  break;");
        }
        Line("    ", "default:");
        Line("    ", "  DeactivateChild(" + K(s) + ");  // a leaf");
        Line("  ", "}");
      }
    } else {
      const std::vector<StateId>& regions = Children(s);
      for (auto it = regions.rbegin(); it != regions.rend(); ++it) {
        Line("  ", "if (active_[" + K(*it) + "] != 0) Exit_" + Name(*it) + "();");
      }
    }
    Line("  ", "Deactivate(" + K(s) + ", " + OrParent(s) + ");");
    Line("", "}");
    Line("", "");
  }

  std::vector<StateId> Regions() const {
    std::vector<StateId> out;
    for (StateId s = 0; s < static_cast<StateId>(chart_.states.size()); ++s) {
      if (Kind(s) == StateKind::kOr && At(s).pass_may_fire) out.push_back(s);
    }
    return out;
  }
  std::vector<StateId> OfKind(bool composite) const {
    std::vector<StateId> out;
    for (StateId s = 0; s < static_cast<StateId>(chart_.states.size()); ++s) {
      if (composite ? Composite(s) : Kind(s) == StateKind::kCondition) out.push_back(s);
    }
    return out;
  }
  std::vector<int> ChainSegments() const {
    std::vector<int> out;
    for (int t : steps_.rows) {
      if (IsChainSegment(t)) out.push_back(t);
    }
    return out;
  }

  const Statechart& chart_;
  const Plan& plan_;
  const StepPlan& steps_;
  std::string out_;
};

std::string StepWriter::Declarations() {
  std::string out = "  // The step's pieces (" + plan_.behavior_source + "): per region its pass, per CONDITION its branches,\n"
                    "  // per composite state its exit; `inline`, so that g++ folds a region's pass into its parent's.\n";
  for (StateId s : Regions()) {
    out += "  inline bool Pass_" + Name(s) + "();\n";
    if (!SplitRegion(s)) continue;
    for (StateId c : Children(s)) {
      if (At(c).visited_by_pass) out += "  bool Try_" + Name(c) + "();\n";
    }
  }
  for (StateId s : OfKind(false)) out += "  inline Try Branches_" + Name(s) + "(int depth, bool twice);\n";
  for (StateId s : OfKind(true)) out += "  inline void Exit_" + Name(s) + "();\n";
  if (steps_.any_condition) out += "  inline bool FireChain();\n";
  return out;
}

std::string StepWriter::Write() {
  out_ += "// ---- The compiled step: the chart's step plan (docs/semantics.md) as plain code, the rules of the table\n"
          "// engine kse::rt::Machine<Blackboard> (tests/step_equivalence compares them); numbers are kTransitions rows. ----\n\n";
  Line("", "// The states: rows of kStates.");
  Line("", "enum : kse::rt::StateId {");
  for (StateId s = 0; s < static_cast<StateId>(chart_.states.size()); ++s) {
    Line("  ", K(s) + " = " + Id(s) + ",  // " + StateOrigin(s) + "  " + Path(s));
  }
  Line("", "};");
  Line("", "");
  Line("", "CompiledMachine::CompiledMachine(Blackboard& bb, kse::rt::Clock& clock, const kse::rt::Options& options)");
  Line("", "    : kse::rt::CompiledMachine<Blackboard>(kChart, bb, clock, options) {}");
  Line("", "");
  Line("", "void CompiledMachine::Start() {");
  Line("  ", "if (!MayStart()) return;");
  Line("  ", "if (active_[" + K(0) + "] != 0) Exit_" + Name(0) + "();  // a finished run still shows its END");
  Line("  ", "Started();");
  for (StateId s : steps_.start_entry) WriteEnter(s, "  ");
  Line("", "}");
  Line("", "");
  Line("", "void CompiledMachine::Stop() {");
  Line("  ", "if (!MayStop()) return;");
  Line("  ", "if (active_[" + K(0) + "] != 0) Exit_" + Name(0) + "();");
  Line("  ", "Stopped();");
  Line("", "}");
  Line("", "");
  out_ += "// Passes until one fires nothing (rule 6); the event is spent after the pass that used it (rule 14).\n";
  Line("", "kse::rt::StepResult CompiledMachine::Step() {");
  Line("  ", "kse::rt::StepResult result;");
  Line("  ", "if (!BeginCompiledStep(&result)) return result;");
  if (At(0).pass_may_fire) {
    Line("  ", "do BeginPass(); while (EndPass(Pass_" + Name(0) + "()));");
  } else {
    Line("  ", "BeginPass();  // nothing in this chart can fire");
    Line("  ", "EndPass(false);");
  }
  Line("  ", "return EndCompiledStep();");
  Line("", "}");
  Line("", "");
  for (StateId s : Regions()) WritePass(s);
  for (StateId s : OfKind(false)) WriteBranches(s);
  if (steps_.any_condition) {
    out_ += "// A compound transition (rule 9): its segments in order. True: the pass progressed.\n";
    Line("", "inline bool CompiledMachine::FireChain() {");
    Line("  ", "if (!MayFire(chain_[0])) return true;");
    Line("  ", "for (int k = 0; k < chain_len_ && running_; ++k) {  // stops when the root reached its END");
    Line("  ", "  Fired(chain_[k]);");
    Line("  ", "  switch (chain_[k]) {");
    for (int t : ChainSegments()) {
      Line("      ", "case " + Id(Seg(t).row) + ":  " + TransitionComment(t).substr(0, TransitionComment(t).size() - 1));
      WriteBody(t, "        ");
      Line("        ", "break;");
    }
    Line("  ", "    default: break;");
    Line("  ", "  }");
    Line("  ", "}");
    Line("  ", "return true;");
    Line("", "}");
    Line("", "");
  }
  for (StateId s : OfKind(true)) WriteExit(s);
  out_.pop_back();  // the blank line after the last function: the printer adds one
  return std::move(out_);
}

}  // namespace

std::string PrintCompiledStep(const Statechart& chart, const Plan& plan) { return StepWriter(chart, plan).Write(); }
std::string PrintCompiledStepDeclarations(const Statechart& chart, const Plan& plan) {
  return StepWriter(chart, plan).Declarations();
}

}  // namespace kse::cpp
