// Profile lookup: --profile-path, installed or source-tree frameworks, the embedded console profile.
#include "profile/profile_search.h"

#include <filesystem>
#include <system_error>

#include "model/suggest.h"
#include "parse/file_reader.h"

namespace kse {
namespace fs = std::filesystem;

// embedded_profiles.cc, generated at build time from frameworks/console/.
extern const char kEmbeddedConsoleProfile[];
extern const char kEmbeddedConsoleMainTemplate[];

std::string InstalledPrefix() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return "";
  const fs::path prefix = exe.parent_path().parent_path();
  if (fs::is_directory(prefix / "share" / "kse" / "frameworks", ec)) return prefix.string();
  return "";
}

ProfileSearchPath DefaultProfileSearchPath(const std::vector<std::string>& extra_dirs) {
  ProfileSearchPath path{extra_dirs};
  const std::string prefix = InstalledPrefix();
  path.dirs.push_back(prefix.empty() ? std::string(KSE_SOURCE_DIR) + "/frameworks" : prefix + "/share/kse/frameworks");
  return path;
}

const char* EmbeddedProfile(const std::string& name) { return name == "console" ? kEmbeddedConsoleProfile : nullptr; }

std::optional<Profile> ParseEmbeddedProfile(const std::string& name, const std::string& display, DiagnosticSink& sink) {
  const char* text = EmbeddedProfile(name);
  if (text == nullptr) return std::nullopt;
  const ProfileFileReader read_embedded = [&name](const std::string& relative) -> std::optional<std::string> {
    if (name == "console" && relative == "console_main.cc.in") return std::string(kEmbeddedConsoleMainTemplate);
    return std::nullopt;
  };
  return ParseProfile(text, display, "", sink, read_embedded);
}

std::optional<Profile> LoadNamedProfile(const std::string& name, const ProfileSearchPath& path,
                                        const SourceRange& where, SourceFiles& sources, DiagnosticSink& sink) {
  const std::string file = FindProfileFile(name, path);
  if (!file.empty()) {
    const std::string display = fs::path(file).lexically_normal().string();
    std::optional<std::string> text = ReadTextFile(file, display, sink);
    if (!text) return std::nullopt;
    sources.Add(display, *text);
    return ParseProfile(*text, display, fs::path(file).parent_path().string(), sink);
  }
  if (const char* embedded = EmbeddedProfile(name)) {
    const std::string display = "<embedded>/" + name + "/profile.yaml";
    sources.Add(display, embedded);
    return ParseEmbeddedProfile(name, display, sink);
  }
  std::vector<std::string> known;
  for (const auto& [n, f] : ListProfileFiles(path)) known.push_back(n);
  if (EmbeddedProfile("console") != nullptr && FindProfileFile("console", path).empty()) known.push_back("console");
  std::string list;
  for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
  Diagnostic d{Severity::kError, where, "unknown framework '" + name + "'" + DidYouMean(name, known), {}};
  d.notes.push_back(Diagnostic{Severity::kNote, SourceRange{}, "known frameworks: " + list, {}});
  sink.Report(d);
  return std::nullopt;
}

}  // namespace kse
