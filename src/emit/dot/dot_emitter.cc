// DotEmitter: clusters for OR/AND states with an invisible anchor node that edges attach to.
#include "emit/dot/dot_emitter.h"

#include <string>

namespace kse {
namespace {

std::string Quote(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out + "\"";
}

bool IsComposite(const State& s) { return s.kind == StateKind::kOr || s.kind == StateKind::kAnd; }

std::string Id(StateId id) { return "s" + std::to_string(id); }

class DotEmitter : public Emitter {
 public:
  bool Generate(const Statechart& chart, const Profile&, OutputContext& out, DiagnosticSink&) const override {
    std::string text = "digraph " + Quote(chart.name) + " {\n  compound=true;\n  graph [fontname=\"Helvetica\"];\n" +
                       "  node [fontname=\"Helvetica\"];\n  edge [fontname=\"Helvetica\"];\n";
    if (!chart.states.empty()) EmitState(chart, 0, 1, text);
    for (const Transition& t : chart.transitions) {
      text += "  " + Id(t.source) + " -> " + Id(t.target);
      std::string attributes;
      const bool self = t.source == t.target;
      if (IsComposite(chart.state(t.source)) && !self)
        attributes += "ltail=\"cluster_" + std::to_string(t.source) + "\"";
      if (IsComposite(chart.state(t.target)) && !self) {
        if (!attributes.empty()) attributes += ", ";
        attributes += "lhead=\"cluster_" + std::to_string(t.target) + "\"";
      }
      if (!t.expr_text.empty()) {
        if (!attributes.empty()) attributes += ", ";
        attributes += "label=" + Quote(t.expr_text);
      }
      if (!attributes.empty()) text += " [" + attributes + "]";
      text += ";\n";
    }
    text += "}\n";
    return out.Write(chart.name + ".dot", std::move(text));
  }

 private:
  static void EmitState(const Statechart& chart, StateId id, int depth, std::string& text) {
    const State& s = chart.state(id);
    const std::string indent(static_cast<size_t>(depth) * 2, ' ');
    const std::string tooltip = "tooltip=" + Quote(s.label + " " + chart.Path(id));
    if (IsComposite(s)) {
      text += indent + "subgraph \"cluster_" + std::to_string(id) + "\" {\n";
      text += indent + "  label=" + Quote(s.name) + "; " + tooltip + ";";
      // AND states bold, the OR regions of an AND dashed, other composites rounded.
      const bool region = s.parent != kNoState && chart.state(s.parent).kind == StateKind::kAnd;
      text += s.kind == StateKind::kAnd ? " style=\"rounded,bold\";\n"
              : region                   ? " style=dashed;\n"
                                         : " style=rounded;\n";
      text += indent + "  " + Id(id) + " [shape=point, style=invis];\n";
      for (StateId c : s.children) EmitState(chart, c, depth + 1, text);
      text += indent + "}\n";
      return;
    }
    text += indent + Id(id) + " [";
    switch (s.kind) {
      case StateKind::kStart: text += "shape=circle, style=filled, fillcolor=black, label=\"\", width=0.2"; break;
      case StateKind::kEnd: text += "shape=doublecircle, label=\"\", width=0.15"; break;
      case StateKind::kCondition: text += "shape=diamond, label=\"\", width=0.3, height=0.3"; break;
      default: text += "shape=box, style=rounded, label=" + Quote(s.name); break;
    }
    text += ", " + tooltip + "];\n";
  }
};

}  // namespace

std::unique_ptr<Emitter> NewDotEmitter() { return std::make_unique<DotEmitter>(); }

}  // namespace kse
