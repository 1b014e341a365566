// The stable JSON form of a statechart (`kse graph --format json`, schema in docs/model-json.md).
#pragma once

#include <memory>

#include "emit/emitter.h"

namespace kse {

/// Writes NAME.json: {"name", "states": [...], "transitions": [...]} in model order.
std::unique_ptr<Emitter> NewJsonEmitter();

}  // namespace kse
