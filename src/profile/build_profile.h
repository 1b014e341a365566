// The profile `kse build` generates for, from the one the pipeline's checks loaded (a profile is read once).
#pragma once

#include <optional>
#include <string>

#include "model/diagnostics.h"
#include "model/profile.h"
#include "model/source_files.h"
#include "model/statechart.h"
#include "parse/profile_loader.h"

namespace kse {

/// The profile `kse build` generates for: `framework`, else the chart's `framework:`, else console.
/// `checked` is what the pipeline's load-profile pass loaded for the same names (profile/check
/// rule: the framework the expressions were typed against); it is used as it is instead of being
/// read again, and only the console profile is loaded when `checked` is empty. Console for a model
/// written for another framework is the console profile mocking that one (profile/framework_mock.h);
/// a model with C++ of its own (an activity bound with `call:`) keeps the framework's real types,
/// headers and sources.
std::optional<Profile> LoadBuildProfile(const Statechart& chart, const std::string& framework,
                                        std::optional<Profile> checked, const ProfileSearchPath& path,
                                        SourceFiles& sources, DiagnosticSink& sink);

}  // namespace kse
