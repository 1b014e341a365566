// GitShow: posix_spawnp("git", ...) with its stdout on a pipe; RunPipelineAtRevision: the pipeline on that text.
#include "cli/diff_git.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>
#include <vector>


extern char** environ;

namespace kse {
namespace fs = std::filesystem;

namespace {

/// Runs `git -C FOLDER ARGS...` without a shell; its stdout, or nullopt when git fails (its own
/// message on stderr unless `quiet`).
std::optional<std::string> RunGit(const std::string& folder, std::vector<std::string> args, bool quiet) {
  int fds[2];
  if (pipe(fds) != 0) return std::nullopt;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  posix_spawn_file_actions_addclose(&actions, fds[1]);
  if (quiet) posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  args.insert(args.begin(), {"git", "-C", folder.empty() ? "." : folder});
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, "git", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(fds[1]);
  if (spawned != 0) {
    close(fds[0]);
    if (!quiet) std::fprintf(stderr, "kse: error: cannot run git: %s\n", std::strerror(spawned));
    return std::nullopt;
  }
  std::string text;
  char buffer[8192];
  for (;;) {
    const ssize_t n = read(fds[0], buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    text.append(buffer, static_cast<size_t>(n));
  }
  close(fds[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return std::nullopt;
  return text;
}

/// True when `rev` names a commit of the repository around `folder`.
bool IsCommit(const std::string& folder, const std::string& rev) {
  return RunGit(folder, {"rev-parse", "--verify", "--quiet", rev + "^{commit}"}, true).has_value();
}

}  // namespace

std::optional<std::string> GitShow(const std::string& folder, const std::string& rev, const std::string& file,
                                   bool quiet) {
  return RunGit(folder, {"show", rev + ":./" + file}, quiet);
}

PipelineResult RunPipelineAtRevision(const ModelFiles& files, const std::string& rev, SourceFiles& sources,
                                     DiagnosticSink& sink, bool* is_new) {
  PipelineResult result;
  const std::string live_file = files.name + ".live";
  std::optional<std::string> live = GitShow(files.folder, rev, live_file, true);
  if (!live && IsCommit(files.folder, rev)) {
    // The model is new since `rev`: everything in it is added.
    result.chart = Statechart{};
    result.chart->name = files.name;
    if (is_new != nullptr) *is_new = true;
    return result;
  }
  if (!live) {
    GitShow(files.folder, rev, live_file, false);  // git's own reason on stderr
    sink.Error({files.live_display, {}, {}}, "cannot read '" + live_file + "' as of git revision '" + rev + "'");
    return result;
  }
  // The load-annotations pass reads its file from disk: give it the old text in a folder of its own.
  std::error_code ec;
  std::string pattern = (fs::temp_directory_path(ec) / "kse-diff-XXXXXX").string();
  if (mkdtemp(pattern.data()) == nullptr) {
    sink.Error({files.live_display, {}, {}}, std::string("cannot create a temporary folder: ") + std::strerror(errno));
    return result;
  }
  ModelFiles old = files;
  old.folder = pattern;
  old.live_path = pattern + "/" + live_file;
  old.live_display = rev + ":" + files.live_display;
  old.annotations_path = pattern + "/" + files.name + ".kse.yaml";
  old.annotations_display = rev + ":" + files.annotations_display;
  if (std::optional<std::string> yaml = GitShow(files.folder, rev, files.name + ".kse.yaml", true)) {
    std::ofstream(old.annotations_path, std::ios::binary) << *yaml;
  }
  result = RunPipelineOn(old, *live, sources, sink);
  fs::remove_all(pattern, ec);
  return result;
}

}  // namespace kse
