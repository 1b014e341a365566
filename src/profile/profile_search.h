// The one way kse finds and reads a framework profile: one search path, one loader, the embedded console profile.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "model/diagnostics.h"
#include "model/profile.h"
#include "model/source_files.h"
#include "model/source_location.h"
#include "parse/profile_loader.h"

namespace kse {

/// <prefix> when this kse runs as <prefix>/bin/kse next to an installed share/kse/frameworks, else "".
std::string InstalledPrefix();

/// `--profile-path` dirs first, then the installed share/kse/frameworks beside the kse executable
/// when kse runs installed, else the frameworks/ folder of the source tree kse was built from.
ProfileSearchPath DefaultProfileSearchPath(const std::vector<std::string>& extra_dirs);

/// The text of a profile compiled into kse (the console profile), or nullptr.
const char* EmbeddedProfile(const std::string& name);

/// Parses the embedded profile `name` (nullopt, no diagnostic, when there is none), its glue
/// templates read from the embedded copies; `display` names it in diagnostics.
std::optional<Profile> ParseEmbeddedProfile(const std::string& name, const std::string& display, DiagnosticSink& sink);

/// Finds and reads profile `name`: from the search path, else the embedded copy. Adds its text to
/// `sources`. An unknown name is reported at `where` (the `framework:` that named it, or the
/// command line), with "did you mean" and a note listing the known frameworks.
std::optional<Profile> LoadNamedProfile(const std::string& name, const ProfileSearchPath& path,
                                        const SourceRange& where, SourceFiles& sources, DiagnosticSink& sink);

}  // namespace kse
