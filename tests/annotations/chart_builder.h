// Test helper: builds a statechart from a compact text, so checks can be tested on hand-built models.
//
//   or m                 one state per line: indentation (2 per level), kind, name
//     start start
//     basic a
//   --                   then transitions, paths relative to the root, optional `: EXPR`
//   start -> a
//   a -> a : [x]/n += 1
#pragma once

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "model/statechart.h"
#include "parse/trans_expr_parser.h"

namespace kse {

inline StateKind KindNamed(const std::string& kind) {
  for (StateKind k : {StateKind::kOr, StateKind::kAnd, StateKind::kBasic, StateKind::kStart, StateKind::kEnd,
                      StateKind::kCondition}) {
    if (kind == StateKindName(k)) return k;
  }
  ADD_FAILURE() << "unknown kind " << kind;
  return StateKind::kBasic;
}

inline Statechart BuildChart(const std::string& text) {
  Statechart chart;
  std::istringstream in(text);
  std::string line;
  std::vector<StateId> stack;  // stack[d] = last state at depth d
  bool transitions = false;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.find_first_not_of(' ') == std::string::npos) continue;
    if (line == "--") {
      transitions = true;
      continue;
    }
    if (!transitions) {
      const size_t indent = line.find_first_not_of(' ');
      const size_t depth = indent / 2;
      std::istringstream fields(line.substr(indent));
      std::string kind;
      std::string name;
      fields >> kind >> name;
      stack.resize(depth);
      const StateId parent = depth == 0 ? kNoState : stack[depth - 1];
      const std::string label =
          parent == kNoState ? "0"
                             : chart.state(parent).label + "." + std::to_string(chart.state(parent).children.size() + 1);
      stack.push_back(chart.AddState(KindNamed(kind), name, label, parent, SourceRange{"m.live", {1, 1}, {1, 2}}));
      chart.name = chart.states[0].name;
      continue;
    }
    const size_t colon = line.find(" : ");
    const std::string pair = line.substr(0, colon);
    const size_t arrow = pair.find(" -> ");
    Transition t;
    t.source = chart.FindByPath(chart.name + "/" + pair.substr(0, arrow));
    t.target = chart.FindByPath(chart.name + "/" + pair.substr(arrow + 4));
    if (t.source == kNoState || t.target == kNoState) {
      ADD_FAILURE() << "bad transition line " << line;
      continue;
    }
    for (const Transition& other : chart.transitions) {
      if (other.source == t.source && other.target == t.target) ++t.index;
    }
    t.origin = SourceRange{"m.live", {1, 1}, {1, 2}};
    if (colon != std::string::npos) {
      DiagnosticSink sink;
      const std::string expr = line.substr(colon + 3);
      t.expr_origin = SourceRange{"m.kse.yaml", {line_number, 1}, {line_number, 1}};
      t.expr = ParseTransExpr(expr, t.expr_origin, sink);
      EXPECT_FALSE(sink.has_errors()) << expr;
      if (t.expr && t.expr->empty()) t.expr.reset();
      if (t.expr) t.expr_text = FormatTransExpr(*t.expr);
    }
    chart.transitions.push_back(std::move(t));
  }
  return chart;
}

}  // namespace kse
