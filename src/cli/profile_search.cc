// Profile lookup: --profile-path, installed or source-tree frameworks, the embedded console profile.
#include "cli/profile_search.h"

#include <filesystem>
#include <system_error>

#include "model/cpp_names.h"
#include "model/suggest.h"
#include "parse/file_reader.h"

namespace kse {
namespace fs = std::filesystem;

extern const char kEmbeddedConsoleProfile[];  // embedded_profiles.cc, generated at build time

namespace {

/// <prefix> when this kse runs as <prefix>/bin/kse next to an installed share/kse, else "".
std::string InstalledPrefix() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return "";
  const fs::path prefix = exe.parent_path().parent_path();
  if (fs::is_directory(prefix / "share" / "kse" / "frameworks", ec)) return prefix.string();
  return "";
}

}  // namespace

ProfileSearchPath DefaultProfileSearchPath(const std::vector<std::string>& extra_dirs) {
  ProfileSearchPath path{extra_dirs};
  const std::string prefix = InstalledPrefix();
  path.dirs.push_back(prefix.empty() ? std::string(KSE_SOURCE_DIR) + "/frameworks" : prefix + "/share/kse/frameworks");
  return path;
}

const char* EmbeddedProfile(const std::string& name) { return name == "console" ? kEmbeddedConsoleProfile : nullptr; }

std::optional<Profile> LoadNamedProfile(const std::string& name, const ProfileSearchPath& path,
                                        SourceFiles& sources, DiagnosticSink& sink) {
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
    return ParseProfile(embedded, display, "", sink);
  }
  std::vector<std::string> known;
  for (const auto& [n, f] : ListProfileFiles(path)) known.push_back(n);
  if (EmbeddedProfile("console") != nullptr && FindProfileFile("console", path).empty()) known.push_back("console");
  std::string message = "unknown framework '" + name + "'";
  const std::string hint = ClosestName(name, known);
  if (!hint.empty()) message += "; did you mean '" + hint + "'?";
  std::string list;
  for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
  Diagnostic d{Severity::kError, SourceRange{}, message, {}};
  d.notes.push_back(Diagnostic{Severity::kNote, SourceRange{}, "known frameworks: " + list, {}});
  sink.Report(d);
  return std::nullopt;
}

std::vector<std::string> CheckProfileDirs() {
  std::vector<std::string> dirs;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "kse" / "frameworks";
    if (fs::is_directory(installed, ec)) dirs.push_back(installed.string());
  }
  dirs.push_back(std::string(KSE_SOURCE_DIR) + "/frameworks");
  return dirs;
}

std::optional<Profile> LoadFrameworkProfile(const std::string& name, const SourceRange& where, SourceFiles& sources,
                                            DiagnosticSink& sink, const std::vector<std::string>& profile_dirs) {
  ProfileSearchPath path{profile_dirs};
  for (const std::string& dir : CheckProfileDirs()) path.dirs.push_back(dir);
  const std::string file = FindProfileFile(name, path);
  // The console profile is compiled into `kse build` and declares no names: type without it.
  if (file.empty() && name == "console") return Profile{};
  if (file.empty()) {
    std::vector<std::string> known;
    for (const auto& [framework, profile_file] : ListProfileFiles(path)) known.push_back(framework);
    sink.Error(where, "unknown framework '" + name + "'" + DidYouMean(name, known) +
                          (known.empty() ? "" : " (known: " + QuotedList(known) + ")"));
    return std::nullopt;
  }
  std::optional<std::string> text = ReadTextFile(file, file, sink);
  if (!text) return std::nullopt;
  sources.Add(file, *text);
  return ParseProfile(*text, file, fs::path(file).parent_path().string(), sink);
}

std::string KsePackageDir() {
  const std::string prefix = InstalledPrefix();
  if (!prefix.empty()) return prefix + "/lib/cmake/kse";
  return KSE_BINARY_DIR;
}

}  // namespace kse
