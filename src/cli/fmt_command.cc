// `kse fmt [--check] FILE...`: rewrites `.live` and `.kse.yaml` files in their canonical layout.
#include <CLI/CLI.hpp>

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <system_error>
#include <vector>

#include "cli/commands.h"
#include "cli/fmt_file.h"
#include "cli/pipeline.h"
#include "format/line_diff.h"
#include "parse/file_reader.h"

namespace kse {
namespace {

namespace fs = std::filesystem;

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

/// Writes `text` to `path` through a temporary file in the same folder, fsync and rename, keeping
/// the old file's permissions: a crash leaves the old or the new file, never half of one.
bool WriteAtomically(const std::string& path, const std::string& text, std::string& error) {
  const fs::path target(path);
  const std::string dir = target.has_parent_path() ? target.parent_path().string() : ".";
  std::string temp = dir + "/." + target.filename().string() + ".XXXXXX";
  std::vector<char> name(temp.begin(), temp.end());
  name.push_back('\0');
  const int fd = mkstemp(name.data());
  if (fd < 0) {
    error = std::string("cannot create a temporary file: ") + std::strerror(errno);
    return false;
  }
  temp = name.data();
  bool ok = true;
  for (size_t written = 0; ok && written < text.size();) {
    const ssize_t n = write(fd, text.data() + written, text.size() - written);
    if (n < 0 && errno == EINTR) continue;
    ok = n >= 0;
    if (ok) written += static_cast<size_t>(n);
  }
  ok = ok && fsync(fd) == 0;
  ok = close(fd) == 0 && ok;
  std::error_code ec;
  if (ok) fs::permissions(temp, fs::status(target, ec).permissions(), ec);
  ok = ok && std::rename(temp.c_str(), path.c_str()) == 0;
  if (!ok) {
    error = std::string("cannot write the file: ") + std::strerror(errno);
    unlink(temp.c_str());
  }
  return ok;
}

/// FILE arguments: files as given; a folder stands for its `.live` and `.kse.yaml` files.
std::vector<std::string> ExpandArguments(const std::vector<std::string>& arguments) {
  std::vector<std::string> files;
  for (const std::string& argument : arguments) {
    std::error_code ec;
    if (!fs::is_directory(argument, ec)) {
      files.push_back(argument);
      continue;
    }
    std::vector<std::string> found;
    for (fs::directory_iterator it(argument, ec), end; !ec && it != end; it.increment(ec)) {
      const std::string name = it->path().filename().string();
      if ((EndsWith(name, ".live") || EndsWith(name, ".kse.yaml")) && it->is_regular_file(ec)) {
        found.push_back((fs::path(argument) / name).string());
      }
    }
    std::sort(found.begin(), found.end());
    files.insert(files.end(), found.begin(), found.end());
  }
  return files;
}

/// Formats one file: appends to `report` what changed (or would), reports errors to `sink`.
void Format(const std::string& path, bool check, SourceFiles& sources, DiagnosticSink& sink, int& changed,
            std::string& report) {
  if (!EndsWith(path, ".live") && !EndsWith(path, ".kse.yaml")) {
    sink.Error(SourceRange{path, {}, {}}, "kse fmt formats .live and .kse.yaml files, found '" + path + "'");
    return;
  }
  std::optional<std::string> text = ReadTextFile(path, path, sink);
  if (!text) return;
  sources.Add(path, *text);
  std::optional<std::string> formatted = FormatFileText(path, *text, sources, sink);
  if (!formatted || *formatted == *text) return;
  if (check) {
    ++changed;
    report += "would reformat " + path + "\n" + UnifiedDiff(*text, *formatted, path, path + " (formatted)");
    return;
  }
  std::string error;
  if (!WriteAtomically(path, *formatted, error)) {
    sink.Error(SourceRange{path, {}, {}}, error);
    return;
  }
  ++changed;
  report += "reformatted " + path + "\n";
}

}  // namespace

CommandRunner SetupFmtCommand(CLI::App& command) {
  struct Options {
    std::vector<std::string> files;
    bool check = false;
  };
  auto options = std::make_shared<Options>();
  command.add_option("FILE", options->files, "a .live or .kse.yaml file, or a folder (its .live and .kse.yaml files)")
      ->required();
  command.add_flag("--check", options->check,
                   "change nothing: list the files that are not formatted with a diff, exit 1 if there is one");
  return [options]() {
    DiagnosticSink sink;
    SourceFiles sources;
    const std::vector<std::string> files = ExpandArguments(options->files);
    int changed = 0;
    int failed = 0;
    std::string report;
    for (const std::string& path : files) {
      const int errors_before = sink.error_count();
      Format(path, options->check, sources, sink, changed, report);
      if (sink.error_count() > errors_before) ++failed;
    }
    std::fwrite(report.data(), 1, report.size(), stdout);
    if (!sink.diagnostics().empty()) PrintDiagnostics(sink, sources, false);
    const std::string count = std::to_string(changed) + " of " + std::to_string(files.size()) + " file" +
                              (files.size() == 1 ? "" : "s");
    std::cerr << (options->check ? "kse fmt --check: " + count + " would be reformatted" : "kse fmt: " + count +
                                                                                                    " reformatted")
              << (failed > 0 ? ", " + std::to_string(failed) + " left as they are (errors)" : "") << "\n";
    return failed > 0 || (options->check && changed > 0) ? 1 : 0;
  };
}

}  // namespace kse
