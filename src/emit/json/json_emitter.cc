// JsonEmitter: one state or transition per line so diffs stay readable; strings escaped by nlohmann's json.
#include "emit/json/json_emitter.h"

#include <nlohmann/json.hpp>

#include <string>

namespace kse {
namespace {

/// A JSON string literal (escaping by nlohmann's json). Model text is valid UTF-8 (the readers
/// check it); `replace` keeps a stray byte from throwing.
std::string Quote(const std::string& s) {
  return nlohmann::json(s).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

/// The annotation of a transition, normalised: `"event"`, `"guard"` (null when absent), `"actions"`.
std::string Expression(const Transition& t) {
  std::string event = "null";
  std::string guard = "null";
  std::string actions = "[";
  if (t.expr) {
    if (t.expr->event) event = Quote(FormatTrigger(*t.expr->event));
    if (t.expr->guard) guard = Quote(FormatExpr(*t.expr->guard));
    for (size_t i = 0; i < t.expr->actions.size(); ++i) {
      actions += (i == 0 ? "" : ", ") + Quote(FormatAction(t.expr->actions[i]));
    }
  }
  return ", \"event\": " + event + ", \"guard\": " + guard + ", \"actions\": " + actions + "]";
}

class JsonEmitter : public Emitter {
 public:
  bool Generate(const Statechart& chart, const Profile&, OutputContext& out, DiagnosticSink&) const override {
    std::vector<std::string> paths;
    paths.reserve(chart.states.size());
    for (size_t i = 0; i < chart.states.size(); ++i) paths.push_back(chart.Path(static_cast<StateId>(i)));
    std::string text = "{\n  \"name\": " + Quote(chart.name) + ",\n  \"states\": [";
    for (size_t i = 0; i < chart.states.size(); ++i) {
      const State& s = chart.states[i];
      text += i == 0 ? "\n" : ",\n";
      text += "    {\"path\": " + Quote(paths[i]) + ", \"name\": " + Quote(s.name) + ", \"label\": " + Quote(s.label) +
              ", \"kind\": " + Quote(StateKindName(s.kind)) +
              ", \"parent\": " + (s.parent == kNoState ? "null" : Quote(paths[static_cast<size_t>(s.parent)])) + "}";
    }
    text += chart.states.empty() ? "],\n" : "\n  ],\n";
    text += "  \"transitions\": [";
    for (size_t i = 0; i < chart.transitions.size(); ++i) {
      const Transition& t = chart.transitions[i];
      text += i == 0 ? "\n" : ",\n";
      text += "    {\"source\": " + Quote(paths[static_cast<size_t>(t.source)]) +
              ", \"target\": " + Quote(paths[static_cast<size_t>(t.target)]) +
              ", \"source_label\": " + Quote(chart.state(t.source).label) +
              ", \"target_label\": " + Quote(chart.state(t.target).label) + Expression(t) + "}";
    }
    text += chart.transitions.empty() ? "],\n" : "\n  ],\n";
    text += "  \"variables\": [";
    for (size_t i = 0; i < chart.variables.size(); ++i) {
      const Variable& v = chart.variables[i];
      text += i == 0 ? "\n" : ",\n";
      text += "    {\"name\": " + Quote(v.name) + ", \"type\": " + Quote(v.type) +
              ", \"init\": " + (v.init ? Quote(*v.init) : "null") + ", \"doc\": " + Quote(v.doc) + "}";
    }
    text += chart.variables.empty() ? "]\n}\n" : "\n  ]\n}\n";
    return out.Write(chart.name + ".json", std::move(text));
  }
};

}  // namespace

std::unique_ptr<Emitter> NewJsonEmitter() { return std::make_unique<JsonEmitter>(); }

}  // namespace kse
