// An advisory lock (flock) that serialises every `kse build` into one output folder.
#pragma once

#include <chrono>
#include <filesystem>
#include <functional>
#include <string>

namespace kse {

/// Holds flock(LOCK_EX) on a lock file while it lives; the file is removed when the lock is
/// released. Acquire re-checks after locking that the path still names the locked file, so a lock
/// file removed by the previous holder is never shared by two builds.
class OutputLock {
 public:
  OutputLock() = default;
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;
  ~OutputLock() { Release(); }

  /// Waits up to `timeout` for the lock on `path` (creating the file), calling `on_wait` once when
  /// another process holds it. False with `error` set on timeout or when the file cannot be made.
  bool Acquire(const std::filesystem::path& path, std::chrono::milliseconds timeout,
               const std::function<void()>& on_wait, std::string* error);
  /// Removes the lock file and unlocks (also done by the destructor).
  void Release();

 private:
  int fd_ = -1;
  std::filesystem::path path_;
};

}  // namespace kse
