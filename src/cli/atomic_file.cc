// WriteFileAtomically: temporary file + fsync + rename, shared by scaffold, fmt and doc.
#include "cli/atomic_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <vector>

namespace kse {

namespace fs = std::filesystem;

bool WriteFileAtomically(const std::string& path, const std::string& text, std::string& error) {
  const fs::path target(path);
  const std::string dir = target.has_parent_path() ? target.parent_path().string() : ".";
  std::string temp = dir + "/." + target.filename().string() + ".XXXXXX";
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
  // status() reports a missing file as not_found without an error, and its perms::unknown would
  // set every mode bit: a new file gets rw-r--r-- instead.
  std::error_code ec;
  const fs::file_status old = fs::status(target, ec);
  const fs::perms mode = !ec && fs::exists(old) ? old.permissions()
                                                : fs::perms::owner_read | fs::perms::owner_write |
                                                      fs::perms::group_read | fs::perms::others_read;
  fs::permissions(temp, mode, ec);
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    error = std::string("cannot replace the file: ") + std::strerror(errno);
    unlink(temp.c_str());
    return false;
  }
  return true;
}

}  // namespace kse
