// Replacing one file so that a crash or a full disk leaves the old file or the new one, never half.
#pragma once

#include <string>

namespace kse {

/// Writes `text` to `path` through a temporary file in the same folder, fsync and rename, keeping
/// the old file's permissions (a new file gets rw-r--r--). On failure `error` says why and the old
/// file is untouched.
bool WriteFileAtomically(const std::string& path, const std::string& text, std::string& error);

}  // namespace kse
