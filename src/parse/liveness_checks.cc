// CheckLiveness: definitions, recursion (iterative DFS, so long chains cannot overflow) and reachability.
#include "parse/liveness_checks.h"

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace kse {
namespace {

struct Reference {
  int formula;  // index into ast.formulas
  SourceRange range;
};

void CollectReferences(const LiveExpr& e, const std::map<std::string, int>& index, std::vector<Reference>& out) {
  if (e.kind == LiveExpr::Kind::kName) {
    auto it = index.find(e.name);
    if (it != index.end()) out.push_back(Reference{it->second, e.range});
    return;
  }
  for (const LiveExpr& operand : e.operands) CollectReferences(operand, index, out);
}

/// Names used as basic activities (not formulas), in source order.
void CollectBasics(const LiveExpr& e, const std::map<std::string, int>& index, std::vector<const LiveExpr*>& out) {
  if (e.kind == LiveExpr::Kind::kName) {
    if (!e.name.empty() && index.count(e.name) == 0) out.push_back(&e);
    return;
  }
  for (const LiveExpr& operand : e.operands) CollectBasics(operand, index, out);
}

char Lower(char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; }

/// Equal but for letter case, or (for names of 4+ characters) one edit or one swap apart: a likely
/// misspelling of a formula name, which silently turns a capability into a basic activity.
bool LooksLike(const std::string& a, const std::string& b) {
  if (a.size() == b.size()) {
    size_t diffs = 0;
    size_t first = 0;
    bool case_only = true;
    for (size_t i = 0; i < a.size(); ++i) {
      if (Lower(a[i]) != Lower(b[i])) case_only = false;
      if (a[i] != b[i] && diffs++ == 0) first = i;
    }
    if (case_only) return true;
    if (a.size() < 4) return false;
    if (diffs == 1) return true;
    return diffs == 2 && first + 1 < a.size() && a[first] == b[first + 1] && a[first + 1] == b[first];
  }
  const std::string& shorter = a.size() < b.size() ? a : b;
  const std::string& longer = a.size() < b.size() ? b : a;
  if (longer.size() != shorter.size() + 1 || shorter.size() < 4) return false;
  size_t i = 0;
  while (i < shorter.size() && shorter[i] == longer[i]) ++i;
  return shorter.compare(i, std::string::npos, longer, i + 1, std::string::npos) == 0;
}

}  // namespace

void CheckLiveness(const LivenessAst& ast, DiagnosticSink& sink) {
  if (ast.formulas.empty()) {
    sink.Error(SourceRange{ast.file, {}, {}}, "expected at least one formula 'name = expression', found none");
    return;
  }
  // First definitions win; later ones are errors.
  std::map<std::string, int> index;
  for (size_t i = 0; i < ast.formulas.size(); ++i) {
    const Formula& f = ast.formulas[i];
    auto [it, inserted] = index.emplace(f.name, static_cast<int>(i));
    if (!inserted) {
      Diagnostic d{Severity::kError, f.name_range, "formula '" + f.name + "' is defined twice", {}};
      d.notes.push_back(Diagnostic{
          Severity::kNote, ast.formulas[static_cast<size_t>(it->second)].name_range, "first defined here", {}});
      sink.Report(std::move(d));
    }
  }
  std::vector<std::vector<Reference>> refs(ast.formulas.size());
  for (const auto& [name, i] : index) {
    const Formula& f = ast.formulas[static_cast<size_t>(i)];
    CollectReferences(f.rhs, index, refs[static_cast<size_t>(i)]);  // also a partly built rhs
  }

  // Recursion: every back edge of a depth-first search is one cycle, reported once at its reference.
  enum Color { kWhite, kGray, kBlack };
  std::vector<Color> color(ast.formulas.size(), kWhite);
  for (size_t root = 0; root < ast.formulas.size(); ++root) {
    if (color[root] != kWhite || refs[root].empty()) continue;
    std::vector<std::pair<int, size_t>> stack{{static_cast<int>(root), 0}};
    color[root] = kGray;
    while (!stack.empty()) {
      auto& [node, next] = stack.back();
      const auto& out = refs[static_cast<size_t>(node)];
      if (next == out.size()) {
        color[static_cast<size_t>(node)] = kBlack;
        stack.pop_back();
        continue;
      }
      const Reference& r = out[next++];
      if (color[static_cast<size_t>(r.formula)] == kGray) {
        std::string chain;
        bool in_cycle = false;
        for (const auto& frame : stack) {
          if (frame.first == r.formula) in_cycle = true;
          if (in_cycle) chain += ast.formulas[static_cast<size_t>(frame.first)].name + " -> ";
        }
        chain += ast.formulas[static_cast<size_t>(r.formula)].name;
        sink.Error(r.range,
                   "formula '" + ast.formulas[static_cast<size_t>(r.formula)].name + "' is recursive: " + chain);
      } else if (color[static_cast<size_t>(r.formula)] == kWhite) {
        color[static_cast<size_t>(r.formula)] = kGray;
        stack.emplace_back(r.formula, 0);
      }
    }
  }

  // Reachability from the root (the first formula). A formula with an error may hide references,
  // so "unused" is only said about files where every formula parsed.
  for (const Formula& f : ast.formulas) {
    if (!f.has_rhs) return;
  }
  std::vector<bool> used(ast.formulas.size(), false);
  std::vector<int> work{0};
  used[0] = true;
  while (!work.empty()) {
    const int f = work.back();
    work.pop_back();
    for (const Reference& r : refs[static_cast<size_t>(f)]) {
      if (!used[static_cast<size_t>(r.formula)]) {
        used[static_cast<size_t>(r.formula)] = true;
        work.push_back(r.formula);
      }
    }
  }
  std::vector<const LiveExpr*> basics;
  for (size_t i = 0; i < ast.formulas.size(); ++i) {
    if (used[i]) CollectBasics(ast.formulas[i].rhs, index, basics);
  }
  for (size_t i = 0; i < ast.formulas.size(); ++i) {
    const Formula& f = ast.formulas[i];
    if (used[i] || index.at(f.name) != static_cast<int>(i)) continue;
    Diagnostic d{Severity::kWarning,
                 f.name_range,
                 "formula '" + f.name + "' is not used by the root formula '" + ast.formulas[0].name + "'",
                 {}};
    for (const LiveExpr* b : basics) {
      if (!LooksLike(b->name, f.name)) continue;
      d.notes.push_back(Diagnostic{
          Severity::kNote, b->range, "'" + b->name + "' is a basic activity here; did you mean '" + f.name + "'?", {}});
      break;
    }
    sink.Report(std::move(d));
  }
}

}  // namespace kse
