// The C++ emitter's chart tables: the state and transition rows with their step plan, the plan's lists, kChart.
#include <string>
#include <vector>

#include "emit/cpp/cpp_model.h"
#include "emit/printer.h"

namespace kse::cpp {
namespace {

const char* KindCpp(StateKind kind) {
  switch (kind) {
    case StateKind::kOr: return "Kind::kOr,";
    case StateKind::kAnd: return "Kind::kAnd,";
    case StateKind::kBasic: return "Kind::kBasic,";
    case StateKind::kStart: return "Kind::kStart,";
    case StateKind::kEnd: return "Kind::kEnd,";
    case StateKind::kCondition: return "Kind::kCondition,";
  }
  return "Kind::kOr,";
}

/// Ids as C++ initializers, `per_line` to a line, each line led by the index of its first id.
std::string IdLines(const std::vector<int>& ids, size_t per_line) {
  std::string out;
  for (size_t i = 0; i < ids.size(); ++i) {
    if (i % per_line == 0) out += (i == 0 ? "/* " : "\n/* ") + std::to_string(i) + " */";
    out += " " + std::to_string(ids[i]) + ",";
  }
  return out + "\n";
}

std::string IdText(StateId x) { return x == kNoState ? std::string("kNone,") : std::to_string(x) + ","; }

}  // namespace

void PrintChartTables(Printer& p, const Statechart& chart, const Plan& plan) {
  const StepPlan& steps = chart.step_plan;
  // The plan's shared lists: each transition row's entry path then its entries, then each state's
  // completion test; and each state's candidates as rows.
  std::vector<int> lists, candidates;
  std::vector<int> list_first(chart.transitions.size(), 0), completion_first(chart.states.size(), 0);
  for (int index : plan.transition_order) {
    const SegmentPlan& seg = steps.segments[static_cast<size_t>(index)];
    list_first[static_cast<size_t>(index)] = static_cast<int>(lists.size());
    lists.insert(lists.end(), seg.path.begin(), seg.path.end());
    lists.insert(lists.end(), seg.entry.begin(), seg.entry.end());
  }
  for (size_t id = 0; id < chart.states.size(); ++id) {
    const StatePlan& sp = steps.states[id];
    completion_first[id] = sp.completion.empty() ? 0 : static_cast<int>(lists.size());
    lists.insert(lists.end(), sp.completion.begin(), sp.completion.end());
    for (const std::vector<int>* group : {&sp.event_candidates, &sp.eventless_candidates, &sp.branches}) {
      for (int index : *group) candidates.push_back(steps.segments[static_cast<size_t>(index)].row);
    }
  }

  // The state table: one row per state, in model order.
  std::vector<int> first(chart.states.size(), 0);
  std::vector<int> count(chart.states.size(), 0);
  for (size_t row = 0; row < plan.transition_order.size(); ++row) {
    const StateId s = chart.transitions[static_cast<size_t>(plan.transition_order[row])].source;
    if (count[static_cast<size_t>(s)]++ == 0) first[static_cast<size_t>(s)] = static_cast<int>(row);
  }
  std::vector<std::vector<std::string>> rows = {{"// kind", "parent", "child", "next", "rows", "count", "start",
                                                 "events", "activity", "completion", "count", "ready", "and", "path",
                                                 "// id label"}};
  for (size_t id = 0; id < chart.states.size(); ++id) {
    const State& s = chart.states[id];
    const StatePlan& sp = steps.states[id];
    StateId next = kNoState;
    if (s.parent != kNoState) {
      const std::vector<StateId>& siblings = chart.state(s.parent).children;
      for (size_t j = 0; j + 1 < siblings.size(); ++j) {
        if (siblings[j] == static_cast<StateId>(id)) next = siblings[j + 1];
      }
    }
    const bool has_activity = s.kind == StateKind::kBasic && plan.activity_index.count(ActivityOf(s)) != 0;
    const int completion_count = sp.can_complete ? static_cast<int>(sp.completion.size()) : -1;
    rows.push_back({"{" + std::string(KindCpp(s.kind)), IdText(s.parent),
                    IdText(s.children.empty() ? kNoState : s.children.front()), IdText(next),
                    std::to_string(first[id]) + ",", std::to_string(count[id]) + ",", IdText(sp.start),
                    std::to_string(sp.event_candidates.size()) + ",",
                    has_activity ? "&Act_" + ActivityOf(s) + "," : "nullptr,", std::to_string(completion_first[id]) + ",",
                    std::to_string(completion_count) + ",", std::to_string(sp.ready_weight) + ",",
                    sp.ready_and ? "true," : "false,", Namer::StringLiteral(chart.Path(static_cast<StateId>(id))) + "},",
                    "// " + std::to_string(id) + " " + Namer::CommentText(s.label)});
  }
  p.Print("// clang-format off\n");
  p.Print("// The chart and its step plan (kse/runtime/chart.h): states, then transitions grouped by source.\n");
  p.Block({}, "constexpr kse::rt::State<Blackboard> kStates[] = {\n", [&] { p.Print(AlignColumns(rows)); }, "};\n\n");

  rows = {{"// source", "target", "event", "guard", "action", "exit", "lists", "path", "entry", "region", "branches",
           "origin"}};
  for (int index : plan.transition_order) {
    const size_t i = static_cast<size_t>(index);
    const Transition& t = chart.transitions[i];
    const SegmentPlan& seg = steps.segments[i];
    const int ev = plan.transition_event[i];
    const std::string origin = plan.transition_source[i] + " " + chart.state(t.source).label + "TO" + chart.state(t.target).label;
    rows.push_back({"{" + std::to_string(t.source) + ",", std::to_string(t.target) + ",",
                    ev < 0 ? "kNoEvent," : "kEvent_" + plan.events[static_cast<size_t>(ev)] + ",",
                    plan.guards[i].name.empty() ? "nullptr," : "&" + plan.guards[i].name + ",",
                    plan.actions[i].name.empty() ? "nullptr," : "&" + plan.actions[i].name + ",", IdText(seg.exit),
                    std::to_string(list_first[i]) + ",", std::to_string(seg.path.size()) + ",",
                    std::to_string(seg.entry.size()) + ",", IdText(seg.activity_region),
                    seg.branches_of != kNoState ? "true," : "false,", Namer::StringLiteral(origin) + "},"});
  }
  if (chart.transitions.empty()) {
    p.Print("constexpr kse::rt::Transition<Blackboard>* kTransitions = nullptr;\n"
            "constexpr kse::rt::TransitionId* kCandidates = nullptr;\n");
  } else {
    p.Block({}, "constexpr kse::rt::Transition<Blackboard> kTransitions[] = {\n", [&] { p.Print(AlignColumns(rows)); },
            "};\n");
    p.Print("// Each state's candidates in rule-8 order: rows, at the state's own rows' places.\n");
    p.Block({}, "constexpr kse::rt::TransitionId kCandidates[] = {\n", [&] { p.Print(IdLines(candidates, 20)); },
            "};\n");
  }
  if (lists.empty()) {
    p.Print("constexpr kse::rt::StateId* kLists = nullptr;\n");
  } else {
    p.Print("// Per transition row its entry path, then every state it enters; per state its completion test.\n");
    p.Block({}, "constexpr kse::rt::StateId kLists[] = {\n", [&] { p.Print(IdLines(lists, 20)); }, "};\n");
  }
  p.Print("// clang-format on\n\n");
  Printer::Vars cv = {{"name", Namer::StringLiteral(plan.model)}};
  cv["tcount"] = chart.transitions.empty() ? "0" : "static_cast<int>(std::size(kTransitions))";
  cv["events"] = plan.events.empty() ? "nullptr, 0" : "kEventNames, static_cast<int>(std::size(kEventNames))";
  cv["timers"] = plan.timers.empty() ? "nullptr, 0" : "kTimerNames, static_cast<int>(std::size(kTimerNames))";
  cv["lists"] = lists.empty() ? "0" : "static_cast<int>(std::size(kLists))";
  p.Print(cv, "constexpr kse::rt::Chart<Blackboard> kChart = {\n"
              "    $name$, kStates, static_cast<int>(std::size(kStates)), kTransitions, $tcount$,\n"
              "    $events$, $timers$, kCandidates, kLists, $lists$};\n\n");
}

}  // namespace kse::cpp
