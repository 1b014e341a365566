// MappingKeys: the duplicate-key check and message both YAML readers share.
#include "parse/yaml_keys.h"

namespace kse {

std::string MappingKeys::Add(const std::string& key, int line, const std::string& what) {
  const auto [first, inserted] = first_line_.emplace(key, line);
  if (inserted) return "";
  return "duplicate key '" + key + "'" + (what.empty() ? "" : " in " + what) + "; the first is on line " +
         std::to_string(first->second);
}

}  // namespace kse
