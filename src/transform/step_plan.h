// The step-plan pass: a checked chart -> its StepPlan (model/step_plan.h), the one place where the
// step's exits, entries, candidates and completion tests are derived (docs/semantics.md).
#pragma once

#include "model/statechart.h"
#include "model/step_plan.h"

namespace kse {

/// The plan of `chart`, which must have passed the verifier. Pure: reads only the chart's tree,
/// its transitions and their bound expressions (which have an event, which a guard).
StepPlan PlanSteps(const Statechart& chart);

/// Rule 8's "guarded": a guard, or a message trigger that tests its sender, receiver or content.
bool IsGuarded(const Transition& transition);
/// Whether a transition waits for an event (or a message).
bool HasEvent(const Transition& transition);

}  // namespace kse
