// CheckBehavior: stalls, dead branches, spinning loops, constant-false guards and unreachable states.
#include "transform/check_behavior.h"

#include <cmath>
#include <cstdlib>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "transform/bind_annotations.h"

namespace kse {
namespace {

/// A folded constant: a bool or a number (strings are never folded).
struct Const {
  enum class Kind { kNone, kBool, kNumber } kind = Kind::kNone;
  bool b = false;
  double n = 0;
};

Const Bool(bool b) { return Const{Const::Kind::kBool, b, 0}; }
Const Number(double n) { return Const{Const::Kind::kNumber, false, n}; }

Const Fold(const Expr& e) {
  switch (e.kind) {
    case Expr::Kind::kBool: return Bool(e.text == "true");
    case Expr::Kind::kInt:
    case Expr::Kind::kDouble: return Number(std::strtod(e.text.c_str(), nullptr));
    case Expr::Kind::kUnary: {
      const Const v = Fold(e.operands[0]);
      if (e.op == "!" && v.kind == Const::Kind::kBool) return Bool(!v.b);
      if (e.op == "-" && v.kind == Const::Kind::kNumber) return Number(-v.n);
      return Const{};
    }
    case Expr::Kind::kBinary: break;
    default: return Const{};
  }
  const Const l = Fold(e.operands[0]);
  const Const r = Fold(e.operands[1]);
  const std::string& op = e.op;
  const bool bools = l.kind == Const::Kind::kBool && r.kind == Const::Kind::kBool;
  const bool numbers = l.kind == Const::Kind::kNumber && r.kind == Const::Kind::kNumber;
  if (op == "&&" || op == "&") {
    if ((l.kind == Const::Kind::kBool && !l.b) || (r.kind == Const::Kind::kBool && !r.b)) return Bool(false);
    return bools ? Bool(true) : Const{};
  }
  if (op == "||" || op == "|") {
    if ((l.kind == Const::Kind::kBool && l.b) || (r.kind == Const::Kind::kBool && r.b)) return Bool(true);
    return bools ? Bool(false) : Const{};
  }
  if (bools && op == "==") return Bool(l.b == r.b);
  if (bools && op == "!=") return Bool(l.b != r.b);
  if (!numbers) return Const{};
  if (op == "==") return Bool(l.n == r.n);
  if (op == "!=") return Bool(l.n != r.n);
  if (op == "<") return Bool(l.n < r.n);
  if (op == "<=") return Bool(l.n <= r.n);
  if (op == ">") return Bool(l.n > r.n);
  if (op == ">=") return Bool(l.n >= r.n);
  if (op == "+") return Number(l.n + r.n);
  if (op == "-") return Number(l.n - r.n);
  if (op == "*") return Number(l.n * r.n);
  if (op == "/" && r.n != 0) return Number(l.n / r.n);
  if (op == "%" && r.n != 0) return Number(std::fmod(l.n, r.n));
  return Const{};
}

/// Propositional view of guards: maximal non-boolean parts become atoms, and comparisons that are
/// each other's negation (`a < b` / `a >= b`, `x == true` / `!x`) share one atom.
class Propositions {
 public:
  /// Registers the atoms of `e`; false when there are too many to enumerate.
  void Collect(const Expr& e) {
    if (IsConnective(e)) {
      for (const Expr& o : e.operands) Collect(o);
      return;
    }
    if (Fold(e).kind == Const::Kind::kBool) return;
    const auto [key, negated] = Atom(e);
    (void)negated;
    if (index_.count(key) == 0) index_.emplace(key, static_cast<int>(index_.size()));
  }
  int atoms() const { return static_cast<int>(index_.size()); }

  bool Eval(const Expr& e, unsigned assignment) const {
    if (e.kind == Expr::Kind::kUnary && e.op == "!") return !Eval(e.operands[0], assignment);
    if (IsConnective(e)) {
      const bool l = Eval(e.operands[0], assignment);
      const bool r = Eval(e.operands[1], assignment);
      return e.op == "&&" || e.op == "&" ? l && r : l || r;
    }
    const Const c = Fold(e);
    if (c.kind == Const::Kind::kBool) return c.b;
    const auto [key, negated] = Atom(e);
    return Bit(key, assignment) != negated;
  }

 private:
  static bool IsConnective(const Expr& e) {
    if (e.kind == Expr::Kind::kUnary) return e.op == "!";
    return e.kind == Expr::Kind::kBinary && (e.op == "&&" || e.op == "||" || e.op == "&" || e.op == "|");
  }

  static std::pair<std::string, bool> Atom(const Expr& e) {
    if (e.kind != Expr::Kind::kBinary) return {FormatExpr(e), false};
    const std::string l = FormatExpr(e.operands[0]);
    const std::string r = FormatExpr(e.operands[1]);
    const std::string& op = e.op;
    if (op == "==" || op == "!=") {
      const bool ne = op == "!=";
      for (int side = 0; side < 2; ++side) {
        const Expr& literal = e.operands[side];
        if (literal.kind == Expr::Kind::kBool) {
          const Expr& other = e.operands[1 - side];
          const auto [key, negated] = Atom(other);
          return {key, (negated != (literal.text == "false")) != ne};
        }
      }
      return {l < r ? l + " == " + r : r + " == " + l, ne};
    }
    if (op == "<") return {l + " < " + r, false};
    if (op == ">=") return {l + " < " + r, true};
    if (op == ">") return {r + " < " + l, false};
    if (op == "<=") return {r + " < " + l, true};
    return {FormatExpr(e), false};
  }

  bool Bit(const std::string& key, unsigned assignment) const {
    auto it = index_.find(key);
    return it != index_.end() && ((assignment >> it->second) & 1u) != 0;
  }

  std::map<std::string, int> index_;
};

constexpr int kMaxAtoms = 12;

bool Unguarded(const Transition& t) { return !t.expr || (!t.expr->event && !t.expr->guard); }

class BehaviorChecker {
 public:
  BehaviorChecker(const Statechart& chart, DiagnosticSink& sink)
      : chart_(chart), sink_(sink), namer_(chart), keys_(chart.transitions.size()) {}

  void Run() {
    std::vector<std::vector<size_t>> outgoing(chart_.states.size());
    for (size_t i = 0; i < chart_.transitions.size(); ++i) {
      outgoing[static_cast<size_t>(chart_.transitions[i].source)].push_back(i);
    }
    for (size_t i = 0; i < chart_.transitions.size(); ++i) ConstantFalse(i);
    for (size_t s = 0; s < chart_.states.size(); ++s) {
      if (outgoing[s].empty()) continue;
      DeadBranches(static_cast<StateId>(s), outgoing[s]);
      if (chart_.states[s].kind == StateKind::kCondition) Stall(static_cast<StateId>(s), outgoing[s]);
    }
    for (size_t i = 0; i < chart_.transitions.size(); ++i) Spin(i);
    Unreachable();
  }

 private:
  SourceRange Where(const Transition& t) const { return t.expr_origin.known() ? t.expr_origin : t.origin; }
  // Keys are computed only for the transitions a warning names: 10 000 parallel copies hold many
  // transitions that share their names, and each key costs a few searches among them.
  std::string Key(size_t i) {
    if (!keys_[i]) keys_[i] = namer_.Key(i);
    return "'" + *keys_[i] + "'";
  }

  void ConstantFalse(size_t i) {
    const Transition& t = chart_.transitions[i];
    if (t.expr && t.expr->guard && ConstantTruth(*t.expr->guard) == 0) {
      sink_.Warning(t.expr->guard->range, "condition is always false: transition " + Key(i) + " can never fire");
    }
  }

  void DeadBranches(StateId s, const std::vector<size_t>& out) {
    size_t first = out.size();
    for (size_t k = 0; k < out.size(); ++k) {
      if (!Unguarded(chart_.transitions[out[k]])) continue;
      if (first == out.size()) {
        first = k;
        continue;
      }
      sink_.Warning(Where(chart_.transitions[out[k]]),
                    "two unguarded transitions leave '" + chart_.Path(s) + "': only " + Key(out[first]) +
                        " can fire, never " + Key(out[k]) + "; give one of them a condition or an event");
    }
  }

  void Stall(StateId s, const std::vector<size_t>& out) {
    Propositions p;
    for (size_t i : out) {
      const Transition& t = chart_.transitions[i];
      if (Unguarded(t)) return;
      // A branch with an event makes the choice a wait for it (`Hear = Claims | Frees | Over`
      // listening for messages), as an event transition out of a basic state is: not a mistake.
      if (t.expr->event) return;
      if (t.expr->guard) p.Collect(*t.expr->guard);
    }
    if (p.atoms() > kMaxAtoms) return;
    for (unsigned a = 0; a < (1u << p.atoms()); ++a) {
      bool any = false;
      for (size_t i : out) {
        const TransExpr& e = *chart_.transitions[i].expr;
        any = any || !e.guard || p.Eval(*e.guard, a);
      }
      if (!any) {
        sink_.Warning(Where(chart_.transitions[out.back()]),
                      "every branch out of '" + chart_.Path(s) +
                          "' is guarded and they may all be false, so the choice can stall; leave the last branch "
                          "unguarded as the else");
        return;
      }
    }
  }

  void Spin(size_t i) {
    const Transition& t = chart_.transitions[i];
    if (t.source != t.target || !Unguarded(t)) return;
    sink_.Warning(Where(t), "self-loop " + Key(i) +
                                " has no event and no condition, so it repeats without end (spins); guard it, "
                                "e.g. with a TimeoutCheck");
  }

  void Unreachable() {
    std::vector<bool> reached(chart_.states.size(), false);
    reached[0] = true;
    for (bool changed = true; changed;) {
      changed = false;
      auto reach = [&](StateId s) {
        for (; s != kNoState && !reached[static_cast<size_t>(s)]; s = chart_.state(s).parent) {
          reached[static_cast<size_t>(s)] = true;
          changed = true;
        }
      };
      for (size_t s = 0; s < chart_.states.size(); ++s) {
        if (!reached[s]) continue;
        for (StateId c : chart_.states[s].children) {
          const StateKind parent = chart_.states[s].kind;
          if (parent == StateKind::kAnd || (parent == StateKind::kOr && chart_.state(c).kind == StateKind::kStart)) {
            reach(c);
          }
        }
      }
      for (const Transition& t : chart_.transitions) {
        const bool dead = t.expr && t.expr->guard && ConstantTruth(*t.expr->guard) == 0;
        if (!dead && reached[static_cast<size_t>(t.source)]) reach(t.target);
      }
    }
    for (size_t s = 0; s < chart_.states.size(); ++s) {
      const StateId parent = chart_.states[s].parent;
      if (!reached[s] && (parent == kNoState || reached[static_cast<size_t>(parent)])) {
        sink_.Warning(chart_.states[s].origin,
                      "state '" + chart_.Path(static_cast<StateId>(s)) + "' is unreachable: no transition can enter it");
      }
    }
  }

  const Statechart& chart_;
  DiagnosticSink& sink_;
  TransitionKeyIndex namer_;
  std::vector<std::optional<std::string>> keys_;
};

}  // namespace

int ConstantTruth(const Expr& condition) {
  const Const c = Fold(condition);
  if (c.kind != Const::Kind::kBool) return -1;
  return c.b ? 1 : 0;
}

void CheckBehavior(const Statechart& chart, DiagnosticSink& sink) {
  if (chart.states.empty()) return;
  BehaviorChecker(chart, sink).Run();
}

}  // namespace kse
