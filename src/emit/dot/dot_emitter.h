// The Graphviz DOT drawing of a statechart (`kse graph --format dot`).
#pragma once

#include <memory>

#include "emit/emitter.h"

namespace kse {

/// Writes NAME.dot: composites as nested clusters, START a filled circle, END a double circle,
/// CONDITION a diamond, basic states as rounded boxes; nodes and edges in model order.
std::unique_ptr<Emitter> NewDotEmitter();

}  // namespace kse
