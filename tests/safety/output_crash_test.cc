// `kse build` killed at every step of its write, and four builds racing on one OUT: no user file lost.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

extern "C" char** environ;

std::string Read(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

void Write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

/// A started `kse build`, with KSE_TEST_CRASH_AT=crash_at when crash_at > 0.
pid_t StartBuild(const fs::path& model, const std::string& out, const fs::path& cwd, int crash_at) {
  std::vector<std::string> env;
  for (char** e = environ; *e != nullptr; ++e) {
    if (std::string(*e).rfind("KSE_TEST_CRASH_AT=", 0) != 0) env.emplace_back(*e);
  }
  if (crash_at > 0) env.push_back("KSE_TEST_CRASH_AT=" + std::to_string(crash_at));
  std::vector<char*> envp;
  for (std::string& e : env) envp.push_back(e.data());
  envp.push_back(nullptr);
  std::vector<std::string> args = {KSE_BINARY, "build", "-o", out, model.string()};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addchdir_np(&actions, cwd.c_str());
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, KSE_BINARY, &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  return rc == 0 ? pid : -1;
}

/// The wait status of a started build.
int Wait(pid_t pid) {
  int status = -1;
  if (pid < 0 || waitpid(pid, &status, 0) != pid) return -1;
  return status;
}

bool ExitedZero(int status) { return status >= 0 && WIFEXITED(status) && WEXITSTATUS(status) == 0; }
bool Killed(int status) { return status >= 0 && WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL; }

class OutputCrash : public testing::Test {
 protected:
  void TearDown() override { umount2(out_.c_str(), MNT_DETACH); }

  void SetUp() override {
    const auto* info = testing::UnitTest::GetInstance()->current_test_info();
    root_ = fs::path(KSE_TEST_BINARY_DIR) / "output_crash" / info->name();
    umount2((root_ / "out").c_str(), MNT_DETACH);  // a mount a failed run left
    fs::remove_all(root_);
    fs::create_directories(root_);
    // Two versions of one model whose generated code differs, so that every build changes OUT.
    for (const char* v : {"a", "b"}) {
      fs::create_directories(root_ / v);
      fs::copy(fs::path(KSE_SOURCE_DIR) / "models" / "behavior", root_ / v / "behavior");
    }
    std::string yaml = Read(root_ / "b" / "behavior" / "behavior.kse.yaml");
    for (size_t at; (at = yaml.find("behavior.250")) != std::string::npos;) yaml.replace(at, 12, "behavior.300");
    Write(root_ / "b" / "behavior" / "behavior.kse.yaml", yaml);
    out_ = root_ / "out";
    for (const char* v : {"a", "b"}) {
      const fs::path ref = root_ / (std::string("ref_") + v);
      ASSERT_TRUE(ExitedZero(Wait(StartBuild(Model(v), ref.string(), root_, 0))));
      reference_[v] = Read(ref / "behavior_behavior.cc");
    }
    ASSERT_NE(reference_["a"], reference_["b"]);
    skeleton_ = Read(root_ / "ref_a" / "activities" / "behavior_NoPlay.cc");
  }

  fs::path Model(const std::string& version) const { return root_ / version / "behavior"; }

  /// The user's work, changed in round `round`: an edited skeleton, notes, a file in a folder of
  /// their own, a build folder, a hidden file, a file beside the skeletons; one skeleton deleted.
  void EditUserFiles(int round) {
    const std::string r = std::to_string(round);
    user_["activities/behavior_Scan.cc"] = "// the user's Scan, round " + r + "\nvoid Scan() {}\n";
    user_["NOTES.md"] = "notes " + r + "\n";
    user_["mine/data.txt"] = "data " + r + "\n";
    user_["build/CMakeCache.txt"] = "# cache " + r + "\n";
    user_[".hidden"] = "hidden " + r + "\n";
    user_["activities/helper.cc"] = "// helper " + r + "\n";
    for (const auto& [path, text] : user_) Write(out_ / path, text);
    fs::remove(out_ / "activities" / "behavior_NoPlay.cc");
  }

  /// Every user file is there with its last content, the generated code is one of the two
  /// versions, the deleted skeleton is back, and nothing is left beside OUT.
  void ExpectIntact(const std::string& context) {
    for (const auto& [path, text] : user_) EXPECT_EQ(Read(out_ / path), text) << context << ": " << path;
    const std::string generated = Read(out_ / "behavior_behavior.cc");
    EXPECT_TRUE(generated == reference_["a"] || generated == reference_["b"]) << context << ": behavior_behavior.cc";
    EXPECT_EQ(Read(out_ / "activities" / "behavior_NoPlay.cc"), skeleton_) << context;
    for (const char* suffix : {".kse-tmp", ".kse-old", ".kse-lock"}) {
      EXPECT_FALSE(fs::exists(fs::symlink_status(root_ / (std::string("out") + suffix)))) << context << ": " << suffix;
    }
    for (const fs::directory_entry& e : fs::recursive_directory_iterator(out_)) {
      const std::string name = e.path().filename().string();
      if (name == ".kse-manifest") continue;
      EXPECT_EQ(name.find(".kse-"), std::string::npos) << context << ": left " << e.path();
    }
  }

  /// Kills a build at step 1, 2, ... until one finishes without reaching the step; after each
  /// kill, kills the next build at the same step (a crash during recovery), then builds normally
  /// and checks everything. `out`/`cwd`: how the builds name OUT. Returns the number of steps.
  int CrashAtEveryStep(const std::string& out, const fs::path& cwd) {
    EXPECT_TRUE(ExitedZero(Wait(StartBuild(Model("a"), out, cwd, 0))));
    int n = 1;
    for (;; ++n) {
      EditUserFiles(n);
      const std::string version = n % 2 == 0 ? "a" : "b";
      const std::string context = "killed at step " + std::to_string(n);
      const int first = Wait(StartBuild(Model(version), out, cwd, n));
      if (ExitedZero(first)) break;  // the build has fewer steps: every one was tried
      EXPECT_TRUE(Killed(first)) << context << ": status " << first;
      const int second = Wait(StartBuild(Model(version), out, cwd, n));
      EXPECT_TRUE(Killed(second) || ExitedZero(second)) << context << " twice: status " << second;
      EXPECT_TRUE(ExitedZero(Wait(StartBuild(Model(version), out, cwd, 0)))) << context << ", then built";
      ExpectIntact(context);
      if (HasFailure() || n > 500) break;
    }
    ExpectIntact("after the last step");
    return n - 1;
  }

  fs::path root_;
  fs::path out_;
  std::map<std::string, std::string> reference_;
  std::map<std::string, std::string> user_;
  std::string skeleton_;
};

TEST_F(OutputCrash, AKillAtAnyStepOfASwapLosesNoUserFile) {
  const int steps = CrashAtEveryStep(out_.string(), root_);
  EXPECT_GT(steps, 15);
  std::printf("killed the build at each of its %d steps\n", steps);
}

TEST_F(OutputCrash, AKillAtAnyStepOfAnInPlaceWriteLosesNoUserFile) {
  // `-o .` from inside OUT writes in place (a swap would leave the shell in a deleted folder).
  fs::create_directories(out_);
  const int steps = CrashAtEveryStep(".", out_);
  EXPECT_GT(steps, 5);
  std::printf("killed the build at each of its %d steps\n", steps);
}

TEST_F(OutputCrash, FourBuildsRacingOnOneFolderLoseNoUserFile) {
  int rounds = 200;
  if (const char* r = std::getenv("KSE_RACE_ROUNDS")) rounds = std::atoi(r);
  ASSERT_TRUE(ExitedZero(Wait(StartBuild(Model("a"), out_.string(), root_, 0))));
  for (int round = 1; round <= rounds && !HasFailure(); ++round) {
    EditUserFiles(round);
    std::vector<pid_t> builds;
    for (int i = 0; i < 4; ++i) builds.push_back(StartBuild(Model(i % 2 == 0 ? "a" : "b"), out_.string(), root_, 0));
    for (pid_t pid : builds) EXPECT_TRUE(ExitedZero(Wait(pid))) << "round " << round;
    ExpectIntact("round " + std::to_string(round));
  }
}

TEST_F(OutputCrash, AMountPointIsWrittenInPlaceAndAKillThereLosesNoUserFile) {
  if (geteuid() != 0) GTEST_SKIP() << "mounting a tmpfs on OUT needs root";
  fs::create_directories(out_);
  if (mount("kse-test", out_.c_str(), "tmpfs", 0, "size=16m") != 0) GTEST_SKIP() << "cannot mount a tmpfs here";
  const int steps = CrashAtEveryStep(out_.string(), root_);
  EXPECT_GT(steps, 5);
  std::printf("killed the build at each of its %d steps\n", steps);
  // Still the mount: OUT itself was never replaced.
  struct stat here {};
  struct stat up {};
  ASSERT_EQ(stat(out_.c_str(), &here), 0);
  ASSERT_EQ(stat(root_.c_str(), &up), 0);
  EXPECT_NE(here.st_dev, up.st_dev);
  umount2(out_.c_str(), MNT_DETACH);
}

}  // namespace
