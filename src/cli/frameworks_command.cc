// `kse frameworks`: the framework profiles kse can find, one line each.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/pipeline.h"
#include "profile/profile_search.h"

namespace kse {

CommandRunner SetupFrameworksCommand(CLI::App& command) {
  auto dirs = std::make_shared<std::vector<std::string>>();
  command.add_option("--profile-path", *dirs, "a folder holding NAME/profile.yaml (repeatable)");
  return [dirs]() {
    const ProfileSearchPath path = DefaultProfileSearchPath(*dirs);
    std::vector<std::pair<std::string, std::string>> found = ListProfileFiles(path);
    bool has_console = false;
    for (const auto& [name, file] : found) has_console |= name == "console";
    if (!has_console) found.insert(found.begin(), {"console", ""});
    size_t width = 0;
    for (const auto& [name, file] : found) width = std::max(width, name.size());
    DiagnosticSink sink;
    SourceFiles sources;
    for (const auto& [name, file] : found) {
      std::optional<Profile> p = LoadNamedProfile(
          name, ProfileSearchPath{file.empty() ? std::vector<std::string>{} : path.dirs}, {}, sources, sink);
      const std::string description = p ? p->description : "(invalid profile: run `kse build` for the errors)";
      std::printf("%-*s  %s\n", static_cast<int>(width), name.c_str(), description.c_str());
    }
    return 0;
  };
}

}  // namespace kse
