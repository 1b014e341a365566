// The kse command as a user runs it: exit statuses and exact output of check, graph, help and --version.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "casefile/case_file.h"

namespace {

namespace fs = std::filesystem;

struct Result {
  int status = -1;
  std::string out;
  std::string err;
};

/// A scratch folder per test, under the build tree, for models the test writes.
class KseCli : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(KSE_TEST_BINARY_DIR) / "scratch" / info->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }

  void Write(const std::string& relative, const std::string& text) {
    fs::create_directories((dir_ / relative).parent_path());
    std::ofstream(dir_ / relative, std::ios::binary) << text;
  }

  /// Runs `kse ARGS` in `cwd` (the scratch folder unless given).
  Result Kse(const std::string& args, const std::string& cwd = "") {
    const fs::path where = cwd.empty() ? dir_ : fs::path(cwd);
    const std::string out = (dir_ / "stdout.txt").string();
    const std::string err = (dir_ / "stderr.txt").string();
    const std::string command =
        "cd '" + where.string() + "' && '" + KSE_BINARY + "' " + args + " >'" + out + "' 2>'" + err + "'";
    const int raw = std::system(command.c_str());
    Result r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    r.out = kse::testing::ReadFile(out);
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

// The bundled models' warnings depend on their annotations (checked elsewhere); here: no error.
TEST_F(KseCli, CheckOfTheBundledWumpieHasNoError) {
  const Result r = Kse("check models/wumpie", KSE_SOURCE_DIR);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err.find(": error: "), std::string::npos) << r.err;
  EXPECT_EQ(LastLine(r.err).rfind("0 errors, ", 0), 0u) << r.err;
}

TEST_F(KseCli, CheckAcceptsSeveralModelsAndFilesOrFolders) {
  const Result r = Kse(
      "check models/wumpie models/LogicalAgent/LogicalAgent.live models/starcraft_bot models/behavior/ models/Goalie",
      KSE_SOURCE_DIR);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(LastLine(r.err).rfind("0 errors, ", 0), 0u) << r.err;
}

TEST_F(KseCli, CheckOfACleanModelPrintsOnlyTheSummary) {
  Write("clean/clean.live", "clean = a.b.c\n");
  const Result r = Kse("check clean");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "0 errors, 0 warnings\n");
}

TEST_F(KseCli, CheckReportsEveryErrorWithLineAndColumnAndExitsOne) {
  Write("bad/bad.live", "bad = a.b|c\nx = (y\nbad = z\n");
  const Result r = Kse("check bad");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err,
            "bad/bad.live:1:10: error: operators '.' and '|' are mixed without parentheses (kse gives them no "
            "precedence); write '(a.b)|c' or 'a.(b|c)'\n"
            "bad = a.b|c\n"
            "         ^\n"
            "bad/bad.live:2:5: error: expected ')' to close this '(', found end of line\n"
            "x = (y\n"
            "    ^\n"
            "bad/bad.live:3:1: error: formula 'bad' is defined twice\n"
            "bad = z\n"
            "^~~\n"
            "bad/bad.live:1:1: note: first defined here\n"
            "bad = a.b|c\n"
            "^~~\n"
            "3 errors, 0 warnings\n");
}

TEST_F(KseCli, CheckDumpPrintsTheCanonicalTextDump) {
  Write("d/d.live", "d = a.b\n");
  const Result r = Kse("check --dump d");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out,
            "chart d\n0 or d\n  0.1 start start\n  0.2 basic a\n  0.3 basic b\n  0.4 end end\ntransitions\n"
            "  0.1 -> 0.2  start -> a\n  0.2 -> 0.3  a -> b\n  0.3 -> 0.4  b -> end\n");
}

TEST_F(KseCli, WarningsAloneExitZeroAndWerrorMakesThemErrors) {
  Write("m/m.live", "m = a.b\nunused = c\n");
  const Result plain = Kse("check m/m.live");
  EXPECT_EQ(plain.status, 0);
  EXPECT_EQ(plain.err,
            "m/m.live:2:1: warning: formula 'unused' is not used by the root formula 'm'\n"
            "unused = c\n"
            "^~~~~~\n"
            "0 errors, 1 warning\n");
  const Result strict = Kse("check --werror m/m.live");
  EXPECT_EQ(strict.status, 1);
  EXPECT_NE(strict.err.find("m/m.live:2:1: error: formula 'unused'"), std::string::npos);
  EXPECT_NE(strict.err.find("1 error, 0 warnings\n"), std::string::npos);
}

TEST_F(KseCli, FolderWithoutOrWithSeveralLiveFilesIsAnError) {
  fs::create_directories(dir_ / "empty");
  Write("two/a.live", "a = x\n");
  Write("two/b.live", "b = y\n");
  const Result none = Kse("check empty");
  EXPECT_EQ(none.status, 1);
  EXPECT_EQ(none.err, "empty: error: expected a .live file in folder 'empty', found none\n1 error, 0 warnings\n");
  const Result two = Kse("check two/");
  EXPECT_EQ(two.status, 1);
  EXPECT_EQ(two.err,
            "two/: error: expected one .live file in folder 'two', found 2 (a.live, b.live); name the one to use\n"
            "1 error, 0 warnings\n");
}

TEST_F(KseCli, MissingModelIsAnErrorNotAUsageError) {
  const Result r = Kse("check nowhere");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err, "nowhere: error: no such file or folder 'nowhere'\n1 error, 0 warnings\n");
}

TEST_F(KseCli, UsageErrorsExitTwo) {
  EXPECT_EQ(Kse("").status, 2);
  EXPECT_EQ(Kse("check").status, 2);
  EXPECT_EQ(Kse("check --no-such-option x").status, 2);
  EXPECT_EQ(Kse("frobnicate").status, 2);
  EXPECT_EQ(Kse("graph --format xml models/wumpie", KSE_SOURCE_DIR).status, 2);
  EXPECT_EQ(Kse("help frobnicate").status, 2);
}

TEST_F(KseCli, VersionAndHelp) {
  const Result version = Kse("--version");
  EXPECT_EQ(version.status, 0);
  EXPECT_EQ(version.out, std::string("kse ") + KSE_VERSION + "\n");
  const Result help = Kse("--help");
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("check"), std::string::npos);
  EXPECT_NE(help.out.find("graph"), std::string::npos);
  const Result graph_help = Kse("help graph");
  EXPECT_EQ(graph_help.status, 0);
  EXPECT_NE(graph_help.out.find("--format"), std::string::npos);
  EXPECT_NE(Kse("graph --help").out.find("--format"), std::string::npos);
}

TEST_F(KseCli, GraphJsonOfWumpieMatchesGolden) {
  const Result r = Kse("graph --format json models/wumpie", KSE_SOURCE_DIR);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");  // graph shows diagnostics only when it cannot draw
  const std::string diff = kse::testing::CheckGoldenFile(KSE_TEST_DIR "/wumpie.json", r.out);
  EXPECT_EQ(diff, "") << diff;
}

TEST_F(KseCli, GraphDotOfWumpieMatchesGoldenAndIsTheDefault) {
  const Result r = Kse("graph models/wumpie", KSE_SOURCE_DIR);
  EXPECT_EQ(r.status, 0) << r.err;
  const std::string diff = kse::testing::CheckGoldenFile(KSE_TEST_DIR "/wumpie.dot", r.out);
  EXPECT_EQ(diff, "") << diff;
  EXPECT_EQ(Kse("graph --format dot models/wumpie", KSE_SOURCE_DIR).out, r.out);
}

TEST_F(KseCli, GraphDotDrawsAndStatesAsClustersWithDashedRegions) {
  Write("p/p.live", "p = a.(b||c).|d~|2\n");
  const Result r = Kse("graph --format dot p");
  EXPECT_EQ(r.status, 0) << r.err;
  const std::string diff = kse::testing::CheckGoldenFile(KSE_TEST_DIR "/parallel.dot", r.out);
  EXPECT_EQ(diff, "") << diff;
}

TEST_F(KseCli, GraphOutputIsDeterministic) {
  for (const char* format : {"dot", "json"}) {
    const std::string args = std::string("graph --format ") + format + " models/Goalie";
    EXPECT_EQ(Kse(args, KSE_SOURCE_DIR).out, Kse(args, KSE_SOURCE_DIR).out) << format;
  }
}

TEST_F(KseCli, GraphOfABrokenModelPrintsDiagnosticsAndNoGraph) {
  Write("b.live", "b = (x\n");
  const Result r = Kse("graph --format json b.live");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err,
            "b.live:1:5: error: expected ')' to close this '(', found end of line\nb = (x\n    ^\n"
            "1 error, 0 warnings\n");
}

// `kse scaffold M > M/M.kse.yaml` run again wiped the annotations (the shell empties the file
// first): `-o FILE` writes a new file and never overwrites one.
TEST_F(KseCli, ScaffoldToAFileWritesItOnceAndNeverOverwritesIt) {
  Write("door/door.live", "door = open.close\n");
  const Result printed = Kse("scaffold --no-schema door");
  ASSERT_EQ(printed.status, 0) << printed.err;
  const Result first = Kse("scaffold --no-schema -o door/door.kse.yaml door");
  EXPECT_EQ(first.status, 0) << first.err;
  EXPECT_EQ(first.out, "");
  EXPECT_EQ(first.err, "kse scaffold: wrote door/door.kse.yaml\n");
  EXPECT_EQ(kse::testing::ReadFile((dir_ / "door" / "door.kse.yaml").string()), printed.out);

  const std::string annotated = printed.out + "# my annotations\n";
  Write("door/door.kse.yaml", annotated);
  const Result again = Kse("scaffold --no-schema -o door/door.kse.yaml door");
  EXPECT_EQ(again.status, 1);
  EXPECT_EQ(again.err,
            "door/door.kse.yaml: error: the file exists and `kse scaffold -o` never overwrites a file; "
            "`kse scaffold --update door/door.kse.yaml` adds what is missing and keeps what is there\n");
  EXPECT_EQ(kse::testing::ReadFile((dir_ / "door" / "door.kse.yaml").string()), annotated);
  std::vector<std::string> names;
  for (const fs::directory_entry& e : fs::directory_iterator(dir_ / "door")) names.push_back(e.path().filename());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"door.kse.yaml", "door.live"}));  // no temporary left

  EXPECT_EQ(Kse("scaffold -o door/other.kse.yaml --update door").status, 2);  // one or the other
}

TEST_F(KseCli, ScaffoldWarnsWhenTheShellEmptiedTheAnnotationsFileItPrintsTo) {
  Write("door/door.live", "door = open.close\n");
  Write("door/door.kse.yaml", "# annotations the redirection is about to lose\n");
  const std::string command = "cd '" + dir_.string() + "' && '" + KSE_BINARY +
                              "' scaffold --no-schema door > door/door.kse.yaml 2>err.txt";
  ASSERT_EQ(std::system(command.c_str()), 0);
  EXPECT_EQ(kse::testing::ReadFile((dir_ / "err.txt").string()),
            "door/door.kse.yaml: warning: the output goes to the model's annotations file, which the shell emptied "
            "before kse started; `kse scaffold -o FILE` refuses to overwrite a file, `kse scaffold --update` "
            "completes one\n");
}

}  // namespace
