// MermaidEmitter: a stateDiagram-v2 with one composite block per OR/AND state, edges written in
// the block of the composite that holds both ends, so START and END can be Mermaid's `[*]`.
#include "emit/mermaid/mermaid_emitter.h"

#include <cctype>
#include <string>
#include <vector>

namespace kse {
namespace {

bool IsComposite(const State& s) { return s.kind == StateKind::kOr || s.kind == StateKind::kAnd; }
bool IsStartOrEnd(const State& s) { return s.kind == StateKind::kStart || s.kind == StateKind::kEnd; }

std::string Id(StateId id) { return "s" + std::to_string(id); }

/// The nearest composite holding both ends of a transition (their parent for the usual sibling edge).
StateId Scope(const Statechart& chart, const Transition& t) {
  std::vector<StateId> ancestors;
  for (StateId p = chart.state(t.source).parent; p != kNoState; p = chart.state(p).parent) ancestors.push_back(p);
  for (StateId p = chart.state(t.target).parent; p != kNoState; p = chart.state(p).parent) {
    for (StateId a : ancestors) {
      if (a == p) return p;
    }
  }
  return 0;
}

class Writer {
 public:
  explicit Writer(const Statechart& chart) : chart_(chart), scope_(chart.transitions.size()) {
    named_pseudo_.assign(chart.states.size(), false);
    for (size_t i = 0; i < chart.transitions.size(); ++i) {
      const Transition& t = chart.transitions[i];
      scope_[i] = Scope(chart, t);
      // `[*]` means the START or END of the block it is written in; elsewhere the state needs a name.
      for (StateId end : {t.source, t.target}) {
        if (chart.state(end).parent != scope_[i]) named_pseudo_[static_cast<size_t>(end)] = true;
      }
    }
  }

  std::string Run() {
    text_ = "stateDiagram-v2\n";
    if (!chart_.states.empty()) EmitState(0, 1);
    return text_;
  }

 private:
  void EmitState(StateId id, int depth) {
    const State& s = chart_.state(id);
    const std::string indent(static_cast<size_t>(depth) * 2, ' ');
    if (!IsComposite(s)) {
      if (s.kind == StateKind::kCondition) {
        text_ += indent + "state " + Id(id) + " <<choice>>\n";
      } else if (!IsStartOrEnd(s) || named_pseudo_[static_cast<size_t>(id)]) {
        text_ += indent + "state \"" + MermaidEscape(s.name) + "\" as " + Id(id) + "\n";
      }
      return;
    }
    // No blank before `{`: Mermaid's lexer takes everything after `as` up to the brace as the id.
    text_ += indent + "state \"" + MermaidEscape(s.name) + "\" as " + Id(id) + "{\n";
    for (size_t i = 0; i < s.children.size(); ++i) {
      // The regions of an AND state are Mermaid's concurrent parts.
      if (s.kind == StateKind::kAnd && i > 0) text_ += indent + "  --\n";
      EmitState(s.children[i], depth + 1);
    }
    for (size_t i = 0; i < chart_.transitions.size(); ++i) {
      if (scope_[i] == id) Edge(chart_.transitions[i], indent + "  ");
    }
    text_ += indent + "}\n";
  }

  std::string End(StateId id) const {
    if (IsStartOrEnd(chart_.state(id)) && !named_pseudo_[static_cast<size_t>(id)]) return "[*]";
    return Id(id);
  }

  void Edge(const Transition& t, const std::string& indent) {
    text_ += indent + End(t.source) + " --> " + End(t.target);
    if (!t.expr_text.empty()) text_ += " : " + MermaidEscape(t.expr_text);
    text_ += "\n";
  }

  const Statechart& chart_;
  std::vector<StateId> scope_;      // per transition: the block it is written in
  std::vector<bool> named_pseudo_;  // per state: a START/END that cannot be `[*]`
  std::string text_;
};

class MermaidEmitter : public Emitter {
 public:
  bool Generate(const Statechart& chart, const Profile&, OutputContext& out, DiagnosticSink&) const override {
    return out.Write(chart.name + ".mmd", MermaidDiagram(chart));
  }
};

}  // namespace

std::string MermaidEscape(const std::string& text) {
  std::string out;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    const bool amp_entity =
        c == '&' && i + 1 < text.size() && (std::isalnum(static_cast<unsigned char>(text[i + 1])) || text[i + 1] == '#');
    switch (c) {
      case '"': case '#': case ';': case ':': case '<': case '>': case '{': case '}': case '`':
        out += "#" + std::to_string(static_cast<int>(c)) + ";";
        break;
      case '\n': case '\r': case '\t': out += ' '; break;
      default:
        if (amp_entity) {
          out += "#38;";
        } else {
          out += c;
        }
    }
  }
  return out;
}

std::string MermaidDiagram(const Statechart& chart) { return Writer(chart).Run(); }

std::unique_ptr<Emitter> NewMermaidEmitter() { return std::make_unique<MermaidEmitter>(); }

}  // namespace kse
