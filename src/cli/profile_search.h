// Where `kse build` and `kse frameworks` find framework profiles and the kse CMake package.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "model/diagnostics.h"
#include "model/profile.h"
#include "model/source_files.h"
#include "parse/profile_loader.h"

namespace kse {

/// `--profile-path` dirs first, then the installed share/kse/frameworks beside the kse executable
/// when kse runs installed, else the frameworks/ folder of the source tree kse was built from.
ProfileSearchPath DefaultProfileSearchPath(const std::vector<std::string>& extra_dirs);

/// The text of a profile compiled into kse (the console profile), or nullptr.
const char* EmbeddedProfile(const std::string& name);

/// Finds and reads profile `name`: from the search path, else the embedded copy. Adds its text to
/// `sources`; reports an unknown name with the known ones (and "did you mean").
std::optional<Profile> LoadNamedProfile(const std::string& name, const ProfileSearchPath& path,
                                        SourceFiles& sources, DiagnosticSink& sink);

/// Where `kse check` looks for frameworks/NAME/profile.yaml: the installed share/kse/frameworks
/// beside the kse executable, then the frameworks/ folder of the source tree kse was built from.
std::vector<std::string> CheckProfileDirs();

/// Reads the profile of framework `name` from `profile_dirs`, then CheckProfileDirs() (reporting at
/// `where` when there is none).
std::optional<Profile> LoadFrameworkProfile(const std::string& name, const SourceRange& where, SourceFiles& sources,
                                            DiagnosticSink& sink, const std::vector<std::string>& profile_dirs = {});

/// The folder of the kse CMake package generated projects use (kseConfig.cmake): the installed
/// <prefix>/lib/cmake/kse when kse runs installed, else the build tree kse was built in.
std::string KsePackageDir();

}  // namespace kse
