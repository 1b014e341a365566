// RunGraphvizSvg: posix_spawn of `dot -Tsvg` with a pipe on its stdin; our stdout is its stdout.
#include "cli/graph_svg.h"

#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>

extern char** environ;

namespace kse {

std::string FindOnPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  const std::string dirs = path != nullptr ? path : "/usr/local/bin:/usr/bin:/bin";
  size_t start = 0;
  while (start <= dirs.size()) {
    size_t end = dirs.find(':', start);
    if (end == std::string::npos) end = dirs.size();
    const std::string dir = end == start ? "." : dirs.substr(start, end - start);
    const std::string candidate = dir + "/" + program;
    struct stat info {};
    if (stat(candidate.c_str(), &info) == 0 && S_ISREG(info.st_mode) && access(candidate.c_str(), X_OK) == 0) {
      return candidate;
    }
    start = end + 1;
  }
  return "";
}

int RunGraphvizSvg(const std::string& dot_text) {
  const std::string dot = FindOnPath("dot");
  if (dot.empty()) {
    std::fprintf(stderr,
                 "kse: error: --format svg needs the Graphviz program 'dot', which is not on PATH; install it "
                 "(Debian: apt-get install graphviz) or use --format dot and render elsewhere\n");
    return 1;
  }
  int fds[2];
  if (pipe(fds) != 0) {
    std::fprintf(stderr, "kse: error: cannot create a pipe for dot: %s\n", std::strerror(errno));
    return 1;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  posix_spawn_file_actions_addclose(&actions, fds[1]);
  char arg0[] = "dot";
  char arg1[] = "-Tsvg";
  char* argv[] = {arg0, arg1, nullptr};
  std::fflush(stdout);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, dot.c_str(), &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  close(fds[0]);
  if (spawned != 0) {
    close(fds[1]);
    std::fprintf(stderr, "kse: error: cannot run %s: %s\n", dot.c_str(), std::strerror(spawned));
    return 1;
  }
  // A dot that exits early must not kill kse with SIGPIPE; its status tells what happened.
  void (*previous)(int) = std::signal(SIGPIPE, SIG_IGN);
  size_t written = 0;
  while (written < dot_text.size()) {
    const ssize_t n = write(fds[1], dot_text.data() + written, dot_text.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    written += static_cast<size_t>(n);
  }
  close(fds[1]);
  std::signal(SIGPIPE, previous);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::fprintf(stderr, "kse: error: %s -Tsvg failed (%s %d)\n", dot.c_str(),
                 WIFEXITED(status) ? "exit status" : "signal", WIFEXITED(status) ? WEXITSTATUS(status) : WTERMSIG(status));
    return 1;
  }
  return 0;
}

}  // namespace kse
