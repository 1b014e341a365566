// Test support: build small charts by hand (or with the Gaia templates of docs/gaia-templates.md) and record traces.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "kse/runtime/runtime.h"

namespace kse::rt::testing {

/// The test blackboard: flags the guards read, counters the activities bump.
struct TB {
  std::array<bool, 16> flag{};
  std::array<int, 32> runs{};  // runs[N]: how often Act<N> ran
  std::vector<int> order;      // Act<N> appends N when `record` (allocates: off in allocation tests)
  bool record = true;
  int counter = 0;
  std::vector<std::string>* log = nullptr;  // actions write "action N" here when set
};

template <int N>
void Act(TB& bb, Engine& /*k*/) {
  ++bb.runs[N];
  if (bb.record) bb.order.push_back(N);
}
template <int N>
bool Flag(TB& bb, const Engine& /*k*/) {
  return bb.flag[N];
}
template <int N>
bool NotFlag(TB& bb, const Engine& /*k*/) {
  return !bb.flag[N];
}
inline bool True(TB& /*bb*/, const Engine& /*k*/) { return true; }
template <int N>
void Log(TB& bb, Engine& /*k*/) {
  if (bb.log != nullptr) bb.log->push_back("action " + std::to_string(N));
}

/// Builds a Chart<TB> at run time; the rows live in the builder.
class ChartBuilder {
 public:
  explicit ChartBuilder(std::string name);

  /// Adds a state under `parent` (kNoState only for the first: the root OR). Path = parent/name.
  StateId Add(Kind kind, StateId parent, const std::string& name, Activity<TB> activity = nullptr);
  StateId Basic(StateId parent, const std::string& name, Activity<TB> activity = nullptr) {
    return Add(Kind::kBasic, parent, name, activity);
  }
  StateId Or(StateId parent, const std::string& name) { return Add(Kind::kOr, parent, name); }
  /// Adds a transition in model order; returns its index in creation order.
  int Tr(StateId source, StateId target, Guard<TB> guard = nullptr, Action<TB> action = nullptr,
         EventId event = kNoEvent);
  /// Sets guard/action/event of the (first) transition source -> target.
  void SetGuard(StateId source, StateId target, Guard<TB> guard);
  void SetAction(StateId source, StateId target, Action<TB> action);
  void On(StateId source, StateId target, EventId event);
  void SetKind(StateId state, Kind kind);
  void SetActivity(StateId state, Activity<TB> activity) { states_[static_cast<size_t>(state)].activity = activity; }
  void Events(std::vector<std::string> names) { event_names_ = std::move(names); }
  void Timers(std::vector<std::string> names) { timer_names_ = std::move(names); }

  // ---- Gaia templates (docs/gaia-templates.md), applied in place to F; they return the term node ids. ----
  /// t1 . ... . tn
  std::vector<StateId> Sequence(StateId f, const std::vector<std::string>& terms,
                                const std::vector<Kind>& kinds = {});
  /// t1 | ... | tn
  std::vector<StateId> Choice(StateId f, const std::vector<std::string>& terms,
                              const std::vector<Kind>& kinds = {});
  /// t1 || ... || tn: returns the term nodes (inside the AND's regions).
  std::vector<StateId> Parallel(StateId f, const std::vector<std::string>& terms,
                                const std::vector<Kind>& kinds = {});
  StateId Option(StateId f, const std::string& x, Kind kind = Kind::kBasic);
  StateId Star(StateId f, const std::string& x, Kind kind = Kind::kBasic);
  StateId Plus(StateId f, const std::string& x, Kind kind = Kind::kBasic);
  StateId Forever(StateId f, const std::string& x, Kind kind = Kind::kBasic);
  /// |x~|n: F becomes an AND of n regions, each START -> x -> END with x's forever loop x -> x.
  std::vector<StateId> Replicate(StateId f, const std::string& x, int n);

  /// The chart (valid until the builder changes or dies). Transitions are grouped by source. Its
  /// step plan is the generator's: the rows become a kse::Statechart planned by kse::PlanSteps.
  const Chart<TB>& Build();
  /// The state with that path ("root/a/b"), or kNoState.
  StateId Find(const std::string& path) const;
  StateId Child(StateId parent, const std::string& name) const;
  const std::vector<State<TB>>& states() const { return states_; }

 private:
  struct Tr_ {
    Transition<TB> row;
    int order;
  };
  bool Plannable() const;
  void Plan(const std::vector<Tr_>& sorted);

  std::string name_;
  std::vector<std::string> paths_;  // Build() points the rows at these
  std::vector<State<TB>> states_;
  std::vector<StateId> last_child_;
  std::vector<Tr_> transitions_;
  std::vector<Transition<TB>> rows_;
  std::vector<std::string> origins_;
  std::vector<std::string> event_names_, timer_names_;
  std::vector<TransitionId> candidates_;  // the step plan, from kse::PlanSteps over these rows
  std::vector<StateId> lists_;
  std::vector<const char*> event_ptrs_, timer_ptrs_;
  Chart<TB> chart_{};
};

/// Records every observer call as one line of text.
class Recorder : public Observer {
 public:
  std::vector<std::string> lines;
  void OnEntered(const Engine& e, StateId s) override { lines.push_back(std::string("enter ") + e.StatePath(s)); }
  void OnExited(const Engine& e, StateId s) override { lines.push_back(std::string("exit ") + e.StatePath(s)); }
  void OnTransition(const Engine& e, TransitionId t) override {
    lines.push_back(std::string("transition ") + e.TransitionOrigin(t));
  }
  void OnEvent(const Engine& e, const Event& ev, EventFate fate) override {
    static const char* const kFate[] = {"consumed", "discarded", "deferred"};
    lines.push_back(std::string("event ") + e.EventName(ev.id) + " " + kFate[static_cast<int>(fate)]);
  }
  void OnTimerFired(const Engine& e, TimerId t) override { lines.push_back(std::string("timer ") + e.TimerName(t)); }
};

/// Collects errors instead of printing them; installs itself on an engine.
struct ErrorLog {
  std::vector<ErrorId> ids;
  std::vector<std::string> texts;
  static void Handle(const Error& e, void* user) {
    auto* self = static_cast<ErrorLog*>(user);
    self->ids.push_back(e.id);
    self->texts.push_back(std::string(e.module) + ": " + e.what);
  }
  void Attach(Engine& engine) { engine.SetErrorHandler(&ErrorLog::Handle, this); }
  bool Has(ErrorId id) const {
    for (ErrorId i : ids) {
      if (i == id) return true;
    }
    return false;
  }
};

/// While alive, process-wide errors go to `log` (for errors raised at construction).
class ScopedDefaultErrors {
 public:
  explicit ScopedDefaultErrors(ErrorLog& log) { SetDefaultErrorHandler(&ErrorLog::Handle, &log); }
  ~ScopedDefaultErrors() { SetDefaultErrorHandler(nullptr, nullptr); }
};

/// "a, b, c" of the active configuration with a common prefix removed from each path.
std::string Config(const Engine& engine, const std::string& strip_prefix = "");
/// "1 2 3" of the order the activities ran in.
std::string Order(const TB& bb);

}  // namespace kse::rt::testing
