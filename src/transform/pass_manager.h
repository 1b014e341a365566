// The pass manager: runs the registry's passes in order over one PipelineState, verifying between them.
//
//   PassPipeline passes = RegistryPipeline(inputs);    // kPasses, input rows filled by the driver
//   RunPasses(passes, state, sink, options);
//
// A pass returning false stops the pipeline: later passes would only repeat its errors'
// consequences. With options.verify_each (on in debug and test builds: KSE_VERIFY_EACH_PASS) the
// statechart verifier runs after every pass that leaves a chart, so a broken invariant is reported
// at the pass that broke it, as an internal error, and stops the pipeline.
#pragma once

#include <functional>
#include <string_view>
#include <utility>
#include <vector>

#include "model/diagnostics.h"
#include "transform/pass_registry.h"
#include "transform/pipeline_state.h"

namespace kse {

#ifdef KSE_VERIFY_EACH_PASS
inline constexpr bool kVerifyEachPassDefault = true;
#else
inline constexpr bool kVerifyEachPassDefault = false;
#endif

/// A registry row with its implementation.
struct Pass {
  std::string_view name;
  PassFn run = nullptr;
};
using PassPipeline = std::vector<Pass>;

/// The implementations of the input passes (rows of kPasses whose `run` is nullptr), by name.
using InputPasses = std::vector<std::pair<std::string_view, PassFn>>;

/// kPasses in order, each input row taking its function from `inputs`. A row with neither is a
/// programming error: it aborts with its name (the pipeline tests cover every row).
PassPipeline RegistryPipeline(const InputPasses& inputs);

struct PassOptions {
  bool verify_each = kVerifyEachPassDefault;
  /// Called after each pass that ran (whether or not it stopped the pipeline): `--dump-after`.
  std::function<void(std::string_view pass, const PipelineState& state)> after_pass;
};

/// Runs `passes` in order over `state` until one returns false; returns true when all ran.
bool RunPasses(const PassPipeline& passes, PipelineState& state, DiagnosticSink& sink,
               const PassOptions& options = {});

}  // namespace kse
