// kse on inputs a new user writes: misnamed annotations files, and big models under a CPU-time limit.
//
// The big-model tests are not timed: each runs `kse check` under `ulimit -t` (CPU seconds, which a
// loaded machine does not inflate the way it does wall time), sized so that the quadratic code they
// guard against needs several times the limit even in the release build, and the linear code needs
// a fraction of it even under ASan. The figures per size are in `bench/bounds.sh` (bench/run).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "casefile/case_file.h"

namespace {

namespace fs = std::filesystem;

struct Result {
  int status = -1;  // -1: killed by a signal (SIGXCPU past the CPU limit)
  std::string err;
};

class ModelInput : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(KSE_TEST_BINARY_DIR) / "scratch" / info->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);  // megabytes: not left behind
  }

  void Write(const std::string& relative, const std::string& text) {
    fs::create_directories((dir_ / relative).parent_path());
    std::ofstream(dir_ / relative, std::ios::binary) << text;
  }

  /// Runs `kse ARGS` in the scratch folder; with `cpu_seconds`, under that CPU-time limit.
  Result Kse(const std::string& args, int cpu_seconds = 0) {
    const std::string err = (dir_ / "stderr.txt").string();
    const std::string limit = cpu_seconds > 0 ? "ulimit -t " + std::to_string(cpu_seconds) + " && " : "";
    const std::string command = "cd '" + dir_.string() + "' && " + limit + "exec '" + KSE_BINARY + "' " + args +
                                " >/dev/null 2>'" + err + "'";
    const int raw = std::system(command.c_str());
    Result r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    // The shell reports a killed child as 128 + signal.
    if (r.status > 128) r.status = -1;
    r.err = kse::testing::ReadFile(err);
    return r;
  }

  fs::path dir_;
};

/// The last line of `text` (the summary of a check).
std::string LastLine(const std::string& text) {
  const size_t end = text.empty() ? 0 : text.size() - 1;
  const size_t start = text.rfind('\n', end == 0 ? 0 : end - 1);
  return text.substr(start == std::string::npos ? 0 : start + 1);
}

size_t Count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

const char kGuardYaml[] = "variables:\n  x: int\ntransitions:\n  \"a -> b\": \"[x > 0]\"\n";

// `guard.yaml`, `Guard.kse.yaml` (the .live is `guard.live`) and the root formula's `Watch.kse.yaml`
// were silently ignored: the model was checked and built without its guard.
TEST_F(ModelInput, MisnamedAnnotationsFilesAreWarnedAboutByCheckAndBuild) {
  Write("guard/guard.live", "Watch = a.b\n");
  Write("guard/guard.yaml", kGuardYaml);
  Write("guard/Guard.kse.yaml", kGuardYaml);
  Write("guard/Watch.kse.yaml", kGuardYaml);
  Write("guard/notes.yaml", "unrelated: true\n");  // not an annotations-like name: no warning
  const std::string tail = ": warning: this file is not read: the annotations of 'guard.live' must be in "
                           "'guard/guard.kse.yaml' (the .live file's name with .kse.yaml), so 'guard' is checked "
                           "and built without annotations; rename the file\n";
  const std::string expected =
      "guard/Guard.kse.yaml" + tail + "guard/Watch.kse.yaml" + tail + "guard/guard.yaml" + tail + "0 errors, 3 warnings\n";
  const Result check = Kse("check guard");
  EXPECT_EQ(check.status, 0);
  EXPECT_EQ(check.err, expected);
  const Result build = Kse("build guard -o out");
  EXPECT_EQ(build.status, 0) << build.err;
  EXPECT_EQ(Count(build.err, tail), 3u) << build.err;
  // Renamed as told, the file is read and nothing is warned about.
  fs::rename(dir_ / "guard/guard.yaml", dir_ / "guard/guard.kse.yaml");
  const Result fixed = Kse("check guard");
  EXPECT_EQ(fixed.status, 0);
  EXPECT_EQ(fixed.err, "0 errors, 0 warnings\n");
}

// Annotations of another model in the same folder are that model's, not a misnamed file.
TEST_F(ModelInput, AnotherModelsAnnotationsAreNotMistakenForMisnamedOnes) {
  Write("two/one.live", "one = a.b\n");
  Write("two/other.live", "other = a.b\n");
  Write("two/other.kse.yaml", kGuardYaml);
  const Result r = Kse("check two/one.live");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.err, "0 errors, 0 warnings\n");
}

// 20 000 errors after 400 000 comment lines: the line of each diagnostic was found by scanning the
// file from its start (56 CPU s in the release build); now the line starts are indexed once (ASan:
// about 3.5 CPU s).
TEST_F(ModelInput, TwentyThousandErrorsAtTheEndOfAHugeFileRenderUnderACpuLimit) {
  std::string text;
  for (int i = 0; i < 400000; ++i) text += "# a comment line of about sixty characters, saying nothing\n";
  text += "u = a.b\n";
  for (int i = 1; i <= 20000; ++i) text += "X" + std::to_string(i) + " = p..q\n";
  Write("late.live", text);
  const Result r = Kse("check late.live", 20);
  ASSERT_EQ(r.status, 1) << "killed past the limit of 20 CPU s";
  EXPECT_EQ(LastLine(r.err), "20000 errors, 0 warnings\n");
  // The carets still quote the right lines.
  EXPECT_NE(r.err.find("late.live:420001:12: error: expected a term, found '.'\nX20000 = p..q\n           ^\n"),
            std::string::npos)
      << r.err.substr(r.err.size() - std::min<size_t>(r.err.size(), 400));
}

// `|C~|10000` with C a choice: every copy's transitions share their names, and each warning names
// its transitions by their shortest unique keys (two warnings per copy), each key matched against
// every copy (57 CPU s in the release build); now by binary search (ASan: about 6.5 CPU s).
TEST_F(ModelInput, TenThousandParallelCopiesCheckUnderACpuLimit) {
  Write("copies.live", "s = |C~|10000\nC = a | b\n");
  const Result r = Kse("check copies.live", 25);
  ASSERT_EQ(r.status, 0) << "killed past the limit of 25 CPU s";
  EXPECT_EQ(LastLine(r.err), "0 errors, 20000 warnings\n");
  EXPECT_NE(r.err.find("only 'region10000/C/choice -> a' can fire, never 'region10000/C/choice -> b'"),
            std::string::npos);
}

// A 2 000-way unguarded choice on one line has 1 999 warnings, each quoting the line: 11 KB each
// (a 10 000-way choice printed 1 GB and peaked at 1.9 GiB). A long line is quoted as a window of at
// most 240 bytes around the caret, with "..." where it is cut, and the caret still under its byte.
TEST_F(ModelInput, ALongLineIsQuotedAsAWindowAroundTheCaret) {
  std::string choice = "g = A0";
  for (int i = 1; i < 2000; ++i) choice += "|A" + std::to_string(i);
  Write("wide/g.live", choice + "\n");
  const Result wide = Kse("check wide/g.live");
  ASSERT_EQ(wide.status, 0);
  EXPECT_EQ(LastLine(wide.err), "0 errors, 1999 warnings\n");
  EXPECT_LT(wide.err.size(), 1999u * 700) << "more than 700 bytes per warning";
  // A caret in the middle of a long line: the window holds it, the caret points at the same byte.
  std::string mixed = "g = A0";
  for (int i = 1; i < 100; ++i) mixed += ".A" + std::to_string(i);
  const size_t bad = mixed.size() + 8;  // 0-based: the '.' of `c . d`, mixed with the '|'
  mixed += ".(b | c . d)";
  for (int i = 1; i < 100; ++i) mixed += ".B" + std::to_string(i);
  Write("mixed/m.live", mixed + "\n");
  const Result r = Kse("check mixed/m.live");
  ASSERT_EQ(r.status, 1);
  const std::string header = "mixed/m.live:1:" + std::to_string(bad + 1) + ": error: ";
  ASSERT_EQ(r.err.rfind(header, 0), 0u) << r.err;
  const size_t quoted = r.err.find('\n') + 1;
  const size_t caret_line = r.err.find('\n', quoted) + 1;
  const std::string shown = r.err.substr(quoted, caret_line - 1 - quoted);
  const std::string caret = r.err.substr(caret_line, r.err.find('\n', caret_line) - caret_line);
  EXPECT_LE(shown.size(), 246u) << shown;
  EXPECT_EQ(shown.substr(0, 3), "...");
  EXPECT_EQ(shown.substr(shown.size() - 3), "...");
  ASSERT_LT(caret.find('^'), shown.size());
  EXPECT_EQ(shown[caret.find('^')], mixed[bad]) << shown << "\n" << caret;
  EXPECT_EQ(shown.substr(caret.find('^') - 4, 9), mixed.substr(bad - 4, 9));
}

}  // namespace
