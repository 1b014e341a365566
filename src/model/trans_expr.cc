// Normalised text of transition expressions, shared by the checker, the scaffold and the emitters.
#include "model/trans_expr.h"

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
