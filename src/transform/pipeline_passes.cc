// The pipeline's model passes: Gaia, bind-annotations, check-types, check-behavior over PipelineState.
#include "transform/pipeline_passes.h"

#include <utility>

#include "model/statechart_verifier.h"
#include "transform/bind_annotations.h"
#include "transform/check_behavior.h"
#include "transform/check_types.h"
#include "transform/gaia_pass.h"
#include "transform/step_plan.h"

namespace kse {

bool RunGaiaStep(PipelineState& state, DiagnosticSink& sink) {
  state.chart = RunGaiaPass(state.ast, sink);
  if (!state.chart) return false;
  // A chart Gaia built wrong is a bug (the fuzzers look for one): the later passes may not rely on it.
  return VerifyStatechart(*state.chart, sink);
}

bool RunBindAnnotationsStep(PipelineState& state, DiagnosticSink& sink) {
  if (!state.chart) return false;
  const Annotations none;
  std::optional<Statechart> bound = BindAnnotations(*state.chart, state.annotations ? *state.annotations : none, sink);
  if (!bound) return false;
  state.chart = std::move(bound);
  return true;
}

bool RunCheckTypesStep(PipelineState& state, DiagnosticSink& sink) {
  if (!state.chart) return false;
  CheckTypes(*state.chart, state.profile ? &*state.profile : nullptr, sink);
  return true;
}

bool RunCheckBehaviorStep(PipelineState& state, DiagnosticSink& sink) {
  if (!state.chart) return false;
  if (sink.error_count() == state.errors_before_annotations) CheckBehavior(*state.chart, sink);
  return true;
}

bool RunStepPlanStep(PipelineState& state, DiagnosticSink& sink) {
  if (!state.chart) return false;
  if (sink.error_count() == state.errors_before_annotations) state.chart->step_plan = PlanSteps(*state.chart);
  return true;
}

}  // namespace kse
