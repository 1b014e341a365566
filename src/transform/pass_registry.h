// Every pipeline pass, with a name, a one-line summary and its run function, in one table in pipeline order.
#pragma once

#include <string_view>

#include "model/diagnostics.h"
#include "transform/pipeline_passes.h"
#include "transform/pipeline_state.h"

namespace kse {

/// Runs one pass over the state; false stops the pipeline (the pass reported why, or there is
/// nothing for the next passes to work on).
using PassFn = bool (*)(PipelineState& state, DiagnosticSink& sink);

struct PassInfo {
  std::string_view name;
  std::string_view summary;
  /// nullptr for an input pass (reading files and profiles): the driver supplies it by name, so this
  /// layer stays free of file I/O and of the parsers (cli/pipeline.cc).
  PassFn run;
};

/// The passes in pipeline order (the order in which their diagnostics are reported).
inline constexpr PassInfo kPasses[] = {
    {"parse", "parse NAME.live into formulas (input pass)", nullptr},
    {"gaia", "expand liveness formulas into a statechart with the Gaia operator templates", &RunGaiaStep},
    {"load-annotations", "read NAME.kse.yaml beside the .live file, or warn about a misnamed one (input pass)",
     nullptr},
    {"bind-annotations", "bind NAME.kse.yaml to the statechart: transition expressions, variables, events, activities",
     &RunBindAnnotationsStep},
    {"load-profile", "load the profile of the framework the expressions are typed against (input pass)", nullptr},
    {"check-types", "type every transition expression against the model variables and the framework profile",
     &RunCheckTypesStep},
    {"check-behavior", "warn about stalling choices, dead branches, spinning loops, false guards, unreachable states",
     &RunCheckBehaviorStep},
    {"step-plan", "plan each step of a checked chart: exits, entries, candidates, completion tests (model/step_plan.h)",
     &RunStepPlanStep},
};

/// The row named `name`, or nullptr.
const PassInfo* FindPass(std::string_view name);

/// "parse, gaia, ..." in pipeline order (for messages that list the passes).
std::string PassNameList();

}  // namespace kse
