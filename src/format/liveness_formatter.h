// The canonical layout of a `.live` file (`kse fmt`), from its parsed form.
#pragma once

#include <string>

#include "model/liveness_ast.h"

namespace kse {

/// The canonical text of a file that parsed without errors: one formula per line as
/// `name = expression` with `.` written tight and ` | `, ` || ` spaced, no blank inside brackets or
/// before a postfix operator; groups, `~`/`ω` and `|x~|n` kept as written; a trailing comment two
/// blanks after its formula; comment lines at column 1; runs of blank lines collapsed to one, none
/// at either end; LF line ends and a final newline.
std::string FormatLiveness(const LivenessAst& ast);

/// The canonical text of one expression (as FormatLiveness writes it).
std::string FormatLiveExpr(const LiveExpr& expr);

/// A dump of everything a formatter must keep: every formula's tree (groups included), then every
/// comment's text. Two files with the same dump mean the same and say the same.
std::string LivenessContentDump(const LivenessAst& ast);

}  // namespace kse
