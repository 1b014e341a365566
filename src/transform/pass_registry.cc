// Lookups over the constexpr pass table.
#include "transform/pass_registry.h"

#include <string>

namespace kse {

const PassInfo* FindPass(std::string_view name) {
  for (const PassInfo& pass : kPasses) {
    if (pass.name == name) return &pass;
  }
  return nullptr;
}

std::string PassNameList() {
  std::string list;
  for (const PassInfo& pass : kPasses) {
    if (!list.empty()) list += ", ";
    list += pass.name;
  }
  return list;
}

}  // namespace kse
