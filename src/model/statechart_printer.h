// The canonical text dump of a statechart: what pass tests compare and `--dump-after` prints.
#pragma once

#include <string>

#include "model/statechart.h"

namespace kse {

/// One line per state in tree order, indented two spaces per level: `LABEL KIND NAME`; then
/// `transitions`, one line per transition in model order: `SRC_LABEL -> TGT_LABEL  SRC_NAME -> TGT_NAME`,
/// followed by ` : EXPR` when the transition carries an expression.
///
///   chart wumpie
///   0 or wumpie
///     0.1 start start
///   transitions
///     0.1 -> 0.2  start -> init
std::string PrintStatechart(const Statechart& chart);

}  // namespace kse
