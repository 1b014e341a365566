// Writes an emitter's in-memory output to a folder all-or-nothing, keeping the user's files.
#pragma once

#include <chrono>
#include <functional>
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
  bool swapped = false;                         // the new folder replaced OUT by rename
  bool in_place = false;                        // OUT was updated file by file (it cannot be renamed)
  std::vector<std::string> notes;               // what was recovered from an interrupted build
};

/// How WriteOutputFolder may wait and write.
struct WriteOptions {
  std::chrono::milliseconds lock_timeout{60000};  // how long to wait for another build of the same folder
  std::function<void(const std::string& lock)> on_wait;  // called once when that build holds the lock
  bool in_place = false;  // write inside OUT file by file even when OUT could be renamed (tests)
};

/// The marker a user-owned skeleton holds until the user implements it.
inline constexpr const char kSkeletonMarker[] = "// kse: skeleton";

/// Replaces the generated files of `dir` with `out` (plus `extra`, machine-specific files that are
/// generated but not part of the emitter's deterministic output). Builds into one folder are
/// serialised by a lock file beside it (`dir`.kse-lock). What an interrupted build left (`dir`.kse-tmp,
/// `dir`.kse-old) is recovered first: files kse did not write go back into `dir`. Then, unless
/// nothing changed (then nothing is touched), the new folder is built beside `dir`, every entry of
/// the old folder that kse did not generate (user-owned files, a build folder, anything else;
/// generated files are listed in `dir/.kse-manifest`) is moved into it, and the folders are swapped
/// by rename. When `dir` cannot be renamed (a mount point), it is updated in place instead, each
/// file replaced atomically. User-owned files that exist are never rewritten; a generated file
/// whose bytes are unchanged keeps its mtime. On failure `dir` keeps every file it had, and `error`
/// says why.
bool WriteOutputFolder(const OutputContext& out, const std::string& dir, const std::map<std::string, std::string>& extra,
                       WriteReport* report, std::string* error, const WriteOptions& options = {});

}  // namespace kse
