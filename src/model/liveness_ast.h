// The parsed form of a `.live` file: formulas of Gaia/ASEME operators, every node with its source span.
#pragma once

#include <string>
#include <vector>

#include "model/source_location.h"

namespace kse {

/// One node of a liveness expression. Groups are kept (not folded away) so a formatter can reprint.
struct LiveExpr {
  enum class Kind {
    kName,            // `x`: a basic activity or a capability (a formula's left-hand side)
    kGroup,           // `(e)`: operands[0] = e
    kOption,          // `[e]`: operands[0] = e
    kSequence,        // `t1 . t2 ...`: operands = terms (two or more)
    kChoice,          // `t1 | t2 ...`
    kParallel,        // `t1 || t2 ...`
    kZeroOrMore,      // `t*`: operands[0] = t
    kOneOrMore,       // `t+`
    kForever,         // `t~` (or `tω`)
    kParallelCopies,  // `|t~|n`: operands[0] = the forever term `t~`, copies = n
  };
  Kind kind = Kind::kName;
  std::string name;    // kName only
  int copies = 0;      // kParallelCopies only
  bool omega = false;  // kForever written as `ω`
  std::vector<LiveExpr> operands;
  SourceRange range;
};

/// `name = rhs` on one line.
struct Formula {
  std::string name;
  SourceRange name_range;
  SourceRange range;     // the whole formula
  bool has_rhs = false;  // false when the rhs was empty or had an error (rhs may then be partial)
  LiveExpr rhs;
};

/// A `#` comment, kept for a formatter.
struct LiveComment {
  int line = 0;
  int column = 0;
  std::string text;  // including the `#`
};

/// A whole `.live` file. The first formula is the root (the agent).
struct LivenessAst {
  std::string file;
  std::vector<Formula> formulas;
  std::vector<LiveComment> comments;

  /// The first formula named `name`, or nullptr.
  const Formula* Find(const std::string& name) const;
};

/// The operator spelling of an n-ary kind: ".", "|", "||" ("" for other kinds).
const char* LiveOperatorText(LiveExpr::Kind kind);

/// Compact normalised text: no spaces, `ω` as `~`, parentheses that only wrap a name or another
/// group dropped. `(Play | NoPlay)+` -> "(Play|NoPlay)+". Used for state names and messages.
std::string LiveExprText(const LiveExpr& expr);

/// Strips groups that add nothing: `((e))` -> `(e)`, `(x)` -> `x`. Returns the innermost useful node.
const LiveExpr& StripRedundantGroups(const LiveExpr& expr);

}  // namespace kse
