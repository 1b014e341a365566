// The C++ emitter's chart tables: the state and transition rows both engines read, and kChart.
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

}  // namespace

void PrintChartTables(Printer& p, const Statechart& chart, const Plan& plan) {
  // The state table: one row per state, in model order.
  std::vector<int> first(chart.states.size(), 0);
  std::vector<int> count(chart.states.size(), 0);
  for (size_t row = 0; row < plan.transition_order.size(); ++row) {
    const StateId s = chart.transitions[static_cast<size_t>(plan.transition_order[row])].source;
    if (count[static_cast<size_t>(s)]++ == 0) first[static_cast<size_t>(s)] = static_cast<int>(row);
  }
  std::vector<std::vector<std::string>> rows = {
      {"// kind", "parent", "first child", "next sibling", "first tr", "count", "activity", "path", "// id label"}};
  for (size_t id = 0; id < chart.states.size(); ++id) {
    const State& s = chart.states[id];
    StateId next = kNoState;
    if (s.parent != kNoState) {
      const std::vector<StateId>& siblings = chart.state(s.parent).children;
      for (size_t j = 0; j + 1 < siblings.size(); ++j) {
        if (siblings[j] == static_cast<StateId>(id)) next = siblings[j + 1];
      }
    }
    auto idText = [](StateId x) { return x == kNoState ? std::string("kNone,") : std::to_string(x) + ","; };
    const bool has_activity = s.kind == StateKind::kBasic && plan.activity_index.count(ActivityOf(s)) != 0;
    rows.push_back({"{" + std::string(KindCpp(s.kind)), idText(s.parent),
                    idText(s.children.empty() ? kNoState : s.children.front()), idText(next),
                    std::to_string(first[id]) + ",", std::to_string(count[id]) + ",",
                    has_activity ? "&Act_" + ActivityOf(s) + "," : "nullptr,", Namer::StringLiteral(chart.Path(static_cast<StateId>(id))) + "},",
                    "// " + std::to_string(id) + " " + Namer::CommentText(s.label)});
  }
  p.Print("// clang-format off\n");
  p.Block({}, "constexpr kse::rt::State<Blackboard> kStates[] = {\n", [&] { p.Print(AlignColumns(rows)); }, "};\n\n");

  rows = {{"// source", "target", "event", "guard", "action", "origin"}};
  for (int index : plan.transition_order) {
    const size_t i = static_cast<size_t>(index);
    const Transition& t = chart.transitions[i];
    const int ev = plan.transition_event[i];
    const std::string origin = plan.transition_source[i] + " " + chart.state(t.source).label + "TO" + chart.state(t.target).label;
    rows.push_back({"{" + std::to_string(t.source) + ",", std::to_string(t.target) + ",",
                    ev < 0 ? "kNoEvent," : "kEvent_" + plan.events[static_cast<size_t>(ev)] + ",",
                    plan.guards[i].name.empty() ? "nullptr," : "&" + plan.guards[i].name + ",",
                    plan.actions[i].name.empty() ? "nullptr," : "&" + plan.actions[i].name + ",",
                    Namer::StringLiteral(origin) + "},"});
  }
  if (chart.transitions.empty()) {
    p.Print("constexpr kse::rt::Transition<Blackboard>* kTransitions = nullptr;\n");
  } else {
    p.Block({}, "constexpr kse::rt::Transition<Blackboard> kTransitions[] = {\n", [&] { p.Print(AlignColumns(rows)); },
            "};\n");
  }
  p.Print("// clang-format on\n\n");
  Printer::Vars cv = {{"name", Namer::StringLiteral(plan.model)}};
  cv["tcount"] = chart.transitions.empty() ? "0" : "static_cast<int>(std::size(kTransitions))";
  cv["events"] = plan.events.empty() ? "nullptr, 0" : "kEventNames, static_cast<int>(std::size(kEventNames))";
  cv["timers"] = plan.timers.empty() ? "nullptr, 0" : "kTimerNames, static_cast<int>(std::size(kTimerNames))";
  p.Print(cv, "constexpr kse::rt::Chart<Blackboard> kChart = {\n"
              "    $name$, kStates, static_cast<int>(std::size(kStates)), kTransitions, $tcount$,\n"
              "    $events$, $timers$};\n\n");
}

}  // namespace kse::cpp
