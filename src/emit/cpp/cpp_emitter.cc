// CppEmitter: plans the behavior, then prints every file of the output folder into memory.
#include "emit/cpp/cpp_emitter.h"

#include <string>
#include <vector>

#include "emit/cpp/cpp_model.h"
#include "emit/printer.h"
#include "transform/step_plan.h"

namespace kse {
namespace {

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

class CppEmitter final : public Emitter {
 public:
  bool Generate(const Statechart& checked, const Profile& framework, OutputContext& out,
                DiagnosticSink& sink) const override {
    // Both engines' tables print the step plan; a chart that did not come through the annotation
    // stage (built by hand, or by a harness) gets it here, from the same pass.
    Statechart planned;
    if (checked.step_plan.empty() && !checked.states.empty()) {
      planned = checked;
      planned.step_plan = PlanSteps(checked);
    }
    const Statechart& chart = planned.states.empty() ? checked : planned;
    // The model's own types (`types:` in its .kse.yaml) join the profile's for this behavior.
    Profile profile = framework;
    profile.types.insert(profile.types.end(), chart.types.begin(), chart.types.end());
    const Namer namer(profile);
    cpp::Plan plan;
    if (!cpp::BuildPlan(chart, profile, namer, plan, sink)) return false;

    std::vector<std::string> library_sources = {plan.behavior_source};
    bool ok = out.Write(plan.behavior_header, cpp::PrintBehaviorHeader(chart, profile, plan)) &&
              out.Write(plan.behavior_source, cpp::PrintBehaviorSource(chart, profile, plan)) &&
              out.Write(plan.activities_header, cpp::PrintActivitiesHeader(profile, plan));

    const Printer::Vars glue_vars = {{"model", plan.model},
                                     {"namespace", plan.model},
                                     {"behavior", plan.model + "::Behavior"},
                                     {"blackboard", plan.model + "::Blackboard"},
                                     {"behavior_header", plan.behavior_header}};
    for (const ProfileGlueFile& g : profile.glue.files) {
      std::string text;
      std::string missing;
      if (!ExpandTemplate(g.text, glue_vars, &text, &missing)) {
        sink.Error(g.origin, "unknown glue placeholder '$" + missing + "$'");
        return false;
      }
      if (out.files().count(g.path) != 0 || !out.Write(g.path, text)) {
        sink.Error(g.origin, "glue file '" + g.path + "' clashes with a generated file or leaves the output folder");
        return false;
      }
      bool host_source = false;
      if (profile.build.host) {
        for (const std::string& s : profile.build.host->sources) host_source |= s == g.path;
      }
      const bool compiled = EndsWith(g.path, profile.naming.source_suffix) || EndsWith(g.path, ".cc") ||
                            EndsWith(g.path, ".cpp") || EndsWith(g.path, ".cxx");
      if (compiled && !host_source) library_sources.push_back(g.path);
    }

    for (const cpp::ActivityPlan& a : plan.activities) {
      if (a.kind != cpp::ActivityPlan::Kind::kSkeleton) continue;
      const std::string path = "activities/" + namer.SourceFile(plan.model + "_" + a.name);
      ok = ok && out.Write(path, cpp::PrintSkeleton(plan, a));
      out.MarkUserOwned(path);
      library_sources.push_back(path);
    }
    ok = ok && out.Write("CMakeLists.txt", cpp::PrintCMakeLists(profile, plan, library_sources));
    if (!ok) sink.Error(chart.states.empty() ? SourceRange{} : chart.states[0].origin, "cannot name a generated file");
    return ok;
  }
};

}  // namespace

std::unique_ptr<Emitter> NewCppEmitter() { return std::make_unique<CppEmitter>(); }

}  // namespace kse
