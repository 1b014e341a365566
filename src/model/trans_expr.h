// The parsed form of a transition expression `event[condition]/actions` (docs/annotations.md).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "model/source_location.h"

namespace kse {

/// A condition or value expression. Operands live in `operands` in source order.
struct Expr {
  enum class Kind {
    kBool,    // text "true" / "false"
    kInt,     // text is the literal
    kDouble,  // text is the literal
    kString,  // text is the unescaped value
    kName,    // path = {"a", "b", "c"} for a.b.c
    kUnary,   // op in {"!", "-", "+"}; operands[0]
    kBinary,  // op in {"||","&&","|","&","==","!=","<","<=",">",">=","+","-","*","/","%"}
    kCall,    // path names the function (TimeoutCheck included); operands are the arguments
  };
  Kind kind = Kind::kBool;
  std::string text;
  std::string op;
  std::vector<std::string> path;
  std::vector<Expr> operands;
  SourceRange range;
};

/// One action after the `/`.
struct Action {
  enum class Kind {
    kAssign,   // target op value, op in {"=", "+=", "-="}
    kCall,     // call.kind == kCall
    kTimeout,  // TimeoutAction.timer.ms
    kRaise,    // raise event
    kSend,     // send event(receiver, content): a message P(self, receiver, content)
  };
  Kind kind = Kind::kAssign;
  std::string op;
  Expr target;  // kAssign: a kName
  Expr value;   // kAssign: the right-hand side; kCall: the call
  std::string timer;
  int64_t milliseconds = 0;
  std::string event;
  std::vector<std::string> arguments;  // kSend: receiver and content, as written (see MessageArgText)
  SourceRange range;
};

/// The text a message argument stands for: a string literal's value, else the name or number as written.
std::string MessageArgText(const std::string& argument);

/// The trigger before `[`: an event name, or a message P(sender,receiver,content).
struct EventTrigger {
  std::string name;
  std::vector<std::string> arguments;  // non-empty for messages
  bool is_message = false;
  SourceRange range;
};

/// A whole transition expression; every part optional, all empty = unguarded.
struct TransExpr {
  std::optional<EventTrigger> event;
  std::optional<Expr> guard;
  std::vector<Action> actions;
  SourceRange range;

  /// True when no part is present: the transition is unguarded.
  bool empty() const { return !event && !guard && actions.empty(); }
};

/// The value of a constant numeric expression: kse's `int` (32-bit) or `double`.
struct ConstantValue {
  bool is_int = true;
  std::int64_t i = 0;  // is_int: within INT32_MIN..INT32_MAX
  double d = 0;        // !is_int: finite
  double AsDouble() const { return is_int ? static_cast<double>(i) : d; }
};

/// One step of constant folding. kNotConstant: not a literal, or an operator kse does not fold
/// (comparisons and logic); the others say why a constant expression has no value of its type.
struct Folded {
  enum class Status { kValue, kNotConstant, kOverflow, kDivisionByZero };
  Status status = Status::kNotConstant;
  ConstantValue value;
};

/// A numeric literal's value: an `int` literal above INT32_MAX, or a `double` one beyond the
/// range of double, is kOverflow (`negated`: the literal is the operand of unary minus, which
/// makes 2147483648 the value INT32_MIN).
Folded FoldLiteral(const Expr& literal, bool negated = false);
/// Unary `-`/`+` of a folded operand.
Folded FoldUnary(const std::string& op, const ConstantValue& operand);
/// `+ - * / %` of folded operands, as kse's int and double arithmetic computes them: an int result
/// outside INT32_MIN..INT32_MAX (INT32_MIN / -1 too) or a non-finite double is kOverflow, a zero
/// divisor is kDivisionByZero.
Folded FoldBinary(const std::string& op, const ConstantValue& left, const ConstantValue& right);
/// The value of `e` when it is a well-defined constant numeric expression, else nullopt.
std::optional<ConstantValue> FoldConstant(const Expr& e);

/// Binding strength of a binary operator, C's order: 1 for `||` up to 10 for `* / %`; 0 if unknown.
int BinaryPrecedence(const std::string& op);

/// The normalised text of an expression: C spacing, only the parentheses precedence needs.
std::string FormatExpr(const Expr& expr);
/// The normalised text of one action (`a = b`, `TimeoutAction.t.250`, `raise E`, `f(x)`).
std::string FormatAction(const Action& action);
/// The normalised text of a trigger: `name` or `P(sender, receiver, content)`.
std::string FormatTrigger(const EventTrigger& trigger);
/// `event[guard]/a; b`, each part only when present; "" when unguarded.
std::string FormatTransExpr(const TransExpr& expr);

}  // namespace kse
