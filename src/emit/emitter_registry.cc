// The emitter table: add an emitter with one line here.
#include "emit/emitter_registry.h"

#include "emit/cpp/cpp_emitter.h"
#include "emit/dot/dot_emitter.h"
#include "emit/json/json_emitter.h"
#include "emit/mermaid/mermaid_emitter.h"

namespace kse {

const std::vector<EmitterInfo>& Emitters() {
  static const std::vector<EmitterInfo> kEmitters = {
      {"dot", "Graphviz DOT: composites as nested clusters, pseudo-states in their usual shapes", true, NewDotEmitter},
      {"json", "the stable JSON model of docs/model-json.md", true, NewJsonEmitter},
      {"mermaid", "Mermaid stateDiagram-v2 for GitHub/GitLab markdown: composites nested, [*] and <<choice>>", true, NewMermaidEmitter},
      {"cpp", "C++ for the kse runtime and a framework profile (kse build)", false, NewCppEmitter},
  };
  return kEmitters;
}

const EmitterInfo* FindEmitter(std::string_view name) {
  for (const EmitterInfo& info : Emitters()) {
    if (info.name == name) return &info;
  }
  return nullptr;
}

}  // namespace kse
