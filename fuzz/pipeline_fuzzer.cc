// Fuzz target: the whole `kse check` pipeline, then the C++ and DOT emitters, on one (formula, annotations) pair.
//
// Input: the `.live` text, a line `%%`, then the `.kse.yaml` text (no `%%` line: no annotations).
// The expressions are typed against the framework the annotations name when it is bundled
// (read once from frameworks/), else without a profile; a clean model is emitted for that
// framework (console when none) into memory.
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>

#include "emit/emitter_registry.h"
#include "emit/output_context.h"
#include "fuzz/fuzz_checks.h"
#include "model/statechart_verifier.h"
#include "parse/annotations_loader.h"
#include "parse/liveness_parser.h"
#include "parse/profile_loader.h"
#include "profile/profile_search.h"
#include "transform/bind_annotations.h"
#include "transform/check_behavior.h"
#include "transform/check_types.h"
#include "transform/gaia_pass.h"
#include "transform/step_plan.h"

namespace {

/// The bundled profiles by name, read once.
const std::map<std::string, kse::Profile>& Profiles() {
  static const std::map<std::string, kse::Profile> profiles = [] {
    std::map<std::string, kse::Profile> out;
    const kse::ProfileSearchPath path{{std::string(KSE_SOURCE_DIR) + "/frameworks"}};
    for (const auto& [name, file] : kse::ListProfileFiles(path)) {
      kse::DiagnosticSink sink;
      if (std::optional<kse::Profile> p = kse::LoadProfileFile(file, file, sink)) out.emplace(name, std::move(*p));
    }
    if (out.count("console") == 0) {
      kse::DiagnosticSink sink;
      if (std::optional<kse::Profile> p = kse::ParseEmbeddedProfile("console", "console", sink)) {
        out.emplace("console", std::move(*p));
      }
    }
    return out;
  }();
  return profiles;
}

void Emit(const kse::Statechart& chart, const kse::Profile& profile) {
  for (const kse::EmitterInfo& info : kse::Emitters()) {
    kse::OutputContext out;
    kse::DiagnosticSink sink;
    (void)info.factory()->Generate(chart, profile, out, sink);
    for (const auto& [path, text] : out.files()) {
      if (!kse::OutputContext::IsSafeRelativePath(path)) kse::fuzz::Fail("emitter wrote '" + path + "'");
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const std::string separator = "\n%%\n";
  const size_t split = input.find(separator);
  const std::string live = input.substr(0, split);
  const std::string yaml = split == std::string::npos ? "" : input.substr(split + separator.size());

  kse::DiagnosticSink sink;
  const kse::LivenessAst ast = kse::ParseLiveness(live, "fuzz.live", sink);
  if (sink.has_errors()) return 0;
  std::optional<kse::Statechart> chart = kse::RunGaiaPass(ast, sink);
  if (!chart) return 0;
  if (!kse::VerifyStatechart(*chart, sink)) kse::fuzz::Fail("the Gaia pass built an invalid chart");
  std::optional<kse::Annotations> annotations = kse::LoadAnnotations(yaml, "fuzz.kse.yaml", sink);
  if (!annotations) return 0;
  const int errors_before = sink.error_count();
  std::optional<kse::Statechart> bound = kse::BindAnnotations(*chart, *annotations, sink);
  if (!bound) return 0;
  const auto& profiles = Profiles();
  const auto profile = profiles.find(annotations->framework.empty() ? "console" : annotations->framework);
  kse::CheckTypes(*bound, profile == profiles.end() ? nullptr : &profile->second, sink);
  if (sink.error_count() == errors_before) kse::CheckBehavior(*bound, sink);
  // As the pipeline's step-plan pass: the C++ emitter executes the plan of a checked model.
  if (sink.error_count() == errors_before) bound->step_plan = kse::PlanSteps(*bound);
  kse::fuzz::CheckDiagnostics(sink, "fuzz.kse.yaml", yaml);
  kse::fuzz::CheckDiagnostics(sink, "fuzz.live", live);
  if (!sink.has_errors() && profile != profiles.end()) Emit(*bound, profile->second);
  return 0;
}
