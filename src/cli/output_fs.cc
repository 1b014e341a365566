// output_fs: counted file-system steps and the KSE_TEST_CRASH_AT hook the crash tests use.
#include "cli/output_fs.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace kse::output_fs {

namespace {

/// The step KSE_TEST_CRASH_AT names, or 0 (never) when it is unset or not a positive number.
long CrashStep() {
  static const long step = [] {
    const char* value = std::getenv("KSE_TEST_CRASH_AT");
    if (value == nullptr) return 0L;
    char* end = nullptr;
    const long n = std::strtol(value, &end, 10);
    return end != value && *end == '\0' && n > 0 ? n : 0L;
  }();
  return step;
}

std::error_code LastError() { return std::error_code(errno, std::generic_category()); }

}  // namespace

void Step() {
  static long count = 0;
  if (++count == CrashStep()) {
    std::raise(SIGKILL);
    _exit(137);  // not reached: SIGKILL cannot be caught
  }
}

void Rename(const fs::path& from, const fs::path& to, std::error_code& ec) {
  Step();
  fs::rename(from, to, ec);
}

void RenameNoReplace(const fs::path& from, const fs::path& to, std::error_code& ec) {
  Step();
  ec.clear();
  if (renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), RENAME_NOREPLACE) == 0) return;
  if (errno != EINVAL && errno != ENOSYS) {  // EINVAL: the file system has no RENAME_NOREPLACE
    ec = LastError();
    return;
  }
  if (link(from.c_str(), to.c_str()) != 0) {
    ec = LastError();
    return;
  }
  unlink(from.c_str());
}

bool MakeDirs(const fs::path& dir, std::error_code& ec) {
  ec.clear();
  if (fs::is_directory(fs::symlink_status(dir, ec))) return true;
  Step();
  fs::create_directories(dir, ec);
  return fs::is_directory(fs::symlink_status(dir, ec));
}

void Remove(const fs::path& path, std::error_code& ec) {
  Step();
  fs::remove(path, ec);
}

bool WriteFile(const fs::path& path, const std::string& text, bool sync, std::string* error) {
  Step();
  const int fd = open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC | O_NOFOLLOW, 0644);
  bool ok = fd >= 0;
  for (size_t done = 0; ok && done < text.size();) {
    const ssize_t n = write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    ok = n > 0;
    if (ok) done += static_cast<size_t>(n);
  }
  if (ok && sync) ok = fsync(fd) == 0;
  if (fd >= 0 && close(fd) != 0) ok = false;
  if (!ok) *error = "cannot write '" + path.string() + "': " + std::strerror(errno);
  return ok;
}

}  // namespace kse::output_fs
