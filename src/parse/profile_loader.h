// Reads and validates a framework profile (frameworks/NAME/profile.yaml, docs/profiles.md).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "model/diagnostics.h"
#include "model/profile.h"

namespace YAML {
class Node;
}  // namespace YAML

namespace kse {

/// The placeholders a glue template may use (docs/profiles.md), sorted.
const std::vector<std::string>& GluePlaceholders();

/// Reads a file a profile names beside itself (a glue `template:`), by its path relative to the
/// profile's folder: the text, or nullopt when there is none.
using ProfileFileReader = std::function<std::optional<std::string>(const std::string& relative_path)>;

/// Parses profile text. `display_name` names the file in diagnostics; `dir` is the framework
/// folder recorded in the result ("" for an embedded profile). Glue templates are read with
/// `read_file`, by default from `dir` (none for an embedded profile without a reader). Reports
/// every problem with file:line:col and returns nullopt when there was an error.
std::optional<Profile> ParseProfile(const std::string& text, const std::string& display_name,
                                    const std::string& dir, DiagnosticSink& sink,
                                    const ProfileFileReader& read_file = {});

/// A model's `types:` section (docs/annotations.md): the profile schema plus `header`, with a
/// qualified `cpp` name. Type names inside members and methods are left to check-types.
std::vector<ProfileType> ReadModelTypes(const YAML::Node& node, const std::string& file, DiagnosticSink& sink);

/// Reads and parses `path`; `dir` is the folder holding it.
std::optional<Profile> LoadProfileFile(const std::string& path, const std::string& display_name,
                                       DiagnosticSink& sink);

/// Where profiles are looked up, in order: each DIR holds NAME/profile.yaml.
struct ProfileSearchPath {
  std::vector<std::string> dirs;
};

/// The profile.yaml of framework `name` in the first dir that has one, or "".
std::string FindProfileFile(const std::string& name, const ProfileSearchPath& path);

/// Every framework name found on the path (first occurrence wins), sorted, with its file.
std::vector<std::pair<std::string, std::string>> ListProfileFiles(const ProfileSearchPath& path);

}  // namespace kse
