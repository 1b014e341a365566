// WriteFileAtomically: temporary file + fsync + rename, shared by scaffold, fmt and doc.
#include "cli/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <vector>

namespace kse {

namespace fs = std::filesystem;

namespace {

/// Writes `text` to a new temporary file beside `target` and syncs it; its name goes to `temp`.
bool WriteTemporary(const fs::path& target, const std::string& text, std::string& temp, std::string& error) {
  const std::string dir = target.has_parent_path() ? target.parent_path().string() : ".";
  temp = dir + "/." + target.filename().string() + ".XXXXXX";
  std::vector<char> name(temp.begin(), temp.end());
  name.push_back('\0');
  const int fd = mkstemp(name.data());
  if (fd < 0) {
    error = std::string("cannot create a temporary file: ") + std::strerror(errno);
    return false;
  }
  temp = name.data();
  size_t written = 0;
  while (written < text.size()) {
    const ssize_t n = write(fd, text.data() + written, text.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      error = std::string("cannot write: ") + std::strerror(errno);
      close(fd);
      unlink(temp.c_str());
      return false;
    }
    written += static_cast<size_t>(n);
  }
  if (fsync(fd) != 0 || close(fd) != 0) {
    error = std::string("cannot write: ") + std::strerror(errno);
    unlink(temp.c_str());
    return false;
  }
  return true;
}

constexpr fs::perms kNewFileMode =
    fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read | fs::perms::others_read;

}  // namespace

bool WriteFileAtomically(const std::string& path, const std::string& text, std::string& error) {
  const fs::path target(path);
  std::string temp;
  if (!WriteTemporary(target, text, temp, error)) return false;
  // status() reports a missing file as not_found without an error, and its perms::unknown would
  // set every mode bit: a new file gets rw-r--r-- instead.
  std::error_code ec;
  const fs::file_status old = fs::status(target, ec);
  const fs::perms mode = !ec && fs::exists(old) ? old.permissions() : kNewFileMode;
  fs::permissions(temp, mode, ec);
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    error = std::string("cannot replace the file: ") + std::strerror(errno);
    unlink(temp.c_str());
    return false;
  }
  return true;
}

bool WriteNewFileAtomically(const std::string& path, const std::string& text, bool* exists, std::string& error) {
  *exists = false;
  std::error_code ec;
  if (fs::exists(fs::symlink_status(path, ec))) {
    *exists = true;
    error = "exists";
    return false;
  }
  std::string temp;
  if (!WriteTemporary(fs::path(path), text, temp, error)) return false;
  fs::permissions(temp, kNewFileMode, ec);
  int rc = renameat2(AT_FDCWD, temp.c_str(), AT_FDCWD, path.c_str(), RENAME_NOREPLACE);
  if (rc != 0 && (errno == EINVAL || errno == ENOSYS)) {  // no RENAME_NOREPLACE on this file system
    rc = link(temp.c_str(), path.c_str());
  }
  const int why = errno;
  unlink(temp.c_str());
  if (rc == 0) return true;
  *exists = why == EEXIST;
  error = *exists ? "exists" : std::string("cannot create the file: ") + std::strerror(why);
  return false;
}

}  // namespace kse
