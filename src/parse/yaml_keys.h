// One rule for the keys of a YAML mapping in every file kse reads: a duplicate names the first one's line.
#pragma once

#include <map>
#include <string>

namespace kse {

/// The keys of one mapping seen so far (a map: annotation sections hold thousands of keys).
class MappingKeys {
 public:
  /// Records `key`, read on 1-based `line`. Returns "" the first time, else the message for the
  /// duplicate: "duplicate key 'K'; the first is on line N", or, when `what` names the mapping,
  /// "duplicate key 'K' in WHAT; the first is on line N".
  std::string Add(const std::string& key, int line, const std::string& what = "");

 private:
  std::map<std::string, int> first_line_;
};

}  // namespace kse
