// Liveness AST helpers: lookup and the normalised text used for state names.
#include "model/liveness_ast.h"

namespace kse {

const Formula* LivenessAst::Find(const std::string& name) const {
  for (const Formula& f : formulas) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

const char* LiveOperatorText(LiveExpr::Kind kind) {
  switch (kind) {
    case LiveExpr::Kind::kSequence: return ".";
    case LiveExpr::Kind::kChoice: return "|";
    case LiveExpr::Kind::kParallel: return "||";
    default: return "";
  }
}

const LiveExpr& StripRedundantGroups(const LiveExpr& expr) {
  const LiveExpr* e = &expr;
  while (e->kind == LiveExpr::Kind::kGroup) {
    const LiveExpr& inner = e->operands[0];
    if (inner.kind == LiveExpr::Kind::kGroup || inner.kind == LiveExpr::Kind::kName) {
      e = &inner;
    } else {
      break;
    }
  }
  return *e;
}

namespace {

void AppendText(const LiveExpr& expr, std::string& out) {
  const LiveExpr& e = StripRedundantGroups(expr);
  switch (e.kind) {
    case LiveExpr::Kind::kName: out += e.name; return;
    case LiveExpr::Kind::kGroup:
      out += '(';
      AppendText(e.operands[0], out);
      out += ')';
      return;
    case LiveExpr::Kind::kOption:
      out += '[';
      AppendText(e.operands[0], out);
      out += ']';
      return;
    case LiveExpr::Kind::kSequence:
    case LiveExpr::Kind::kChoice:
    case LiveExpr::Kind::kParallel:
      for (size_t i = 0; i < e.operands.size(); ++i) {
        if (i > 0) out += LiveOperatorText(e.kind);
        AppendText(e.operands[i], out);
      }
      return;
    case LiveExpr::Kind::kZeroOrMore:
      AppendText(e.operands[0], out);
      out += '*';
      return;
    case LiveExpr::Kind::kOneOrMore:
      AppendText(e.operands[0], out);
      out += '+';
      return;
    case LiveExpr::Kind::kForever:
      AppendText(e.operands[0], out);
      out += '~';
      return;
    case LiveExpr::Kind::kParallelCopies:
      out += '|';
      AppendText(e.operands[0], out);
      out += '|';
      out += std::to_string(e.copies);
      return;
  }
}

}  // namespace

std::string LiveExprText(const LiveExpr& expr) {
  std::string out;
  AppendText(expr, out);
  return out;
}

}  // namespace kse
