// CheckTypes: a small type checker over bool, int, double, string and the profile's types.
#include "transform/check_types.h"

#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "model/cpp_names.h"
#include "model/statechart_verifier.h"
#include "model/suggest.h"
#include "model/trans_expr.h"

namespace kse {
namespace {

const char kUnknown[] = "";  // a type already reported as wrong: no further errors about it
// Message content travels as Payload::Text: at most kCapacity - 1 characters.
constexpr size_t kMaxContent = 31;

bool IsNumeric(const std::string& t) { return t == "int" || t == "double"; }
bool IsBuiltin(const std::string& t) { return t == "bool" || IsNumeric(t) || t == "string"; }

std::string JoinPath(const std::vector<std::string>& path) {
  std::string out;
  for (const std::string& p : path) out += (out.empty() ? "" : ".") + p;
  return out;
}

/// A value a name resolves to: its type and whether actions may assign it.
struct Value {
  std::string type = kUnknown;
  bool writable = false;
};

class TypeChecker {
 public:
  TypeChecker(const Statechart& chart, const Profile* profile, DiagnosticSink& sink)
      : chart_(chart), profile_(profile), sink_(sink) {
    for (const Transition& t : chart.transitions) {
      if (!t.expr) continue;
      for (const Action& a : t.expr->actions) {
        if (a.kind == Action::Kind::kTimeout) armed_.insert(a.timer);
      }
    }
    for (const EventDecl& e : chart.events) events_.push_back(e.name);
    if (profile != nullptr) {
      for (const ProfileEvent& e : profile->events) events_.push_back(e.name);
    }
  }

  void Run() {
    CheckNames();
    CheckModelTypes();
    for (const Variable& v : chart_.variables) {
      CheckTypeName(v.type, "variable '" + v.name + "'", v.origin);
      // The blackboard holds both: one name cannot be a model variable and a framework value.
      if (profile_ != nullptr && (profile_->FindInstance(v.name) != nullptr || profile_->FindConstant(v.name) != nullptr)) {
        sink_.Error(v.origin, "variable '" + v.name + "' has the name of a value of profile '" + profile_->name +
                                  "'; rename it or use the profile's");
      }
    }
    for (const EventDecl& e : chart_.events) {
      for (const auto& field : e.fields) {
        CheckTypeName(field.second, "field '" + field.first + "' of event '" + e.name + "'", e.origin);
      }
    }
    if (profile_ != nullptr) CheckActivities();
    // In the order the expressions appear in the annotations file, so diagnostics read top down.
    std::vector<const Transition*> annotated;
    for (const Transition& t : chart_.transitions) {
      if (t.expr) annotated.push_back(&t);
    }
    std::stable_sort(annotated.begin(), annotated.end(), [](const Transition* a, const Transition* b) {
      const SourceLocation& x = a->expr_origin.begin;
      const SourceLocation& y = b->expr_origin.begin;
      return x.line != y.line ? x.line < y.line : x.column < y.column;
    });
    for (const Transition* t : annotated) Check(*t->expr);
  }

 private:
  void CheckTypeName(const std::string& type, const std::string& what, const SourceRange& where) {
    if (IsBuiltin(type) || FindType(type) != nullptr) return;
    std::vector<std::string> names = {"bool", "int", "double", "string"};
    if (profile_ != nullptr) {
      for (const ProfileType& p : profile_->types) names.push_back(p.name);
    }
    for (const ProfileType& t : chart_.types) names.push_back(t.name);
    sink_.Error(where, "unknown type '" + type + "' of " + what + DidYouMean(type, names) +
                           " (expected bool, int, double, string" +
                           (profile_ != nullptr ? " or a type of profile '" + profile_->name + "'" : "") +
                           (chart_.types.empty() ? "" : " or under 'types'") + ")");
  }

  /// The one naming rule (model/cpp_names.h), as the C++ emitter applies it, to every name of the
  /// model that becomes a C++ identifier, where it is written: `kse check` accepts no model whose
  /// names would break the generated C++. Each name is reported once, at its first occurrence.
  void CheckNames() {
    const SourceRange root = chart_.states.empty() ? SourceRange{} : chart_.states[0].origin;
    CheckName(chart_.name, "behavior name", root, CppNamespaceProblem(chart_.name));
    for (const Variable& v : chart_.variables) CheckName(v.name, "variable", v.origin);
    for (const EventDecl& e : chart_.events) CheckName(e.name, "event", e.origin);
    for (const RoleDecl& r : chart_.roles) CheckName(r.name, "role", r.origin);
    for (const Transition& t : chart_.transitions) {
      if (!t.expr) continue;
      for (const Action& a : t.expr->actions) {
        if (a.kind == Action::Kind::kTimeout) CheckName(a.timer, "timer", a.range);
      }
    }
    for (const State& s : chart_.states) {
      if (s.kind == StateKind::kBasic) CheckName(s.name.substr(0, s.name.find('#')), "activity", s.origin);
    }
    for (const ProfileType& t : chart_.types) {
      for (const auto& member : t.members) CheckName(member.first, "member of type '" + t.name + "'", t.origin);
      for (const ProfileMethod& m : t.methods) CheckName(m.name, "method of type '" + t.name + "'", m.origin);
    }
    CheckBlackboardNames();
    CheckDepth();
  }

  /// `kse check` must not accept what `kse build` rejects: the runtime's nesting limit.
  void CheckDepth() { CheckRuntimeDepth(chart_, sink_); }

  void CheckName(const std::string& name, const std::string& what, const SourceRange& where) {
    CheckName(name, what, where, CppIdentifierProblem(name));
  }

  /// `problem`: what the naming rule says of `name` ("" = fine); the profile's reserved words too.
  void CheckName(const std::string& name, const std::string& what, const SourceRange& where, std::string problem) {
    if (!checked_names_.insert(what + " " + name).second) return;
    if (problem.empty() && profile_ != nullptr) {
      const std::vector<std::string>& reserved = profile_->naming.reserved;
      if (std::find(reserved.begin(), reserved.end(), name) != reserved.end()) {
        problem = "'" + name + "' is reserved by the framework profile";
      }
    }
    if (!problem.empty()) sink_.Error(where, what + " " + problem);
  }

  /// The generated Blackboard declares each variable beside the framework's instances, the
  /// accessors getVar_x()/setVar_x() of each variable and members of the profile's and the
  /// model's C++ types: a variable must not take any of those names.
  void CheckBlackboardNames() {
    std::set<std::string> types;  // the first name of each C++ type spelling: `Pose`, `wumpus`
    auto add_type = [&](const ProfileType& t) {
      const std::string cpp = t.cpp.empty() ? t.name : t.cpp;
      const size_t end = cpp.find_first_of(":<");
      if (end != 0) types.insert(cpp.substr(0, end));
    };
    if (profile_ != nullptr) {
      for (const ProfileType& t : profile_->types) add_type(t);
    }
    for (const ProfileType& t : chart_.types) add_type(t);
    for (const Variable& v : chart_.variables) {
      if (types.count(v.name) != 0) {
        sink_.Error(v.origin, "variable '" + v.name + "' has the name of a C++ type the generated blackboard uses");
      }
      for (const std::string_view prefix : {kGetterPrefix, kSetterPrefix}) {
        if (v.name.compare(0, prefix.size(), prefix) != 0) continue;
        const std::string accessed = v.name.substr(prefix.size());
        for (const Variable& other : chart_.variables) {
          if (other.name == accessed) {
            sink_.Error(v.origin, "variable '" + v.name + "' has the name of the accessor kse generates for variable '" +
                                      accessed + "'");
          }
        }
      }
    }
  }

  /// The model's own types: no clash with the profile's; their members and methods use known types.
  void CheckModelTypes() {
    for (size_t i = 0; i < chart_.types.size(); ++i) {
      const ProfileType& t = chart_.types[i];
      if (profile_ != nullptr && profile_->FindType(t.name) != nullptr) {
        sink_.Error(t.origin, "type '" + t.name + "' is already a type of profile '" + profile_->name + "'");
      }
      for (size_t j = 0; j < i; ++j) {
        if (chart_.types[j].name == t.name) sink_.Error(t.origin, "type '" + t.name + "' is declared twice");
      }
      for (const auto& member : t.members) {
        CheckTypeName(member.second, "member '" + t.name + "." + member.first + "'", t.origin);
      }
      for (const ProfileMethod& m : t.methods) {
        if (m.return_type != "void") {
          CheckTypeName(m.return_type, "the result of method '" + t.name + "." + m.name + "'", m.origin);
        }
        for (const std::string& p : m.parameter_types) {
          CheckTypeName(p, "a parameter of method '" + t.name + "." + m.name + "'", m.origin);
        }
      }
    }
  }

  void CheckActivities() {
    std::vector<std::string> names;
    for (const ProfileActivity& a : profile_->activities) names.push_back(a.name);
    for (const ActivityBinding& b : chart_.activities) {
      if (b.kind != ActivityBinding::Kind::kProfile) continue;
      if (std::find(names.begin(), names.end(), b.target) == names.end()) {
        sink_.Error(b.origin, "activity '" + b.state + "' is bound to '" + b.target + "', which profile '" +
                                  profile_->name + "' does not provide" + DidYouMean(b.target, names));
      }
    }
  }

  void Check(const TransExpr& e) {
    if (e.event && std::find(events_.begin(), events_.end(), e.event->name) == events_.end()) {
      sink_.Error(e.event->range, "unknown event '" + e.event->name + "'" + DidYouMean(e.event->name, events_) +
                                      " (declare it under 'events')");
    }
    if (e.event && e.event->is_message && e.event->arguments.size() == 3) {
      CheckRole(e.event->arguments[0], "sender", e.event->range);
      CheckRole(e.event->arguments[1], "receiver", e.event->range);
      CheckContent(e.event->arguments[2], e.event->range);
    }
    if (e.guard) {
      in_guard_ = true;
      const std::string type = TypeOf(*e.guard);
      in_guard_ = false;
      if (type != kUnknown && type != "bool") sink_.Error(e.guard->range, "condition must be bool, found " + type);
    }
    for (const Action& a : e.actions) CheckAction(a);
  }

  /// A message's role: `_` (any; broadcast when sending), a declared role, or a role id.
  void CheckRole(const std::string& role, const std::string& what, const SourceRange& where) {
    if (role == "_" || (!role.empty() && role.find_first_not_of("0123456789") == std::string::npos)) return;
    std::vector<std::string> names;
    for (const RoleDecl& r : chart_.roles) {
      if (r.name == role) return;
      names.push_back(r.name);
    }
    sink_.Error(where, "unknown " + what + " role '" + role + "'" + DidYouMean(role, names) +
                           " (declare it under 'roles', or write '_' for any)");
  }

  /// A message's content is compared as text: at most what a payload holds.
  void CheckContent(const std::string& content, const SourceRange& where) {
    const std::string text = MessageArgText(content);
    if (text.size() > kMaxContent) {
      sink_.Error(where, "message content '" + text + "' has " + std::to_string(text.size()) +
                             " characters; a payload holds at most " + std::to_string(kMaxContent));
    }
  }

  void CheckAction(const Action& a) {
    switch (a.kind) {
      case Action::Kind::kAssign: {
        const Value target = Resolve(a.target);
        const std::string value = TypeOf(a.value);
        if (target.type == kUnknown) return;
        if (!target.writable) {
          sink_.Error(a.target.range, "cannot assign to read-only framework value '" + JoinPath(a.target.path) + "'");
          return;
        }
        if (value == kUnknown) return;
        if (a.op != "=" && (!IsNumeric(target.type) || !IsNumeric(value))) {
          sink_.Error(a.range, "'" + a.op + "' needs numbers, found " + target.type + " and " + value);
        } else if (!Assignable(target.type, value)) {
          sink_.Error(a.range, "type mismatch: cannot assign " + value + " to '" + JoinPath(a.target.path) +
                                   "' of type " + target.type);
        }
        return;
      }
      case Action::Kind::kCall: CallType(a.value, true); return;
      case Action::Kind::kTimeout: return;
      case Action::Kind::kSend:
        if (a.arguments.size() == 2) {
          CheckRole(a.arguments[0], "receiver", a.range);
          CheckContent(a.arguments[1], a.range);
        }
        [[fallthrough]];
      case Action::Kind::kRaise:
        if (std::find(events_.begin(), events_.end(), a.event) == events_.end()) {
          sink_.Error(a.range, "unknown event '" + a.event + "'" + DidYouMean(a.event, events_) +
                                   " (declare it under 'events')");
        }
        return;
    }
  }

  static bool Assignable(const std::string& target, const std::string& value) {
    return target == value || (target == "double" && value == "int");
  }

  std::string TypeOf(const Expr& e) {
    switch (e.kind) {
      case Expr::Kind::kBool: return "bool";
      case Expr::Kind::kInt:
      case Expr::Kind::kDouble: return LiteralType(e, false);
      case Expr::Kind::kString: return "string";
      case Expr::Kind::kName: return Resolve(e).type;
      case Expr::Kind::kCall: return CallType(e, false);
      case Expr::Kind::kUnary: return UnaryType(e);
      case Expr::Kind::kBinary: return BinaryType(e);
    }
    return kUnknown;
  }

  /// A numeric literal's type; one too large for it is an error. `negated`: the operand of unary
  /// minus, where 2147483648 is the int -2147483648.
  std::string LiteralType(const Expr& e, bool negated) {
    const std::string type = e.kind == Expr::Kind::kInt ? "int" : "double";
    const Folded f = FoldLiteral(e, negated);
    if (f.status == Folded::Status::kValue) {
      constants_[&e] = f.value;
    } else if (e.kind == Expr::Kind::kInt) {
      sink_.Error(e.range, "integer constant " + e.text + " is too large for int (at most 2147483647)");
    } else {
      sink_.Error(e.range, "floating constant " + e.text + " is out of the range of double");
    }
    return type;
  }

  /// Records the value of constant expression `e`, or reports why it has none (kse's int is 32-bit:
  /// C++ would wrap or trap where the model says something else).
  void Fold(const Expr& e, const std::string& type, const Folded& f) {
    if (f.status == Folded::Status::kValue) {
      constants_[&e] = f.value;
    } else if (f.status == Folded::Status::kOverflow) {
      sink_.Error(e.range, "constant expression " + FormatExpr(e) + " overflows " + type +
                               (type == "int" ? " (-2147483648..2147483647)" : ""));
    }
  }

  const ConstantValue* ConstantOf(const Expr& e) const {
    const auto it = constants_.find(&e);
    return it == constants_.end() ? nullptr : &it->second;
  }

  std::string UnaryType(const Expr& e) {
    if (e.op == "-" && (e.operands[0].kind == Expr::Kind::kInt || e.operands[0].kind == Expr::Kind::kDouble)) {
      const std::string t = LiteralType(e.operands[0], true);
      if (const ConstantValue* v = ConstantOf(e.operands[0])) constants_[&e] = *v;
      return t;
    }
    const std::string t = TypeOf(e.operands[0]);
    if (t == kUnknown) return kUnknown;
    if (e.op == "!" && t != "bool") {
      sink_.Error(e.operands[0].range, "operand of '!' must be bool, found " + t);
      return kUnknown;
    }
    if (e.op != "!" && !IsNumeric(t)) {
      sink_.Error(e.operands[0].range, "operand of unary '" + e.op + "' must be a number, found " + t);
      return kUnknown;
    }
    if (const ConstantValue* v = ConstantOf(e.operands[0])) Fold(e, t, FoldUnary(e.op, *v));
    return t;
  }

  /// Arithmetic on numbers: a constant zero divisor is an error, constant operands are folded.
  std::string Arithmetic(const Expr& e, const std::string& type) {
    const ConstantValue* l = ConstantOf(e.operands[0]);
    const ConstantValue* r = ConstantOf(e.operands[1]);
    if ((e.op == "/" || e.op == "%") && r != nullptr && (r->is_int ? r->i == 0 : r->d == 0)) {
      const Expr& divisor = e.operands[1];
      const bool literal = divisor.kind == Expr::Kind::kInt || divisor.kind == Expr::Kind::kDouble;
      sink_.Error(divisor.range, std::string(e.op == "/" ? "division" : "remainder") + " by zero" +
                                     (literal ? "" : ": the divisor " + FormatExpr(divisor) + " is 0"));
      return type;
    }
    if (l != nullptr && r != nullptr) Fold(e, type, FoldBinary(e.op, *l, *r));
    return type;
  }

  std::string BinaryType(const Expr& e) {
    const std::string l = TypeOf(e.operands[0]);
    const std::string r = TypeOf(e.operands[1]);
    if (l == kUnknown || r == kUnknown) return kUnknown;
    const std::string& op = e.op;
    if (op == "&&" || op == "||") {
      for (size_t i = 0; i < 2; ++i) {
        const std::string& t = i == 0 ? l : r;
        if (t != "bool") {
          sink_.Error(e.operands[i].range, "operand of '" + op + "' must be bool, found " + t);
          return kUnknown;
        }
      }
      return "bool";
    }
    if (op == "&" || op == "|") {
      if (l == r && (l == "bool" || l == "int")) return l;
      return Mismatch(e, "operands of '" + op + "' must be both bool or both int, found " + l + " and " + r);
    }
    if (op == "==" || op == "!=") {
      if (l == r || (IsNumeric(l) && IsNumeric(r))) return "bool";
      return Mismatch(e, "type mismatch: " + l + " " + op + " " + r);
    }
    if (op == "<" || op == "<=" || op == ">" || op == ">=") {
      if ((IsNumeric(l) && IsNumeric(r)) || (l == "string" && r == "string")) return "bool";
      return Mismatch(e, "type mismatch: " + l + " " + op + " " + r);
    }
    if (op == "%") {
      if (l == "int" && r == "int") return Arithmetic(e, "int");
      return Mismatch(e, "operands of '%' must be int, found " + l + " and " + r);
    }
    if (IsNumeric(l) && IsNumeric(r)) return Arithmetic(e, l == "int" && r == "int" ? "int" : "double");
    return Mismatch(e, "operands of '" + op + "' must be numbers, found " + l + " and " + r);
  }

  std::string Mismatch(const Expr& e, const std::string& message) {
    sink_.Error(e.range, message);
    return kUnknown;
  }

  const ProfileType* FindType(const std::string& name) const {
    if (profile_ != nullptr) {
      for (const ProfileType& t : profile_->types) {
        if (t.name == name) return &t;
      }
    }
    for (const ProfileType& t : chart_.types) {
      if (t.name == name) return &t;
    }
    return nullptr;
  }

  Value Resolve(const Expr& e) {
    Value v;
    const std::string& head = e.path[0];
    bool found = false;
    for (const Variable& var : chart_.variables) {
      if (var.name == head) {
        v = Value{var.type, true};
        found = true;
      }
    }
    if (!found && profile_ != nullptr) {
      for (const ProfileInstance& inst : profile_->instances) {
        if (inst.name == head) {
          v = Value{inst.type, inst.writable};
          found = true;
        }
      }
    }
    if (!found && profile_ != nullptr) {
      if (const ProfileConstant* c = profile_->FindConstant(head)) {
        v = Value{c->type, false};
        found = true;
      }
    }
    if (!found) {
      std::vector<std::string> names;
      for (const Variable& var : chart_.variables) names.push_back(var.name);
      if (profile_ != nullptr) {
        for (const ProfileInstance& inst : profile_->instances) names.push_back(inst.name);
        for (const ProfileConstant& c : profile_->constants) names.push_back(c.name);
      }
      sink_.Error(e.range, "unknown variable '" + head + "'" + DidYouMean(head, names));
      return Value{};
    }
    for (size_t i = 1; i < e.path.size(); ++i) {
      const ProfileType* type = FindType(v.type);
      const std::string owner = JoinPath(std::vector<std::string>(e.path.begin(), e.path.begin() + static_cast<long>(i)));
      if (type == nullptr) {
        sink_.Error(e.range, "'" + owner + "' has type " + v.type + ", which has no member '" + e.path[i] + "'");
        return Value{};
      }
      auto member = std::find_if(type->members.begin(), type->members.end(),
                                 [&](const auto& m) { return m.first == e.path[i]; });
      if (member == type->members.end() && type->FindMethod(e.path[i]) != nullptr) {
        sink_.Error(e.range, "'" + e.path[i] + "' is a method of type '" + v.type + "': call it, as in " +
                                 owner + "." + e.path[i] + "()");
        return Value{};
      }
      if (member == type->members.end()) {
        std::vector<std::string> names;
        for (const auto& m : type->members) names.push_back(m.first);
        sink_.Error(e.range, "type '" + v.type + "' has no member '" + e.path[i] + "'" + DidYouMean(e.path[i], names));
        return Value{};
      }
      v.type = member->second;
    }
    return v;
  }

  std::string CallType(const Expr& e, bool as_action) {
    if (e.path.size() > 1) return MethodType(e, as_action);
    const std::string name = JoinPath(e.path);
    if (name == "TimeoutCheck") return TimeoutCheckType(e);
    const ProfileFunction* f = nullptr;
    std::vector<std::string> names = {"TimeoutCheck"};
    if (profile_ != nullptr) {
      for (const ProfileFunction& candidate : profile_->functions) {
        names.push_back(candidate.name);
        if (candidate.name == name) f = &candidate;
      }
    }
    if (f == nullptr) {
      sink_.Error(e.range, "unknown function '" + name + "'" + DidYouMean(name, names) +
                               (profile_ == nullptr ? " (without a framework profile only TimeoutCheck exists)" : ""));
      for (const Expr& arg : e.operands) TypeOf(arg);
      return kUnknown;
    }
    return Signature(e, "'" + name + "'", f->parameter_types, f->return_type, as_action);
  }

  /// `object.Method(args)`: a method of the object's type; a guard may call only const ones.
  std::string MethodType(const Expr& e, bool as_action) {
    Expr object = e;
    object.kind = Expr::Kind::kName;
    object.path.pop_back();
    object.operands.clear();
    const std::string& method = e.path.back();
    const std::string owner = JoinPath(object.path);
    const Value value = Resolve(object);
    if (value.type == kUnknown) {
      for (const Expr& arg : e.operands) TypeOf(arg);
      return kUnknown;
    }
    const ProfileType* type = FindType(value.type);
    const ProfileMethod* m = type == nullptr ? nullptr : type->FindMethod(method);
    if (m == nullptr) {
      std::vector<std::string> names;
      if (type != nullptr) {
        for (const ProfileMethod& candidate : type->methods) names.push_back(candidate.name);
      }
      sink_.Error(e.range, "'" + owner + "' has type " + value.type + ", which has no method '" + method + "'" +
                               DidYouMean(method, names));
      for (const Expr& arg : e.operands) TypeOf(arg);
      return kUnknown;
    }
    const std::string what = "'" + value.type + "." + method + "'";
    if (!m->is_const && in_guard_) {
      sink_.Error(e.range, "non-const method " + what + " in a condition: a guard sees the blackboard read-only and "
                               "may call only const methods (call it in an action)");
      return kUnknown;
    }
    if (!m->is_const && !value.writable) {
      sink_.Error(e.range, "cannot call non-const method " + what + " on read-only framework value '" + owner + "'");
      return kUnknown;
    }
    return Signature(e, what, m->parameter_types, m->return_type, as_action);
  }

  /// Arity, argument types and a usable result of a call to a function or method `what`.
  std::string Signature(const Expr& e, const std::string& what, const std::vector<std::string>& params,
                        const std::string& return_type, bool as_action) {
    if (e.operands.size() != params.size()) {
      sink_.Error(e.range, what + " takes " + std::to_string(params.size()) + " argument" +
                               (params.size() == 1 ? "" : "s") + ", found " + std::to_string(e.operands.size()));
      return kUnknown;
    }
    for (size_t i = 0; i < e.operands.size(); ++i) {
      const std::string t = TypeOf(e.operands[i]);
      if (t != kUnknown && !Assignable(params[i], t)) {
        sink_.Error(e.operands[i].range, "argument " + std::to_string(i + 1) + " of " + what + " must be " +
                                             params[i] + ", found " + t);
      }
    }
    const std::string result = return_type.empty() ? "void" : return_type;
    if (result == "void" && !as_action) {
      sink_.Error(e.range, what + " returns nothing and cannot be used in a condition");
      return kUnknown;
    }
    return result;
  }

  std::string TimeoutCheckType(const Expr& e) {
    if (e.operands.size() != 1 || e.operands[0].kind != Expr::Kind::kName || e.operands[0].path.size() != 1) {
      sink_.Error(e.range, "TimeoutCheck takes one timer name, as in TimeoutCheck(behavior)");
      return kUnknown;
    }
    const std::string& timer = e.operands[0].path[0];
    if (armed_.count(timer) == 0) {
      sink_.Error(e.operands[0].range, "timer '" + timer + "' is checked but never armed" +
                                           DidYouMean(timer, std::vector<std::string>(armed_.begin(), armed_.end())) +
                                           " (no action TimeoutAction." + timer + ".MS)");
    }
    return "bool";
  }

  const Statechart& chart_;
  const Profile* profile_;
  DiagnosticSink& sink_;
  std::set<std::string> armed_;
  std::map<const Expr*, ConstantValue> constants_;  // the constant subexpressions checked so far
  std::set<std::string> checked_names_;  // "variable x", "event e": the names CheckName reported on
  std::vector<std::string> events_;
  bool in_guard_ = false;  // checking a condition: only const methods
};

}  // namespace

void CheckTypes(const Statechart& chart, const Profile* profile, DiagnosticSink& sink) {
  TypeChecker(chart, profile, sink).Run();
}

}  // namespace kse
