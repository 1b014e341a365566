// The Mermaid drawing of a statechart (`kse graph --format mermaid`), rendered inline by GitHub and GitLab.
#pragma once

#include <memory>
#include <string>

#include "emit/emitter.h"

namespace kse {

/// Writes NAME.mmd: a `stateDiagram-v2` with composites as nested composite states (the regions of
/// an AND separated by `--`), START as `[*] -->`, END as `--> [*]`, CONDITION as `<<choice>>`, and
/// each transition's expression on its edge; states and edges in model order.
std::unique_ptr<Emitter> NewMermaidEmitter();

/// The diagram text alone (what NAME.mmd holds), for pages that embed it.
std::string MermaidDiagram(const Statechart& chart);

/// `text` made safe inside a Mermaid label or quoted name: the characters Mermaid's parser reads
/// (`" # ; : < > { }`, the backtick, and `&` before a letter or `#`) become entity codes (`#35;`),
/// newlines blanks.
std::string MermaidEscape(const std::string& text);

}  // namespace kse
