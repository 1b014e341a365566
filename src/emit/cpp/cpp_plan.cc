// The C++ emitter's plan: validated names, event/timer tables, activities, guards and actions as C++.
#include <algorithm>
#include <map>
#include <optional>
#include <set>
#include <utility>

#include "emit/cpp/cpp_model.h"
#include "model/cpp_names.h"
#include "model/statechart_verifier.h"
#include "model/trans_expr.h"

namespace kse::cpp {
namespace {

/// The k-names the behavior source and the runtime's engine classes already use: no state's
/// enumerator may hide one of them inside CompiledMachine's functions.
const std::vector<std::string> kGeneratedConstants = {
    "kNone",       "kNoEvent",       "kNoPassEvent",   "kChart",      "kStates",   "kTransitions",
    "kEventNames", "kTimerNames",    "kQueueCapacity", "kOutboxCapacity", "kCapacity", "kMaxMembers",
    "kMaxDepth",   "kNoState",       "kAnyRole",       "kNoRole"};

/// Translates parsed expressions into C++ over `bb` (the blackboard) and `k` (the engine).
class ExprWriter {
 public:
  /// `function`: the guard or action being written; its parts are named after it.
  ExprWriter(const Statechart& chart, const Profile& profile, const Plan& plan, DiagnosticSink& sink,
             std::string function = "")
      : chart_(chart), profile_(profile), plan_(plan), sink_(sink), function_(std::move(function)) {}

  bool ok() const { return ok_; }
  bool uses_bb = false;
  bool uses_k = false;
  /// Functions holding subexpressions nested too deeply for one C++ expression, callees first.
  std::vector<FunctionPlan> parts;

  std::string Expr(const kse::Expr& e) {
    const bool compound = e.kind == kse::Expr::Kind::kUnary || e.kind == kse::Expr::Kind::kBinary ||
                          e.kind == kse::Expr::Kind::kCall;
    if (compound && depth_ >= kMaxBrackets) return Part(e);
    switch (e.kind) {
      case kse::Expr::Kind::kBool: return e.text == "true" ? "true" : "false";
      case kse::Expr::Kind::kInt: return Number(e, false);
      case kse::Expr::Kind::kDouble: return Number(e, true);
      case kse::Expr::Kind::kString: return Namer::StringLiteral(e.text);
      case kse::Expr::Kind::kName: return Name(e);
      case kse::Expr::Kind::kUnary: return Unary(e);
      case kse::Expr::Kind::kBinary: return Binary(e);
      case kse::Expr::Kind::kCall: return Call(e);
    }
    return Fail(e, "unknown expression");
  }

  std::string Statement(const kse::Action& a) {
    switch (a.kind) {
      case kse::Action::Kind::kAssign:
        if (a.op != "=" && a.op != "+=" && a.op != "-=") return Fail(a.target, "bad assignment operator");
        if (a.target.kind != kse::Expr::Kind::kName) return Fail(a.target, "an assignment needs a variable on the left");
        return Name(a.target) + " " + a.op + " " + Expr(a.value) + ";";
      case kse::Action::Kind::kCall: return "static_cast<void>(" + Inside(a.value, 1) + ");";
      case kse::Action::Kind::kTimeout:
        uses_k = true;
        return "k.TimeoutAction(" + Timer(a.timer, a.range) + ", " + std::to_string(a.milliseconds) + ");";
      case kse::Action::Kind::kRaise: {
        uses_k = true;
        const auto it = std::find(plan_.events.begin(), plan_.events.end(), a.event);
        if (it == plan_.events.end()) return Fail(a.range, "unknown event '" + a.event + "'");
        return "k.Raise(kEvent_" + a.event + ");";
      }
      case kse::Action::Kind::kSend: {
        uses_k = true;
        const auto it = std::find(plan_.events.begin(), plan_.events.end(), a.event);
        if (it == plan_.events.end()) return Fail(a.range, "unknown event '" + a.event + "'");
        if (a.arguments.size() != 2) return Fail(a.range, "send takes a receiver and a content");
        const std::string receiver = a.arguments[0] == "_" ? "kse::rt::kAnyRole" : Role(a.arguments[0], a.range);
        return "k.Send(" + receiver + ", kEvent_" + a.event + ", kse::rt::Payload::Text(" +
               Namer::StringLiteral(MessageArgText(a.arguments[1])) + "));";
      }
    }
    return Fail(a.range, "unknown action");
  }

 private:
  std::string Fail(const kse::Expr& e, const std::string& message) { return Fail(e.range, message); }
  std::string Fail(const SourceRange& at, const std::string& message) {
    if (ok_) sink_.Error(at, message);
    ok_ = false;
    return "false";
  }

  std::string Number(const kse::Expr& e, bool floating) {
    const std::string allowed = floating ? "0123456789.eE+-" : "0123456789";
    if (e.text.empty() || e.text.find_first_not_of(allowed) != std::string::npos) return Fail(e, "bad number '" + e.text + "'");
    if (floating && e.text.find_first_of(".eE") == std::string::npos) return e.text + ".0";
    return e.text;
  }

  bool IsVariable(const std::string& n) const {
    return std::any_of(chart_.variables.begin(), chart_.variables.end(), [&](const Variable& v) { return v.name == n; });
  }

  std::string Name(const kse::Expr& e) {
    if (e.path.empty()) return Fail(e, "empty name");
    std::string head;
    const std::string& first = e.path[0];
    if (IsVariable(first) || profile_.FindInstance(first) != nullptr) {
      uses_bb = true;
      head = "bb." + first;
    } else if (const ProfileConstant* c = profile_.FindConstant(first)) {
      head = c->cpp;
    } else {
      return Fail(e, "unknown name '" + first + "'");
    }
    for (size_t i = 1; i < e.path.size(); ++i) {
      if (!CppIdentifierProblemFree(e.path[i])) return Fail(e, "member '" + e.path[i] + "' is not a C++ identifier");
      head += "." + e.path[i];
    }
    return head;
  }

  static bool CppIdentifierProblemFree(const std::string& n) { return CppIdentifierProblem(n).empty(); }

  // C++ parentheses only where precedence or -Wparentheses needs them, so a long chain prints flat:
  // clang++ refuses more than 256 nested brackets, and `a || b || ... ` may have thousands of terms.
  static constexpr int kUnaryLevel = 11;
  static constexpr int kAtomLevel = 12;

  /// The C++ operator a kse binary operator prints as: the thesis grammar's `&` and `|` are logical.
  static std::string CppOperator(const std::string& op) {
    if (op == "&") return "&&";
    if (op == "|") return "||";
    return op;
  }
  /// C++'s binding strength of the operator at the top of `e` (BinaryPrecedence of its C++ operator).
  static int Level(const kse::Expr& e) {
    if (e.kind == kse::Expr::Kind::kBinary) return BinaryPrecedence(CppOperator(e.op));
    if (e.kind == kse::Expr::Kind::kUnary) return kUnaryLevel;
    return kAtomLevel;
  }
  static bool IsComparison(int level) { return level == 6 || level == 7; }

  /// Whether operand `child` of a binary `parent` needs parentheses: lower precedence; equal
  /// precedence on the right unless the operator is associative in C++ too (`&&`, `||`; not `+`
  /// and `*`, which overflow or round by grouping); and what g++/clang++ -Wparentheses ask for
  /// (`&&` inside `||`, a comparison or a `!` inside a comparison).
  static bool NeedsParentheses(const kse::Expr& parent, const kse::Expr& child, bool right) {
    const int p = Level(parent);
    const int c = Level(child);
    const std::string op = CppOperator(parent.op);
    if (c < p) return true;
    if (c == p) return right ? !(op == "&&" || op == "||") || CppOperator(child.op) != op : IsComparison(p);
    if (p == 1 && c == 2) return true;
    if (IsComparison(p) && (IsComparison(c) || (child.kind == kse::Expr::Kind::kUnary && child.op == "!"))) return true;
    return false;
  }

  std::string Operand(const kse::Expr& parent, const kse::Expr& child, bool right) {
    if (!NeedsParentheses(parent, child, right)) return Expr(child);
    return "(" + Inside(child, 1) + ")";
  }

  // clang++ accepts at most 256 nested brackets, g++ any number. An expression nested deeper than
  // kMaxBrackets (a chain of comparisons, `a == b == c == ...`, nests one level per term) goes on
  // in a function of its own, called where it stood: same order of evaluation, same laziness.
  static constexpr int kMaxBrackets = 100;

  /// `e` printed inside `brackets` more brackets than the text around it.
  std::string Inside(const kse::Expr& e, int brackets) {
    depth_ += brackets;
    std::string text = Expr(e);
    depth_ -= brackets;
    return text;
  }

  std::string Part(const kse::Expr& e) {
    const int depth = depth_;
    FunctionPlan part;
    part.name = function_ + "_part" + std::to_string(++part_count_);
    depth_ = 0;
    uses_bb = false;
    uses_k = false;
    part.body = "return " + Expr(e) + ";";
    part.uses_bb = uses_bb;
    part.uses_k = uses_k;
    parts.push_back(part);  // after the parts it calls
    depth_ = depth;
    uses_bb = true;  // the call passes both
    uses_k = true;
    return part.name + "(bb, k)";
  }

  std::string Unary(const kse::Expr& e) {
    if (e.operands.size() != 1 || (e.op != "!" && e.op != "-" && e.op != "+")) return Fail(e, "bad unary expression");
    const kse::Expr& operand = e.operands[0];
    if (Level(operand) < kUnaryLevel) return e.op + "(" + Inside(operand, 1) + ")";
    const std::string text = Expr(operand);
    // `- -x`, not `--x` (a decrement): a sign before the same sign gets a space.
    if (!text.empty() && text[0] == e.op[0] && e.op != "!") return e.op + " " + text;
    return e.op + text;
  }

  std::string Binary(const kse::Expr& e) {
    static const std::set<std::string> kOps = {"||", "&&", "==", "!=", "<", "<=", ">", ">=", "+", "-", "*", "/", "%"};
    if (e.operands.size() != 2) return Fail(e, "bad binary expression");
    const std::string op = CppOperator(e.op);
    if (kOps.count(op) == 0) return Fail(e, "unknown operator '" + e.op + "'");
    const std::string left = Operand(e, e.operands[0], false);
    if (op == "/" || op == "%") {
      // A divisor that is not a non-zero constant (other than -1) divides through the engine:
      // an integer division by zero or INT_MIN / -1 is reported (E600, E601), never SIGFPE.
      const std::optional<ConstantValue> divisor = FoldConstant(e.operands[1]);
      const bool safe = divisor && (divisor->is_int ? divisor->i != 0 && divisor->i != -1 : divisor->d != 0);
      if (!safe) {
        uses_k = true;
        return left + " " + op + " k.Divisor(" + Inside(e.operands[1], 1) + ")";
      }
    }
    return left + " " + op + " " + Operand(e, e.operands[1], true);
  }

  std::string Call(const kse::Expr& e) {
    const std::string name = e.path.empty() ? "" : e.path.back();
    if (e.path.size() == 1 && name == "TimeoutCheck") {
      uses_k = true;
      if (e.operands.size() != 1 || e.operands[0].kind != kse::Expr::Kind::kName || e.operands[0].path.size() != 1) {
        return Fail(e, "TimeoutCheck takes one timer name");
      }
      return "k.TimeoutCheck(" + Timer(e.operands[0].path[0], e.range) + ")";
    }
    if (e.path.size() > 1) return Method(e);
    const ProfileFunction* f = e.path.size() == 1 ? profile_.FindFunction(name) : nullptr;
    if (f == nullptr) return Fail(e, "unknown function '" + name + "'");
    if (f->parameter_types.size() != e.operands.size()) return Fail(e, "wrong number of arguments to '" + name + "'");
    std::vector<std::string> args;
    // Each argument sits in the function's parentheses, its own and those around the whole call.
    for (const kse::Expr& a : e.operands) args.push_back(Inside(a, 3));
    // $0..$9 are the arguments, `bb` the blackboard (docs/profiles.md).
    std::string out;
    for (size_t i = 0; i < f->cpp.size(); ++i) {
      if (f->cpp[i] == '$' && i + 1 < f->cpp.size() && f->cpp[i + 1] >= '0' && f->cpp[i + 1] <= '9') {
        const size_t n = static_cast<size_t>(f->cpp[i + 1] - '0');
        if (n >= args.size()) return Fail(e, "function '" + name + "' uses $" + std::to_string(n) + " beyond its parameters");
        out += "(" + args[n] + ")";
        ++i;
      } else {
        out += f->cpp[i];
      }
    }
    if (out.find("bb") != std::string::npos) uses_bb = true;
    return "(" + out + ")";
  }

  /// `object.Method(args)` (check-types checked the method and its constness): plain C++ member call.
  std::string Method(const kse::Expr& e) {
    kse::Expr object = e;
    object.kind = kse::Expr::Kind::kName;
    object.path.pop_back();
    object.operands.clear();
    if (!CppIdentifierProblemFree(e.path.back())) return Fail(e, "method '" + e.path.back() + "' is not a C++ identifier");
    std::string args;
    for (const kse::Expr& a : e.operands) args += (args.empty() ? "" : ", ") + Inside(a, 1);
    return Name(object) + "." + e.path.back() + "(" + args + ")";
  }

 public:
  /// A message role: `kRole_NAME` for a declared role, the id for a number.
  std::string Role(const std::string& role, const SourceRange& at) {
    if (!role.empty() && role.find_first_not_of("0123456789") == std::string::npos) {
      return "static_cast<kse::rt::RoleId>(" + role + ")";
    }
    for (const RoleDecl& r : chart_.roles) {
      if (r.name == role) return "kRole_" + role;
    }
    return Fail(at, "unknown role '" + role + "'");
  }

  /// The C++ test of a `P(sender, receiver, content)` trigger against the step's message ("" = any).
  std::string MessageMatch(const EventTrigger& t) {
    if (t.arguments.size() != 3) return Fail(t.range, "a message trigger takes sender, receiver and content");
    std::vector<std::string> tests;
    if (t.arguments[0] != "_") tests.push_back("Message(k).sender == " + Role(t.arguments[0], t.range));
    if (t.arguments[1] != "_") tests.push_back("Message(k).receiver == " + Role(t.arguments[1], t.range));
    if (t.arguments[2] != "_") {
      tests.push_back("ContentIs(Message(k), " + Namer::StringLiteral(MessageArgText(t.arguments[2])) + ")");
    }
    std::string out;
    for (const std::string& test : tests) out += (out.empty() ? "" : " && ") + test;
    if (!out.empty()) uses_k = true;
    return out;
  }

 private:
  std::string Timer(const std::string& name, const SourceRange& at) {
    if (std::find(plan_.timers.begin(), plan_.timers.end(), name) == plan_.timers.end()) {
      return Fail(at, "unknown timer '" + name + "'");
    }
    return "kTimer_" + name;
  }

  const Statechart& chart_;
  const Profile& profile_;
  const Plan& plan_;
  DiagnosticSink& sink_;
  std::string function_;
  int depth_ = 0;       // brackets open around the expression being printed
  int part_count_ = 0;  // parts made so far: _part1, _part2, ...
  bool ok_ = true;
};

void CollectTimers(const kse::Expr& e, std::vector<std::string>& timers) {
  if (e.kind == kse::Expr::Kind::kCall && e.path.size() == 1 && e.path[0] == "TimeoutCheck" && e.operands.size() == 1 &&
      e.operands[0].kind == kse::Expr::Kind::kName && e.operands[0].path.size() == 1) {
    const std::string& t = e.operands[0].path[0];
    if (std::find(timers.begin(), timers.end(), t) == timers.end()) timers.push_back(t);
  }
  for (const kse::Expr& o : e.operands) CollectTimers(o, timers);
}

void AddUnique(std::vector<std::string>& list, const std::string& name) {
  if (std::find(list.begin(), list.end(), name) == list.end()) list.push_back(name);
}

}  // namespace

std::string ActivityOf(const State& state) { return state.name.substr(0, state.name.find('#')); }

std::string BaseName(const std::string& file) {
  const size_t slash = file.find_last_of('/');
  return slash == std::string::npos ? file : file.substr(slash + 1);
}

std::string CppType(const Profile& profile, const std::string& type) {
  if (type == "bool" || type == "int" || type == "double") return type;
  if (type == "string") return "std::string";
  if (const ProfileType* t = profile.FindType(type)) return t->cpp;
  return type;
}

bool BuildPlan(const Statechart& chart, const Profile& profile, const Namer& namer, Plan& plan,
               DiagnosticSink& sink) {
  const int errors_before = sink.error_count();
  const SourceRange root_origin = chart.states.empty() ? SourceRange{} : chart.states[0].origin;
  plan.model = chart.name;
  plan.live_file = BaseName(chart.live_file);
  plan.annotations_file = BaseName(chart.annotations_file);
  if (!namer.Check(chart.name, root_origin, "behavior name", sink)) return false;
  // The behavior's namespace sits in the global one (model/cpp_names.h).
  if (const std::string problem = CppNamespaceProblem(chart.name); !problem.empty()) {
    sink.Error(root_origin, "behavior name " + problem);
    return false;
  }
  if (!CheckRuntimeDepth(chart, sink)) return false;
  plan.behavior_header = namer.HeaderFile(chart.name + "_behavior");
  plan.behavior_source = namer.SourceFile(chart.name + "_behavior");
  plan.activities_header = namer.HeaderFile(chart.name + "_activities");

  std::set<std::string> member_names;
  for (const ProfileInstance& i : profile.instances) member_names.insert(i.name);
  for (const Variable& v : chart.variables) {
    namer.Check(v.name, v.origin, "variable", sink);
    if (member_names.count(v.name) != 0) sink.Error(v.origin, "variable '" + v.name + "' has the name of a framework instance");
    member_names.insert(v.name);
    if (v.init && (v.init->empty() || v.init->find('\n') != std::string::npos)) {
      sink.Error(v.origin, "initial value of variable '" + v.name + "' is not a C++ literal");
    }
  }

  // Events: declared by the model, then the framework's, then triggers nobody declared.
  for (const EventDecl& e : chart.events) {
    if (namer.Check(e.name, e.origin, "event", sink)) AddUnique(plan.events, e.name);
  }
  for (const ProfileEvent& e : profile.events) AddUnique(plan.events, e.name);
  for (const Transition& t : chart.transitions) {
    if (!t.expr) continue;
    if (t.expr->event && namer.Check(t.expr->event->name, t.expr->event->range, "event", sink)) {
      AddUnique(plan.events, t.expr->event->name);
    }
    for (const kse::Action& a : t.expr->actions) {
      if (a.kind == kse::Action::Kind::kRaise && namer.Check(a.event, a.range, "event", sink)) AddUnique(plan.events, a.event);
    }
  }
  // Timers in order of first use (armed or checked).
  for (const Transition& t : chart.transitions) {
    if (!t.expr) continue;
    if (t.expr->guard) CollectTimers(*t.expr->guard, plan.timers);
    for (const kse::Action& a : t.expr->actions) {
      if (a.kind == kse::Action::Kind::kTimeout) AddUnique(plan.timers, a.timer);
      if (a.kind == kse::Action::Kind::kAssign) CollectTimers(a.value, plan.timers);
      if (a.kind == kse::Action::Kind::kCall) CollectTimers(a.value, plan.timers);
    }
  }
  for (const std::string& t : plan.timers) namer.Check(t, root_origin, "timer", sink);
  for (const RoleDecl& r : chart.roles) namer.Check(r.name, r.origin, "role", sink);

  // Activities: one per unique basic-state name, in model order.
  std::map<std::string, const ActivityBinding*> bindings;  // the last binding of a name wins
  for (const ActivityBinding& b : chart.activities) bindings[b.state] = &b;
  for (const State& s : chart.states) {
    const std::string name = ActivityOf(s);
    if (s.kind != StateKind::kBasic || plan.activity_index.count(name) != 0) continue;
    if (!namer.Check(name, s.origin, "activity", sink)) continue;
    ActivityPlan a;
    a.name = name;
    const auto bound = bindings.find(name);
    const ActivityBinding* binding = bound == bindings.end() ? nullptr : bound->second;
    if (binding != nullptr && binding->kind == ActivityBinding::Kind::kUser) {
      a.kind = ActivityPlan::Kind::kUser;
      a.call = binding->target;
      a.header = binding->header;
    } else if (binding != nullptr && binding->kind == ActivityBinding::Kind::kProfile) {
      a.profile = profile.FindActivity(binding->target);
      if (a.profile == nullptr) {
        std::vector<std::string> names;
        for (const ProfileActivity& pa : profile.activities) names.push_back(pa.name);
        std::string message = "activity '" + name + "': profile '" + profile.name + "' has no activity '" +
                              binding->target + "'";
        const std::string hint = ClosestName(binding->target, names);
        if (!hint.empty()) message += "; did you mean '" + hint + "'?";
        sink.Error(binding->origin, message);
        continue;
      }
      a.kind = ActivityPlan::Kind::kProfile;
    } else if (binding == nullptr && profile.FindActivity(name) != nullptr) {
      a.kind = ActivityPlan::Kind::kProfile;
      a.profile = profile.FindActivity(name);
    }
    plan.activity_index[name] = plan.activities.size();
    plan.activities.push_back(std::move(a));
  }
  if (sink.error_count() > errors_before) return false;

  // Transitions grouped by source (the runtime's table layout), model order inside a group.
  const size_t n = chart.transitions.size();
  plan.transition_order.resize(n);
  for (size_t i = 0; i < n; ++i) plan.transition_order[i] = static_cast<int>(i);
  std::stable_sort(plan.transition_order.begin(), plan.transition_order.end(),
                   [&](int a, int b) { return chart.transitions[a].source < chart.transitions[b].source; });

  std::set<std::string> used_names;
  plan.guards.resize(n);
  plan.actions.resize(n);
  plan.parts.resize(n);
  plan.transition_event.assign(n, -1);
  plan.transition_source.resize(n);
  plan.transition_line.assign(n, 0);
  plan.transition_names.resize(n);
  plan.state_names = Namer::StateNames(chart, kGeneratedConstants, {"kEvent_", "kTimer_", "kRole_"});
  for (size_t i = 0; i < n; ++i) {
    const Transition& t = chart.transitions[i];
    const bool annotated = t.expr_origin.known();
    const SourceRange& where = annotated ? t.expr_origin : t.origin;
    plan.transition_source[i] = BaseName(where.file) + (where.known() ? ":" + std::to_string(where.begin.line) : "");
    plan.transition_line[i] = where.begin.line;
    std::string base = plan.state_names[static_cast<size_t>(t.source)] + "_to_" +
                       plan.state_names[static_cast<size_t>(t.target)];
    if (t.index > 0) base += "_" + std::to_string(t.index);
    while (used_names.count(base) != 0) base += "_";
    used_names.insert(base);
    plan.transition_names[i] = base;
    if (!t.expr) continue;
    if (t.expr->event) {
      const auto it = std::find(plan.events.begin(), plan.events.end(), t.expr->event->name);
      plan.transition_event[i] = static_cast<int>(it - plan.events.begin());
    }
    // A message trigger P(sender, receiver, content) also tests the payload: part of the guard.
    std::string message_test;
    if (t.expr->event && t.expr->event->is_message) {
      ExprWriter w(chart, profile, plan, sink);
      message_test = w.MessageMatch(*t.expr->event);
      plan.uses_messages |= !message_test.empty();
    }
    if (t.expr->guard || !message_test.empty()) {
      ExprWriter w(chart, profile, plan, sink, "Guard_" + base);
      FunctionPlan& g = plan.guards[i];
      g.name = "Guard_" + base;
      std::string test = message_test;
      if (t.expr->guard) test += test.empty() ? w.Expr(*t.expr->guard) : " && (" + w.Expr(*t.expr->guard) + ")";
      w.uses_k |= !message_test.empty();
      g.body = "return " + test + ";";
      g.uses_bb = w.uses_bb;
      g.uses_k = w.uses_k;
      plan.parts[i] = std::move(w.parts);
    }
    if (!t.expr->actions.empty()) {
      ExprWriter w(chart, profile, plan, sink, "Action_" + base);
      FunctionPlan& a = plan.actions[i];
      a.name = "Action_" + base;
      for (const kse::Action& action : t.expr->actions) a.body += (a.body.empty() ? "" : "\n") + w.Statement(action);
      a.uses_bb = w.uses_bb;
      a.uses_k = w.uses_k;
      for (FunctionPlan& part : w.parts) plan.parts[i].push_back(std::move(part));
    }
  }
  return sink.error_count() == errors_before;
}

}  // namespace kse::cpp
