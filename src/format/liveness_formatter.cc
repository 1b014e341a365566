// FormatLiveness: reprints the LivenessAst line by line, comments and blank lines kept.
#include "format/liveness_formatter.h"

#include <map>
#include <utility>

namespace kse {
namespace {

/// A comment's text without the blanks it may end with (they are not part of what it says).
std::string TrimRight(const std::string& s) {
  const size_t end = s.find_last_not_of(" \t\r");
  return end == std::string::npos ? "" : s.substr(0, end + 1);
}

void Append(const LiveExpr& e, std::string& out) {
  switch (e.kind) {
    case LiveExpr::Kind::kName: out += e.name; return;
    case LiveExpr::Kind::kGroup:
    case LiveExpr::Kind::kOption:
      out += e.kind == LiveExpr::Kind::kGroup ? '(' : '[';
      Append(e.operands[0], out);
      out += e.kind == LiveExpr::Kind::kGroup ? ')' : ']';
      return;
    case LiveExpr::Kind::kSequence:
    case LiveExpr::Kind::kChoice:
    case LiveExpr::Kind::kParallel: {
      // `.` reads as "then" and is written tight, as in the ASEME papers (`init.Hunt~`); the
      // alternatives of `|` and `||` are spaced so that a `|x~|n` operand stays readable.
      const std::string op = e.kind == LiveExpr::Kind::kSequence ? "." : std::string(" ") + LiveOperatorText(e.kind) + " ";
      for (size_t i = 0; i < e.operands.size(); ++i) {
        if (i > 0) out += op;
        Append(e.operands[i], out);
      }
      return;
    }
    case LiveExpr::Kind::kZeroOrMore:
    case LiveExpr::Kind::kOneOrMore:
    case LiveExpr::Kind::kForever:
      Append(e.operands[0], out);
      out += e.kind == LiveExpr::Kind::kZeroOrMore  ? "*"
             : e.kind == LiveExpr::Kind::kOneOrMore ? "+"
             : e.omega                              ? "\xCF\x89"  // ω
                                                    : "~";
      return;
    case LiveExpr::Kind::kParallelCopies: {
      std::string inner;
      Append(e.operands[0], inner);
      // `||` is one token: `| |x~|2~|3` must keep the blank between its two bars.
      out += inner.front() == '|' ? "| " : "|";
      out += inner;
      out += "|" + std::to_string(e.copies);
      return;
    }
  }
}

const char* KindName(LiveExpr::Kind kind) {
  switch (kind) {
    case LiveExpr::Kind::kName: return "name";
    case LiveExpr::Kind::kGroup: return "group";
    case LiveExpr::Kind::kOption: return "option";
    case LiveExpr::Kind::kSequence: return "sequence";
    case LiveExpr::Kind::kChoice: return "choice";
    case LiveExpr::Kind::kParallel: return "parallel";
    case LiveExpr::Kind::kZeroOrMore: return "zero-or-more";
    case LiveExpr::Kind::kOneOrMore: return "one-or-more";
    case LiveExpr::Kind::kForever: return "forever";
    case LiveExpr::Kind::kParallelCopies: return "copies";
  }
  return "?";
}

void Dump(const LiveExpr& e, std::string& out) {
  out += KindName(e.kind);
  if (e.kind == LiveExpr::Kind::kName) out += " " + e.name;
  if (e.kind == LiveExpr::Kind::kParallelCopies) out += " " + std::to_string(e.copies);
  if (e.omega) out += " omega";
  if (e.operands.empty()) return;
  out += "(";
  for (size_t i = 0; i < e.operands.size(); ++i) {
    if (i > 0) out += ", ";
    Dump(e.operands[i], out);
  }
  out += ")";
}

}  // namespace

std::string FormatLiveExpr(const LiveExpr& expr) {
  std::string out;
  Append(expr, out);
  return out;
}

std::string FormatLiveness(const LivenessAst& ast) {
  // What each source line holds: at most one formula and at most one comment.
  std::map<int, std::pair<const Formula*, const LiveComment*>> lines;
  for (const Formula& f : ast.formulas) lines[f.range.begin.line].first = &f;
  for (const LiveComment& c : ast.comments) lines[c.line].second = &c;
  std::string out;
  int previous = 0;
  for (const auto& [number, content] : lines) {
    if (!out.empty() && number > previous + 1) out += "\n";  // a run of blank lines becomes one
    previous = number;
    const auto& [formula, comment] = content;
    std::string line;
    if (formula != nullptr) line = formula->name + " = " + FormatLiveExpr(formula->rhs);
    if (comment != nullptr) line += (line.empty() ? "" : "  ") + TrimRight(comment->text);
    out += line + "\n";
  }
  return out;
}

std::string LivenessContentDump(const LivenessAst& ast) {
  std::string out;
  for (const Formula& f : ast.formulas) {
    out += "formula " + f.name + " = ";
    Dump(f.rhs, out);
    out += "\n";
  }
  for (const LiveComment& c : ast.comments) out += "comment " + TrimRight(c.text) + "\n";
  return out;
}

}  // namespace kse
