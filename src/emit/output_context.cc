// OutputContext: the in-memory output tree with its path rule.
#include "emit/output_context.h"

#include <sstream>
#include <utility>

namespace kse {

bool OutputContext::IsSafeRelativePath(const std::string& path) {
  if (path.empty() || path.front() == '/' || path.find('\\') != std::string::npos ||
      path.find('\0') != std::string::npos) {
    return false;
  }
  std::stringstream parts(path);
  std::string part;
  while (std::getline(parts, part, '/')) {
    if (part.empty() || part == "." || part == "..") return false;
  }
  return path.back() != '/';
}

bool OutputContext::Write(const std::string& path, std::string contents) {
  if (!IsSafeRelativePath(path)) return false;
  files_[path] = std::move(contents);
  return true;
}

}  // namespace kse
