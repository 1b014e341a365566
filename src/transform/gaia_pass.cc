// RunGaiaPass: one template per operator, applied recursively in the original's creation order.
#include "transform/gaia_pass.h"

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace kse {
namespace {

using Kind = LiveExpr::Kind;

class GaiaBuilder {
 public:
  GaiaBuilder(const LivenessAst& ast, DiagnosticSink& sink, const GaiaLimits& limits)
      : ast_(ast), sink_(sink), limits_(limits) {
    for (const Formula& f : ast.formulas) formulas_.emplace(f.name, &f);  // first definition wins
  }

  std::optional<Statechart> Run() {
    if (ast_.formulas.empty() || !ast_.formulas[0].has_rhs) {
      sink_.Error(SourceRange{ast_.file, {}, {}}, "no root formula to build a statechart from");
      return std::nullopt;
    }
    const Formula& root = ast_.formulas[0];
    chart_.name = root.name;
    chart_.live_file = ast_.file;
    chart_.AddState(StateKind::kOr, root.name, "0", kNoState, root.name_range);
    depth_.push_back(0);
    Apply(0, root.rhs);
    if (failed_) return std::nullopt;
    return std::move(chart_);
  }

 private:
  /// Expands `e` into the existing node `f` (the template's F).
  void Apply(StateId f, const LiveExpr& e) {
    if (failed_) return;
    switch (e.kind) {
      case Kind::kGroup: Apply(f, e.operands[0]); return;
      case Kind::kName: Sequence(f, {&e}, e.range); return;  // `a = b`: a sequence of one term
      case Kind::kSequence: Sequence(f, Terms(e), e.range); return;
      case Kind::kChoice: Choice(f, e); return;
      case Kind::kParallel: Parallel(f, e); return;
      case Kind::kOption: OptionOrStar(f, e, false); return;
      case Kind::kZeroOrMore: OptionOrStar(f, e, true); return;
      case Kind::kOneOrMore: PlusOrForever(f, e, true); return;
      case Kind::kForever: PlusOrForever(f, e, false); return;
      case Kind::kParallelCopies:
        if (f == 0) {
          // The root must stay an OR: wrap the AND as its only term; forever regions never end.
          const StateId start = Add(f, StateKind::kStart, "start", e.range);
          const StateId copies = MakeTerm(f, e);
          Link(start, copies, e.range);
          Expand(copies, e);
        } else {
          Copies(f, e);
        }
        return;
    }
  }

  static std::vector<const LiveExpr*> Terms(const LiveExpr& e) {
    std::vector<const LiveExpr*> terms;
    for (const LiveExpr& t : e.operands) terms.push_back(&t);
    return terms;
  }

  /// The node a term gets inside its parent; its own template comes later (Expand).
  StateId MakeTerm(StateId parent, const LiveExpr& e) {
    const LiveExpr& t = StripRedundantGroups(e);
    if (t.kind == Kind::kName) {
      return Add(parent, formulas_.count(t.name) ? StateKind::kOr : StateKind::kBasic, t.name, t.range);
    }
    return Add(parent, t.kind == Kind::kParallelCopies ? StateKind::kAnd : StateKind::kOr, LiveExprText(t), t.range);
  }

  /// Fills a term node: a capability gets its formula, anything else its own template, in place.
  void Expand(StateId node, const LiveExpr& e) {
    if (failed_) return;
    const LiveExpr& t = StripRedundantGroups(e);
    if (t.kind == Kind::kName) {
      auto it = formulas_.find(t.name);
      if (it != formulas_.end() && it->second->has_rhs) Apply(node, it->second->rhs);
      return;
    }
    Apply(node, t);
  }

  void Sequence(StateId f, const std::vector<const LiveExpr*>& terms, const SourceRange& origin) {
    StateId previous = Add(f, StateKind::kStart, "start", origin);
    std::vector<StateId> nodes;
    for (const LiveExpr* t : terms) {
      const StateId node = MakeTerm(f, *t);
      Link(previous, node, origin);
      nodes.push_back(node);
      previous = node;
    }
    Link(previous, Add(f, StateKind::kEnd, "end", origin), origin);
    for (size_t i = 0; i < terms.size(); ++i) Expand(nodes[i], *terms[i]);
  }

  void Choice(StateId f, const LiveExpr& e) {
    const StateId start = Add(f, StateKind::kStart, "start", e.range);
    const StateId choice = Add(f, StateKind::kCondition, "choice", e.range);
    Link(start, choice, e.range);
    std::vector<StateId> nodes;
    for (const LiveExpr& t : e.operands) {
      nodes.push_back(MakeTerm(f, t));
      Link(choice, nodes.back(), e.range);
    }
    const StateId end = Add(f, StateKind::kEnd, "end", e.range);
    for (auto it = nodes.rbegin(); it != nodes.rend(); ++it) Link(*it, end, e.range);  // last term first
    for (size_t i = 0; i < nodes.size(); ++i) Expand(nodes[i], e.operands[i]);
  }

  void Parallel(StateId f, const LiveExpr& e) {
    const StateId start = Add(f, StateKind::kStart, "start", e.range);
    const StateId all = Add(f, StateKind::kAnd, LiveExprText(e), e.range);
    Link(start, all, e.range);
    Link(all, Add(f, StateKind::kEnd, "end", e.range), e.range);
    std::vector<StateId> nodes;
    for (size_t k = 0; k < e.operands.size(); ++k) {
      const LiveExpr& t = e.operands[k];
      const StateId region = Add(all, StateKind::kOr, "region" + std::to_string(k + 1), t.range);
      const StateId region_start = Add(region, StateKind::kStart, "start", t.range);
      nodes.push_back(MakeTerm(region, t));
      const StateId region_end = Add(region, StateKind::kEnd, "end", t.range);
      Link(region_start, nodes.back(), t.range);
      Link(nodes.back(), region_end, t.range);
    }
    for (size_t k = 0; k < nodes.size(); ++k) Expand(nodes[k], e.operands[k]);
  }

  /// `[x]` and `x*`: START, CONDITION, x, END; `*` adds the loop x -> x.
  void OptionOrStar(StateId f, const LiveExpr& e, bool loop) {
    const StateId start = Add(f, StateKind::kStart, "start", e.range);
    const StateId choice = Add(f, StateKind::kCondition, "choice", e.range);
    const StateId x = MakeTerm(f, e.operands[0]);
    Expand(x, e.operands[0]);
    const StateId end = Add(f, StateKind::kEnd, "end", e.range);
    Link(start, choice, e.range);
    Link(choice, x, e.range);
    if (loop) Link(x, x, e.range);
    Link(choice, end, e.range);
    Link(x, end, e.range);
  }

  /// `x+`: START, x, END with the loop x -> x; `x~`: the same without END.
  void PlusOrForever(StateId f, const LiveExpr& e, bool has_end) {
    const StateId start = Add(f, StateKind::kStart, "start", e.range);
    const StateId x = MakeTerm(f, e.operands[0]);
    Expand(x, e.operands[0]);
    const StateId end = has_end ? Add(f, StateKind::kEnd, "end", e.range) : kNoState;
    Link(start, x, e.range);
    Link(x, x, e.range);
    if (has_end) Link(x, end, e.range);
  }

  /// `|x~|n`: F becomes an AND of n OR regions, each holding `x~` in place (the original dropped the `~`).
  void Copies(StateId f, const LiveExpr& e) {
    chart_.state(f).kind = StateKind::kAnd;
    for (int k = 1; k <= e.copies && !failed_; ++k) {
      const StateId region = Add(f, StateKind::kOr, "region" + std::to_string(k), e.range);
      Apply(region, e.operands[0]);
    }
  }

  StateId Add(StateId parent, StateKind kind, const std::string& base, const SourceRange& origin) {
    if (failed_) return parent;
    const int depth = depth_[static_cast<size_t>(parent)] + 1;
    if (depth > limits_.max_depth || static_cast<int>(chart_.states.size()) >= limits_.max_states) {
      sink_.Error(origin, depth > limits_.max_depth
                              ? "statechart nests deeper than " + std::to_string(limits_.max_depth) +
                                    " levels here (capabilities expand inside each other)"
                              : "statechart grows beyond " + std::to_string(limits_.max_states) +
                                    " states here (a capability expands once per use)");
      failed_ = true;
      return parent;
    }
    // A name taken among the siblings gets "#2", "#3", ...; '#' never occurs in formula text.
    // Pseudo-states (one of each kind per parent) always keep their role name, so an activity
    // called `start`, `end` or `choice` is the one that moves aside: `end#2`.
    std::string name = base;
    const bool pseudo = kind == StateKind::kStart || kind == StateKind::kEnd || kind == StateKind::kCondition;
    if (!pseudo) {
      int& uses = name_uses_[{parent, base}];
      if (uses == 0 && (base == "start" || base == "end" || base == "choice")) uses = 1;
      if (++uses > 1) name = base + "#" + std::to_string(uses);
    }
    const State& p = chart_.state(parent);
    std::string label = p.label + "." + std::to_string(p.children.size() + 1);
    depth_.push_back(depth);
    return chart_.AddState(kind, std::move(name), std::move(label), parent, origin);
  }

  void Link(StateId source, StateId target, const SourceRange& origin) {
    if (failed_) return;
    Transition t;
    t.source = source;
    t.target = target;
    t.index = pair_uses_[{source, target}]++;
    t.origin = origin;
    chart_.transitions.push_back(std::move(t));
  }

  const LivenessAst& ast_;
  DiagnosticSink& sink_;
  const GaiaLimits limits_;
  std::map<std::string, const Formula*> formulas_;
  Statechart chart_;
  std::vector<int> depth_;  // per state
  std::map<std::pair<StateId, std::string>, int> name_uses_;
  std::map<std::pair<StateId, StateId>, int> pair_uses_;
  bool failed_ = false;
};

}  // namespace

std::optional<Statechart> RunGaiaPass(const LivenessAst& ast, DiagnosticSink& sink, const GaiaLimits& limits) {
  return GaiaBuilder(ast, sink, limits).Run();
}

}  // namespace kse
