// RunPasses: the registry's pipeline, one pass after another, with the verifier between them.
#include "transform/pass_manager.h"

#include <cstdio>
#include <cstdlib>
#include <string>

#include "model/statechart_verifier.h"

namespace kse {

PassPipeline RegistryPipeline(const InputPasses& inputs) {
  PassPipeline pipeline;
  for (const PassInfo& info : kPasses) {
    PassFn run = info.run;
    for (const auto& [name, input] : inputs) {
      if (run == nullptr && name == info.name) run = input;
    }
    if (run == nullptr) {
      std::fprintf(stderr, "kse: internal error: pass '%.*s' has no implementation\n",
                   static_cast<int>(info.name.size()), info.name.data());
      std::abort();
    }
    pipeline.push_back({info.name, run});
  }
  return pipeline;
}

namespace {

/// The verifier's errors on `chart` as internal errors of `pass`; false when it found any. Its
/// warnings are left out: they are about the user's model and were reported after Gaia.
bool VerifyAfter(std::string_view pass, const Statechart& chart, DiagnosticSink& sink) {
  DiagnosticSink scratch;
  if (VerifyStatechart(chart, scratch)) return true;
  for (Diagnostic d : scratch.diagnostics()) {
    if (d.severity != Severity::kError) continue;
    d.message = "internal error: the statechart is invalid after pass '" + std::string(pass) + "': " + d.message;
    sink.Report(d);
  }
  return false;
}

}  // namespace

bool RunPasses(const PassPipeline& passes, PipelineState& state, DiagnosticSink& sink, const PassOptions& options) {
  for (const Pass& pass : passes) {
    // A pass that stops the pipeline has reported why; the verifier would only add to it.
    const bool go_on = pass.run(state, sink) &&
                       (!options.verify_each || !state.chart || VerifyAfter(pass.name, *state.chart, sink));
    if (options.after_pass) options.after_pass(pass.name, state);
    if (!go_on) return false;
  }
  return true;
}

}  // namespace kse
