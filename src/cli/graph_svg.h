// `kse graph --format svg`: the DOT drawing run through Graphviz `dot -Tsvg`, without a shell.
#pragma once

#include <string>

namespace kse {

/// Finds `program` in $PATH like execvp would; "" when it is not there.
std::string FindOnPath(const std::string& program);

/// Pipes `dot_text` into `dot -Tsvg`, whose output goes straight to our stdout. Returns the exit
/// status for `kse graph` (0, or 1 after printing to stderr why: no `dot` on PATH, or dot failed).
int RunGraphvizSvg(const std::string& dot_text);

}  // namespace kse
