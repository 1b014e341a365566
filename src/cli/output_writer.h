// Writes an emitter's in-memory output to a folder all-or-nothing, keeping the user's files.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "emit/output_context.h"

namespace kse {

/// What WriteOutputFolder did.
struct WriteReport {
  int written = 0;                              // generated files written (unchanged ones included)
  int unchanged = 0;                            // of those, files whose bytes were the same: kept, mtime and all
  std::vector<std::string> created_user_files;  // user-owned files created because they were missing
  std::vector<std::string> skeletons;           // user-owned files still holding the skeleton marker
};

/// The marker a user-owned skeleton holds until the user implements it.
inline constexpr const char kSkeletonMarker[] = "// kse: skeleton";

/// Replaces the generated files of `dir` with `out` (plus `extra`, machine-specific files that are
/// generated but not part of the emitter's deterministic output). Builds the new folder beside
/// `dir`, moves into it every entry of the old folder that kse did not generate (user-owned files,
/// a build folder, anything else; generated files are listed in `dir/.kse-manifest`), then swaps
/// the folders with renames. User-owned files that exist are never rewritten. A generated file whose
/// new bytes equal the old ones is moved over instead of rewritten, so its mtime stays and a build of
/// the folder (OUT/build) has nothing to do. On failure `dir` is left as it was and `error` says why.
bool WriteOutputFolder(const OutputContext& out, const std::string& dir, const std::map<std::string, std::string>& extra,
                       WriteReport* report, std::string* error);

}  // namespace kse
