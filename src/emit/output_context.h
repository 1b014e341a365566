// Emitters write here: relative path -> contents, in memory; written to disk only when every stage succeeded.
#pragma once

#include <map>
#include <set>
#include <string>

namespace kse {

class OutputContext {
 public:
  /// Adds or replaces a generated file. `path` must be relative, without `..` or a leading `/`.
  /// Returns false (and stores nothing) for a path that would leave the output folder.
  bool Write(const std::string& path, std::string contents);
  const std::map<std::string, std::string>& files() const { return files_; }
  /// Marks a written file as the user's: `kse build` creates it when missing and never overwrites it.
  void MarkUserOwned(const std::string& path) { user_owned_.insert(path); }
  bool IsUserOwned(const std::string& path) const { return user_owned_.count(path) != 0; }

  /// True when `path` is relative and stays inside the output folder.
  static bool IsSafeRelativePath(const std::string& path);

 private:
  std::map<std::string, std::string> files_;  // sorted: deterministic iteration
  std::set<std::string> user_owned_;
};

}  // namespace kse
