// LoadBuildProfile: the checked profile reused, or the console one, mocking a model's own framework.
#include "profile/build_profile.h"

#include <algorithm>
#include <utility>

#include "profile/framework_mock.h"
#include "profile/profile_search.h"

namespace kse {

std::optional<Profile> LoadBuildProfile(const Statechart& chart, const std::string& framework,
                                        std::optional<Profile> checked, const ProfileSearchPath& path,
                                        SourceFiles& sources, DiagnosticSink& sink) {
  const std::string name = !framework.empty() ? framework : (!chart.framework.empty() ? chart.framework : "console");
  const bool mocked = name == "console" && !chart.framework.empty() && chart.framework != "console";
  // The checks loaded `name`'s profile, or, when mocking, the mocked framework's; nothing only when
  // no framework was named at all, which builds for the console.
  if (!mocked && checked) return checked;
  std::optional<Profile> console = LoadNamedProfile("console", path, SourceRange{"kse", {}, {}}, sources, sink);
  if (!mocked || !console) return console;
  if (!checked) checked = LoadNamedProfile(chart.framework, path, SourceRange{"kse", {}, {}}, sources, sink);
  if (!checked) return std::nullopt;
  MockOptions options;
  options.model = chart.name;
  options.real_types = std::any_of(chart.activities.begin(), chart.activities.end(),
                                   [](const ActivityBinding& b) { return b.kind == ActivityBinding::Kind::kUser; });
  return MockFramework(*checked, *console, options);
}

}  // namespace kse
