// Every emitter, by name, with its help text: `kse graph --format NAME` and `kse build` look them up here.
#pragma once

#include <memory>
#include <string_view>
#include <vector>

#include "emit/emitter.h"

namespace kse {

struct EmitterInfo {
  std::string_view name;     // `--format` / `--emitter` value
  std::string_view summary;  // one line for --help
  bool graph;                // a drawing `kse graph` prints to stdout, rather than generated code
  std::unique_ptr<Emitter> (*factory)();
};

/// All registered emitters in registration order (one line each in emitter_registry.cc).
const std::vector<EmitterInfo>& Emitters();

/// The emitter called `name`, or nullptr.
const EmitterInfo* FindEmitter(std::string_view name);

}  // namespace kse
