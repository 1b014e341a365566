// The model passes of the pipeline under one signature: each adapts one transform to PipelineState.
#pragma once

#include "model/diagnostics.h"
#include "transform/pipeline_state.h"

namespace kse {

/// Gaia on state.ast, then the verifier (always: its warnings are the user's); false when there is no valid chart.
bool RunGaiaStep(PipelineState& state, DiagnosticSink& sink);

/// Binds state.annotations to state.chart; false (chart left unbound) when there is nothing to bind to.
bool RunBindAnnotationsStep(PipelineState& state, DiagnosticSink& sink);

/// Types the chart's expressions against state.profile (none: the model's own names only).
bool RunCheckTypesStep(PipelineState& state, DiagnosticSink& sink);

/// The behavior warnings, only when the annotations added no error (they would repeat its consequences).
bool RunCheckBehaviorStep(PipelineState& state, DiagnosticSink& sink);

/// Fills chart.step_plan (the one semantics both engines execute), only for a model the
/// annotations added no error to: the plan is made from a checked model only.
bool RunStepPlanStep(PipelineState& state, DiagnosticSink& sink);

}  // namespace kse
