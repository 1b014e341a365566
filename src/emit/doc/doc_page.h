// The markdown page of one behavior (`kse doc`): formulas, Mermaid diagram, variables, transitions.
#pragma once

#include <map>
#include <string>

#include "model/liveness_ast.h"
#include "model/statechart.h"

namespace kse {

struct DocOptions {
  int heading_level = 1;  // the page's title; its sections are one level below
  std::string title;      // "" = the behavior's name
  /// Model file as diagnostics name it (SourceRange::file) -> link target relative to the page.
  std::map<std::string, std::string> links;
};

/// The page: a title, the sources, one bullet per formula, the diagram in a ```mermaid block, tables
/// of variables, events and activity bindings, and one row per transition in model order; every
/// item links to its file and line (`wumpie.live#L3`). Deterministic: nothing but the model in it.
std::string DocPage(const Statechart& chart, const LivenessAst& ast, const DocOptions& options);

}  // namespace kse
