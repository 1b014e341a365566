// OutputLock: open(O_CREAT) + flock(LOCK_EX | LOCK_NB) polled until a deadline, re-checked by inode.
#include "cli/output_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <thread>

#include "cli/output_fs.h"

namespace kse {

bool OutputLock::Acquire(const std::filesystem::path& path, std::chrono::milliseconds timeout,
                         const std::function<void()>& on_wait, std::string* error) {
  Release();
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  auto pause = std::chrono::milliseconds(1);
  bool waited = false;
  for (;;) {
    output_fs::Step();
    const int fd = open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
    if (fd < 0) {
      *error = "cannot create the lock file '" + path.string() + "': " + std::strerror(errno);
      return false;
    }
    struct stat opened {};
    if (fstat(fd, &opened) != 0 || !S_ISREG(opened.st_mode) || opened.st_size != 0) {
      close(fd);  // kse's lock files are empty: this one is somebody's file, and Release would remove it
      *error = "'" + path.string() + "' is in the way: kse locks the output folder with a file of that name; move it away";
      return false;
    }
    if (flock(fd, LOCK_EX | LOCK_NB) == 0) {
      // The previous holder removes the file before it unlocks: a lock on a file no longer at
      // `path` guards nothing, so start again with the file that is there now.
      struct stat held {};
      struct stat named {};
      if (fstat(fd, &held) == 0 && stat(path.c_str(), &named) == 0 && held.st_dev == named.st_dev &&
          held.st_ino == named.st_ino) {
        fd_ = fd;
        path_ = path;
        return true;
      }
      close(fd);
      continue;
    }
    const int why = errno;
    close(fd);
    if (why != EWOULDBLOCK && why != EINTR) {
      *error = "cannot lock '" + path.string() + "': " + std::strerror(why);
      return false;
    }
    if (std::chrono::steady_clock::now() >= deadline) {
      const std::string how_long = timeout.count() % 1000 == 0 ? std::to_string(timeout.count() / 1000) + " s"
                                                              : std::to_string(timeout.count()) + " ms";
      *error = "another kse build has been writing the same folder for " + how_long + " (it holds the lock '" +
               path.string() + "'); nothing was written";
      return false;
    }
    if (!waited && on_wait) on_wait();
    waited = true;
    std::this_thread::sleep_for(pause);
    if (pause < std::chrono::milliseconds(50)) pause *= 2;
  }
}

void OutputLock::Release() {
  if (fd_ < 0) return;
  std::error_code ec;
  output_fs::Remove(path_, ec);  // while still locked: see Acquire
  close(fd_);
  fd_ = -1;
}

}  // namespace kse
