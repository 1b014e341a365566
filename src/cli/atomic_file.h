// Replacing one file so that a crash or a full disk leaves the old file or the new one, never half.
#pragma once

#include <string>

namespace kse {

/// Writes `text` to `path` through a temporary file in the same folder, fsync and rename, keeping
/// the old file's permissions (a new file gets rw-r--r--). On failure `error` says why and the old
/// file is untouched.
bool WriteFileAtomically(const std::string& path, const std::string& text, std::string& error);

/// Creates `path` holding `text` (rw-r--r--), through a temporary file, fsync and a rename that
/// never replaces: when `path` exists (also when it appears meanwhile) nothing is written, `exists`
/// is set and `error` says so. A reader sees no file or the whole file, never a part.
bool WriteNewFileAtomically(const std::string& path, const std::string& text, bool* exists, std::string& error);

}  // namespace kse
