// PrintStatechart: a stable, diff-friendly dump (iterative, so deep trees cannot overflow the stack).
#include "model/statechart_printer.h"

#include <utility>
#include <vector>

namespace kse {

std::string PrintStatechart(const Statechart& chart) {
  std::string out = "chart " + chart.name + "\n";
  if (!chart.states.empty()) {
    std::vector<std::pair<StateId, int>> stack{{0, 0}};
    while (!stack.empty()) {
      const auto [id, depth] = stack.back();
      stack.pop_back();
      const State& s = chart.state(id);
      out.append(static_cast<size_t>(depth) * 2, ' ');
      out += s.label + " " + StateKindName(s.kind) + " " + s.name + "\n";
      for (auto it = s.children.rbegin(); it != s.children.rend(); ++it) stack.emplace_back(*it, depth + 1);
    }
  }
  out += "transitions\n";
  for (const Transition& t : chart.transitions) {
    const State& source = chart.state(t.source);
    const State& target = chart.state(t.target);
    out += "  " + source.label + " -> " + target.label + "  " + source.name + " -> " + target.name;
    if (!t.expr_text.empty()) out += " : " + t.expr_text;
    out += "\n";
  }
  return out;
}

}  // namespace kse
