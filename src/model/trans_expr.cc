// Normalised text of transition expressions, shared by the checker, the scaffold and the emitters.
#include "model/trans_expr.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <string>

namespace kse {
namespace {

constexpr int kUnaryPrecedence = 11;
constexpr int kAtomPrecedence = 12;

int Precedence(const Expr& e) {
  if (e.kind == Expr::Kind::kBinary) return BinaryPrecedence(e.op);
  if (e.kind == Expr::Kind::kUnary) return kUnaryPrecedence;
  return kAtomPrecedence;
}

std::string JoinPath(const std::vector<std::string>& path) {
  std::string out;
  for (const std::string& part : path) {
    if (!out.empty()) out += '.';
    out += part;
  }
  return out;
}

std::string QuoteString(const std::string& value) {
  std::string out = "\"";
  for (char c : value) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default: out += c;
    }
  }
  return out + "\"";
}

std::string Wrap(const Expr& e, bool parenthesise) {
  return parenthesise ? "(" + FormatExpr(e) + ")" : FormatExpr(e);
}

}  // namespace

Folded FoldLiteral(const Expr& e, bool negated) {
  Folded out;
  if (e.kind == Expr::Kind::kInt) {
    constexpr std::int64_t kLimit = std::int64_t{std::numeric_limits<std::int32_t>::max()} + 1;
    std::int64_t value = 0;
    for (char c : e.text) {
      if (c < '0' || c > '9') return out;
      value = value * 10 + (c - '0');
      if (value > kLimit) break;  // saturate: the literal is too big already
    }
    if (value > kLimit || (value == kLimit && !negated)) {
      out.status = Folded::Status::kOverflow;
      return out;
    }
    out.status = Folded::Status::kValue;
    out.value.i = negated ? -value : value;
    return out;
  }
  if (e.kind == Expr::Kind::kDouble) {
    const double value = std::strtod(e.text.c_str(), nullptr);
    out.status = std::isfinite(value) ? Folded::Status::kValue : Folded::Status::kOverflow;
    out.value.is_int = false;
    out.value.d = negated ? -value : value;
  }
  return out;
}

namespace {

Folded IntResult(std::int64_t value) {
  Folded out;
  const bool fits = value >= std::numeric_limits<std::int32_t>::min() && value <= std::numeric_limits<std::int32_t>::max();
  out.status = fits ? Folded::Status::kValue : Folded::Status::kOverflow;
  out.value.i = value;
  return out;
}

Folded DoubleResult(double value) {
  Folded out;
  out.status = std::isfinite(value) ? Folded::Status::kValue : Folded::Status::kOverflow;
  out.value.is_int = false;
  out.value.d = value;
  return out;
}

}  // namespace

Folded FoldUnary(const std::string& op, const ConstantValue& v) {
  if (op == "+") return v.is_int ? IntResult(v.i) : DoubleResult(v.d);
  if (op == "-") return v.is_int ? IntResult(-v.i) : DoubleResult(-v.d);
  return Folded{};
}

Folded FoldBinary(const std::string& op, const ConstantValue& l, const ConstantValue& r) {
  const bool divides = op == "/" || op == "%";
  if (divides && (r.is_int ? r.i == 0 : r.d == 0)) return Folded{Folded::Status::kDivisionByZero, {}};
  if (l.is_int && r.is_int) {
    // Both within int32: every result below fits in int64.
    if (op == "+") return IntResult(l.i + r.i);
    if (op == "-") return IntResult(l.i - r.i);
    if (op == "*") return IntResult(l.i * r.i);
    if (op == "/") return IntResult(l.i / r.i);  // C++ truncates toward zero, as int64 does
    if (op == "%") return IntResult(l.i % r.i);
    return Folded{};
  }
  const double a = l.AsDouble();
  const double b = r.AsDouble();
  if (op == "+") return DoubleResult(a + b);
  if (op == "-") return DoubleResult(a - b);
  if (op == "*") return DoubleResult(a * b);
  if (op == "/") return DoubleResult(a / b);
  return Folded{};
}

std::optional<ConstantValue> FoldConstant(const Expr& e) {
  Folded f;
  switch (e.kind) {
    case Expr::Kind::kInt:
    case Expr::Kind::kDouble: f = FoldLiteral(e); break;
    case Expr::Kind::kUnary: {
      if (e.operands.size() != 1) return std::nullopt;
      const Expr& operand = e.operands[0];
      if (e.op == "-" && (operand.kind == Expr::Kind::kInt || operand.kind == Expr::Kind::kDouble)) {
        f = FoldLiteral(operand, true);
        break;
      }
      const std::optional<ConstantValue> v = FoldConstant(operand);
      if (!v) return std::nullopt;
      f = FoldUnary(e.op, *v);
      break;
    }
    case Expr::Kind::kBinary: {
      if (e.operands.size() != 2) return std::nullopt;
      const std::optional<ConstantValue> l = FoldConstant(e.operands[0]);
      if (!l) return std::nullopt;
      const std::optional<ConstantValue> r = FoldConstant(e.operands[1]);
      if (!r) return std::nullopt;
      f = FoldBinary(e.op, *l, *r);
      break;
    }
    default: return std::nullopt;
  }
  if (f.status != Folded::Status::kValue) return std::nullopt;
  return f.value;
}

int BinaryPrecedence(const std::string& op) {
  if (op == "||") return 1;
  if (op == "&&") return 2;
  if (op == "|") return 3;
  if (op == "&") return 5;  // 4 is C's `^`, which kse does not have
  if (op == "==" || op == "!=") return 6;
  if (op == "<" || op == "<=" || op == ">" || op == ">=") return 7;
  if (op == "+" || op == "-") return 9;
  if (op == "*" || op == "/" || op == "%") return 10;
  return 0;
}

std::string FormatExpr(const Expr& e) {
  switch (e.kind) {
    case Expr::Kind::kBool:
    case Expr::Kind::kInt:
    case Expr::Kind::kDouble: return e.text;
    case Expr::Kind::kString: return QuoteString(e.text);
    case Expr::Kind::kName: return JoinPath(e.path);
    case Expr::Kind::kUnary:
      // `- -x`, not `--x` (a decrement in C++) nor `-(-x)` (a parenthesis per sign would pass the
      // parser's 64-parenthesis bound long before its 256-operator one, and not parse back).
      if (e.operands[0].kind == Expr::Kind::kUnary && e.op != "!") return e.op + " " + FormatExpr(e.operands[0]);
      return e.op + Wrap(e.operands[0], Precedence(e.operands[0]) < kUnaryPrecedence);
    case Expr::Kind::kBinary: {
      // Left-associative: the right operand needs parentheses at equal precedence too.
      const int p = BinaryPrecedence(e.op);
      return Wrap(e.operands[0], Precedence(e.operands[0]) < p) + " " + e.op + " " +
             Wrap(e.operands[1], Precedence(e.operands[1]) <= p);
    }
    case Expr::Kind::kCall: {
      std::string out = JoinPath(e.path) + "(";
      for (size_t i = 0; i < e.operands.size(); ++i) {
        if (i > 0) out += ", ";
        out += FormatExpr(e.operands[i]);
      }
      return out + ")";
    }
  }
  return "";
}

std::string FormatAction(const Action& a) {
  switch (a.kind) {
    case Action::Kind::kAssign: return FormatExpr(a.target) + " " + a.op + " " + FormatExpr(a.value);
    case Action::Kind::kCall: return FormatExpr(a.value);
    case Action::Kind::kTimeout: return "TimeoutAction." + a.timer + "." + std::to_string(a.milliseconds);
    case Action::Kind::kRaise: return "raise " + a.event;
    case Action::Kind::kSend: {
      std::string out = "send " + a.event + "(";
      for (size_t i = 0; i < a.arguments.size(); ++i) out += (i > 0 ? ", " : "") + a.arguments[i];
      return out + ")";
    }
  }
  return "";
}

std::string MessageArgText(const std::string& argument) {
  if (argument.size() < 2 || argument.front() != '"' || argument.back() != '"') return argument;
  std::string out;
  for (size_t i = 1; i + 1 < argument.size(); ++i) {
    char c = argument[i];
    if (c == '\\' && i + 2 < argument.size()) {
      c = argument[++i];
      if (c == 'n') c = '\n';
      if (c == 't') c = '\t';
    }
    out += c;
  }
  return out;
}

std::string FormatTrigger(const EventTrigger& t) {
  if (!t.is_message) return t.name;
  std::string out = t.name + "(";
  for (size_t i = 0; i < t.arguments.size(); ++i) {
    if (i > 0) out += ", ";
    out += t.arguments[i];
  }
  return out + ")";
}

std::string FormatTransExpr(const TransExpr& expr) {
  std::string out;
  if (expr.event) out += FormatTrigger(*expr.event);
  if (expr.guard) out += "[" + FormatExpr(*expr.guard) + "]";
  if (!expr.actions.empty()) {
    out += "/";
    for (size_t i = 0; i < expr.actions.size(); ++i) {
      if (i > 0) out += "; ";
      out += FormatAction(expr.actions[i]);
    }
  }
  return out;
}

}  // namespace kse
