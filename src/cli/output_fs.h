// The file-system changes `kse build` makes to OUT, each one a numbered step a test can crash at.
#pragma once

#include <filesystem>
#include <string>
#include <system_error>

namespace kse::output_fs {

namespace fs = std::filesystem;

/// True when something (a file, folder or link, followed or not) is at `p`.
inline bool Exists(const fs::path& p) {
  std::error_code ec;
  return fs::exists(fs::symlink_status(p, ec));
}

/// True when `p` is a folder itself, not a link to one.
inline bool IsRealDir(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(fs::symlink_status(p, ec));
}

/// Called before every change to the file system the output writer makes. Test-only hook: with
/// KSE_TEST_CRASH_AT=N in the environment the Nth call kills the process with SIGKILL, as a
/// `kill -9` or a power cut between two steps would (tests/safety/output_crash_test.cc loops N over
/// every step of a build). Without the variable it only counts.
void Step();

/// rename(2) as one step.
void Rename(const fs::path& from, const fs::path& to, std::error_code& ec);

/// renameat2(RENAME_NOREPLACE), else link(2) + unlink(2): moves `from` to `to` only when nothing is
/// at `to` (ec = file_exists otherwise), so a file that appeared there meanwhile is never replaced.
void RenameNoReplace(const fs::path& from, const fs::path& to, std::error_code& ec);

/// create_directories as one step (true when `dir` is a folder afterwards).
bool MakeDirs(const fs::path& dir, std::error_code& ec);

/// Removes one file, link or empty folder.
void Remove(const fs::path& path, std::error_code& ec);

/// Creates or truncates `path` and writes `text`; with `sync`, fsync before closing (for a file
/// that is renamed over a live one next). `error` says why on failure.
bool WriteFile(const fs::path& path, const std::string& text, bool sync, std::string* error);

}  // namespace kse::output_fs
