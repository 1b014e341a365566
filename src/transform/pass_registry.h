// Every model-to-model pass, with a name and a one-line summary, in one table (`kse passes` prints it).
#pragma once

#include <string_view>

namespace kse {

struct PassInfo {
  std::string_view name;
  std::string_view summary;
};

/// The passes in pipeline order.
inline constexpr PassInfo kPasses[] = {
    {"gaia", "expand liveness formulas into a statechart with the Gaia operator templates"},
    {"bind-annotations", "bind NAME.kse.yaml to the statechart: transition expressions, variables, events, activities"},
    {"check-types", "type every transition expression against the model variables and the framework profile"},
    {"check-behavior", "warn about stalling choices, dead branches, spinning loops, false guards, unreachable states"},
};

}  // namespace kse
