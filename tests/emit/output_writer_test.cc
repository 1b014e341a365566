// WriteOutputFolder: all-or-nothing output, user-owned files survive, foreign files are kept.
#include "cli/output_writer.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace kse {
namespace {

namespace fs = std::filesystem;

ino_t Inode(const fs::path& p) {
  struct stat st {};
  return stat(p.c_str(), &st) == 0 ? st.st_ino : 0;
}

void Write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

/// Changes the working folder for one scope (kse's relative OUT paths are relative to it).
class InFolder {
 public:
  explicit InFolder(const fs::path& dir) : saved_(fs::current_path()) { fs::current_path(dir); }
  ~InFolder() { fs::current_path(saved_); }

 private:
  fs::path saved_;
};

std::string Read(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

class OutputWriter : public testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::path(testing::TempDir()) / ("kse_output_writer_" + std::string(testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    out_dir_ = (root_ / "out").string();
  }
  void TearDown() override { fs::remove_all(root_); }

  OutputContext Output(const std::string& generated_text) {
    OutputContext out;
    out.Write("a_behavior.cc", generated_text);
    out.Write("activities/a_step.cc", std::string("void step() {\n  ") + kSkeletonMarker + "\n}\n");
    out.MarkUserOwned("activities/a_step.cc");
    return out;
  }

  fs::path root_;
  std::string out_dir_;
};

TEST_F(OutputWriter, CreatesSkeletonsOnceAndReportsThemAsDoingNothing) {
  WriteReport report;
  std::string error;
  ASSERT_TRUE(WriteOutputFolder(Output("v1"), out_dir_, {{"kse_location.cmake", "x"}}, &report, &error)) << error;
  EXPECT_EQ(report.created_user_files, std::vector<std::string>{"activities/a_step.cc"});
  EXPECT_EQ(report.skeletons, std::vector<std::string>{"activities/a_step.cc"});
  EXPECT_EQ(report.written, 2);
  EXPECT_EQ(Read(fs::path(out_dir_) / "a_behavior.cc"), "v1");
}

TEST_F(OutputWriter, AnEditedSkeletonSurvivesARebuild) {
  WriteReport first;
  std::string error;
  ASSERT_TRUE(WriteOutputFolder(Output("v1"), out_dir_, {}, &first, &error)) << error;
  std::ofstream(fs::path(out_dir_) / "activities" / "a_step.cc") << "void step() { do_things(); }\n";
  WriteReport second;
  ASSERT_TRUE(WriteOutputFolder(Output("v2"), out_dir_, {}, &second, &error)) << error;
  EXPECT_EQ(Read(fs::path(out_dir_) / "activities" / "a_step.cc"), "void step() { do_things(); }\n");
  EXPECT_EQ(Read(fs::path(out_dir_) / "a_behavior.cc"), "v2");
  EXPECT_TRUE(second.created_user_files.empty());
  EXPECT_TRUE(second.skeletons.empty());
}

TEST_F(OutputWriter, KeepsForeignFilesAndDropsStaleGeneratedOnes) {
  WriteReport report;
  std::string error;
  OutputContext out = Output("v1");
  out.Write("old_glue.cc", "stale");
  ASSERT_TRUE(WriteOutputFolder(out, out_dir_, {}, &report, &error)) << error;
  fs::create_directories(fs::path(out_dir_) / "build" / "deep");
  std::ofstream(fs::path(out_dir_) / "build" / "deep" / "CMakeCache.txt") << "cache";
  std::ofstream(fs::path(out_dir_) / "activities" / "notes.txt") << "mine";
  ASSERT_TRUE(WriteOutputFolder(Output("v2"), out_dir_, {}, &report, &error)) << error;
  EXPECT_EQ(Read(fs::path(out_dir_) / "build" / "deep" / "CMakeCache.txt"), "cache");
  EXPECT_EQ(Read(fs::path(out_dir_) / "activities" / "notes.txt"), "mine");
  EXPECT_FALSE(fs::exists(fs::path(out_dir_) / "old_glue.cc"));
  EXPECT_FALSE(fs::exists(root_ / "out.kse-tmp"));
  EXPECT_FALSE(fs::exists(root_ / "out.kse-old"));
}

TEST_F(OutputWriter, UnchangedGeneratedFilesKeepTheirMtimeAndChangedOnesAreRewritten) {
  WriteReport report;
  std::string error;
  OutputContext first = Output("v1");
  first.Write("sub/same.h", "same");
  ASSERT_TRUE(WriteOutputFolder(first, out_dir_, {{"kse_location.cmake", "x"}}, &report, &error)) << error;
  const fs::path same = fs::path(out_dir_) / "sub" / "same.h";
  const fs::path changed = fs::path(out_dir_) / "a_behavior.cc";
  const fs::path location = fs::path(out_dir_) / "kse_location.cmake";
  // An mtime far in the past, so a rewrite (now) could not leave it equal.
  const fs::file_time_type past = fs::last_write_time(same) - std::chrono::hours(24);
  for (const fs::path& p : {same, changed, location}) fs::last_write_time(p, past);

  OutputContext second = Output("v2");
  second.Write("sub/same.h", "same");
  WriteReport again;
  ASSERT_TRUE(WriteOutputFolder(second, out_dir_, {{"kse_location.cmake", "x"}}, &again, &error)) << error;
  EXPECT_EQ(again.written, 3);
  EXPECT_EQ(again.unchanged, 2);
  EXPECT_EQ(fs::last_write_time(same), past);
  EXPECT_EQ(fs::last_write_time(location), past);
  EXPECT_NE(fs::last_write_time(changed), past);
  EXPECT_EQ(Read(same), "same");
  EXPECT_EQ(Read(changed), "v2");
  EXPECT_FALSE(fs::exists(root_ / "out.kse-tmp"));
  EXPECT_FALSE(fs::exists(root_ / "out.kse-old"));
}

TEST_F(OutputWriter, AFileAtAGeneratedPathThatKseDidNotWriteIsNotKeptAsUnchanged) {
  // No manifest lists it: the bytes may match, but the file is not known to be ours.
  fs::create_directories(out_dir_);
  std::ofstream(fs::path(out_dir_) / "a_behavior.cc") << "v1";
  WriteReport report;
  std::string error;
  ASSERT_TRUE(WriteOutputFolder(Output("v1"), out_dir_, {}, &report, &error)) << error;
  EXPECT_EQ(report.unchanged, 0);
  EXPECT_EQ(Read(fs::path(out_dir_) / "a_behavior.cc"), "v1");
}

TEST_F(OutputWriter, AFailedWriteLeavesTheFolderAsItWas) {
  WriteReport report;
  std::string error;
  ASSERT_TRUE(WriteOutputFolder(Output("v1"), out_dir_, {}, &report, &error)) << error;
  // An extra file that would escape the folder makes the whole write fail before anything changes.
  EXPECT_FALSE(WriteOutputFolder(Output("v2"), out_dir_, {{"../escape.txt", "x"}}, &report, &error));
  EXPECT_EQ(error, "refusing to write '../escape.txt' outside the output folder");
  EXPECT_EQ(Read(fs::path(out_dir_) / "a_behavior.cc"), "v1");
  EXPECT_FALSE(fs::exists(root_ / "escape.txt"));
  EXPECT_FALSE(fs::exists(root_ / "out.kse-tmp"));
}

TEST_F(OutputWriter, RefusesAnOutputPathThatIsAFile) {
  std::ofstream(out_dir_) << "a file";
  WriteReport report;
  std::string error;
  EXPECT_FALSE(WriteOutputFolder(Output("v1"), out_dir_, {}, &report, &error));
  EXPECT_EQ(Read(out_dir_), "a file");
}

// Every spelling of the folder names the folder, never a place inside it (`-o out/` and `-o .` used
// to put the temporary folder inside OUT and fail with "cannot keep 'out/.kse-tmp'").
TEST_F(OutputWriter, EverySpellingOfTheFolderWritesTheSameFolder) {
  fs::create_directories(root_ / "work" / "sub");
  fs::create_directory_symlink(root_ / "work", root_ / "linked");
  const fs::path out = root_ / "work" / "out";
  fs::create_directories(out);
  InFolder here(root_ / "work" / "sub");
  const std::vector<std::string> spellings = {
      "../out/", "../out//", "../out/.", "../sub/../out", (out / "").string(), (root_ / "linked" / "out").string(),
      (root_ / "linked" / "out/").string()};
  int version = 0;
  for (const std::string& spelling : spellings) {
    WriteReport report;
    std::string error;
    const std::string text = "v" + std::to_string(++version);
    ASSERT_TRUE(WriteOutputFolder(Output(text), spelling, {}, &report, &error)) << spelling << ": " << error;
    EXPECT_EQ(Read(out / "a_behavior.cc"), text) << spelling;
    for (const fs::directory_entry& e : fs::directory_iterator(root_ / "work")) {
      EXPECT_TRUE(e.path() == out || e.path() == root_ / "work" / "sub") << spelling << " left " << e.path();
    }
  }
}

TEST_F(OutputWriter, DotAndDotDotNameTheFolderItself) {
  const fs::path out = root_ / "out";
  fs::create_directories(out / "inner");
  {
    InFolder here(out);
    WriteReport report;
    std::string error;
    ASSERT_TRUE(WriteOutputFolder(Output("v1"), ".", {}, &report, &error)) << error;
    EXPECT_EQ(Read(out / "a_behavior.cc"), "v1");
  }
  {
    InFolder here(out / "inner");
    WriteReport report;
    std::string error;
    ASSERT_TRUE(WriteOutputFolder(Output("v2"), "..", {}, &report, &error)) << error;
    EXPECT_EQ(Read(out / "a_behavior.cc"), "v2");
    EXPECT_TRUE(fs::is_directory(out / "inner"));
  }
  for (const fs::directory_entry& e : fs::directory_iterator(root_)) EXPECT_EQ(e.path(), out);
}

TEST_F(OutputWriter, TheRootFolderIsRefused) {
  WriteReport report;
  std::string error;
  EXPECT_FALSE(WriteOutputFolder(Output("v1"), "/", {}, &report, &error));
  EXPECT_EQ(error, "cannot write the output into '/'");
}

// A no-op build touches nothing: OUT stays the same folder (a shell in it stays in a live folder).
TEST_F(OutputWriter, ANoOpBuildKeepsTheFolderItself) {
  WriteReport first;
  std::string error;
  ASSERT_TRUE(WriteOutputFolder(Output("v1"), out_dir_, {{"kse_location.cmake", "x"}}, &first, &error)) << error;
  EXPECT_TRUE(first.swapped);
  const ino_t before = Inode(out_dir_);
  WriteReport second;
  ASSERT_TRUE(WriteOutputFolder(Output("v1"), out_dir_, {{"kse_location.cmake", "x"}}, &second, &error)) << error;
  EXPECT_FALSE(second.swapped);
  EXPECT_EQ(Inode(out_dir_), before);
  EXPECT_EQ(second.unchanged, 2);
  EXPECT_EQ(second.skeletons, std::vector<std::string>{"activities/a_step.cc"});
}

// With the working folder in OUT (`-o .`), even a changing build keeps OUT and writes in place.
TEST_F(OutputWriter, ABuildFromInsideTheFolderWritesInPlace) {
  WriteReport first;
  std::string error;
  ASSERT_TRUE(WriteOutputFolder(Output("v1"), out_dir_, {}, &first, &error)) << error;
  const ino_t before = Inode(out_dir_);
  InFolder here(out_dir_);
  WriteReport second;
  ASSERT_TRUE(WriteOutputFolder(Output("v2"), ".", {}, &second, &error)) << error;
  EXPECT_TRUE(second.in_place);
  EXPECT_EQ(Inode("."), before);
  EXPECT_EQ(Read("a_behavior.cc"), "v2");
}

TEST_F(OutputWriter, InPlaceKeepsUserFilesReplacesGeneratedOnesAndDropsStaleOnes) {
  WriteReport report;
  std::string error;
  OutputContext first = Output("v1");
  first.Write("stale.cc", "old");
  first.Write("same.h", "same");
  ASSERT_TRUE(WriteOutputFolder(first, out_dir_, {}, &report, &error)) << error;
  const fs::path out = out_dir_;
  Write(out / "activities" / "a_step.cc", "mine");
  Write(out / "NOTES.md", "notes");
  Write(out / "build" / "CMakeCache.txt", "cache");
  // What an interrupted in-place build left: a temporary its manifest lists.
  Write(out / "a_behavior.cc.kse-new", "half");
  Write(out / ".kse-manifest", Read(out / ".kse-manifest") + "a_behavior.cc.kse-new\n");
  const fs::file_time_type past = fs::last_write_time(out / "same.h") - std::chrono::hours(24);
  fs::last_write_time(out / "same.h", past);
  const ino_t before = Inode(out);
  OutputContext second = Output("v2");
  second.Write("same.h", "same");
  second.Write("new/added.h", "added");
  WriteReport again;
  WriteOptions options;
  options.in_place = true;
  ASSERT_TRUE(WriteOutputFolder(second, out_dir_, {}, &again, &error, options)) << error;
  EXPECT_TRUE(again.in_place);
  EXPECT_FALSE(again.swapped);
  EXPECT_EQ(Inode(out), before);
  EXPECT_EQ(Read(out / "a_behavior.cc"), "v2");
  EXPECT_EQ(Read(out / "new" / "added.h"), "added");
  EXPECT_EQ(fs::last_write_time(out / "same.h"), past);
  EXPECT_EQ(again.unchanged, 1);
  EXPECT_FALSE(fs::exists(out / "stale.cc"));
  EXPECT_FALSE(fs::exists(out / "a_behavior.cc.kse-new"));
  EXPECT_EQ(Read(out / "activities" / "a_step.cc"), "mine");
  EXPECT_EQ(Read(out / "NOTES.md"), "notes");
  EXPECT_EQ(Read(out / "build" / "CMakeCache.txt"), "cache");
  EXPECT_EQ(Read(out / ".kse-manifest"), "a_behavior.cc\nnew/added.h\nsame.h\n");
  EXPECT_FALSE(fs::exists(root_ / "out.kse-tmp"));
  EXPECT_FALSE(fs::exists(root_ / "out.kse-lock"));
}

// A real mount point (root only): renaming it fails with EBUSY, so OUT is written in place.
TEST_F(OutputWriter, AMountPointIsWrittenInPlace) {
  if (geteuid() != 0) GTEST_SKIP() << "mounting a tmpfs needs root";
  fs::create_directories(out_dir_);
  if (mount("kse-test", out_dir_.c_str(), "tmpfs", 0, "size=4m") != 0) GTEST_SKIP() << "cannot mount a tmpfs here";
  WriteReport first;
  std::string error;
  const bool ok = WriteOutputFolder(Output("v1"), out_dir_, {}, &first, &error);
  Write(fs::path(out_dir_) / "NOTES.md", "notes");
  WriteReport second;
  const bool ok2 = WriteOutputFolder(Output("v2"), out_dir_, {}, &second, &error);
  const std::string behavior = Read(fs::path(out_dir_) / "a_behavior.cc");
  const std::string notes = Read(fs::path(out_dir_) / "NOTES.md");
  const bool still_mounted = Inode(out_dir_) == Inode(out_dir_) && umount2(out_dir_.c_str(), MNT_DETACH) == 0;
  ASSERT_TRUE(ok && ok2) << error;
  EXPECT_TRUE(first.in_place && second.in_place);
  EXPECT_EQ(behavior, "v2");
  EXPECT_EQ(notes, "notes");
  EXPECT_TRUE(still_mounted);
}

// A volume mounted in a read-only parent (a container's /out): no lock file, temporary or old
// folder can go beside it, so the lock goes inside and OUT is written in place.
TEST_F(OutputWriter, AVolumeInAReadOnlyParentIsLockedInsideAndWrittenInPlace) {
  if (geteuid() != 0) GTEST_SKIP() << "mounting needs root";
  const fs::path parent = root_ / "ro";
  const fs::path out = parent / "out";
  fs::create_directories(parent);
  if (mount("kse-test", parent.c_str(), "tmpfs", 0, "size=4m") != 0) GTEST_SKIP() << "cannot mount a tmpfs here";
  fs::create_directories(out);
  const bool mounted = mount(out.c_str(), out.c_str(), nullptr, MS_BIND, nullptr) == 0 &&
                       mount(nullptr, parent.c_str(), nullptr, MS_REMOUNT | MS_BIND | MS_RDONLY, nullptr) == 0;
  WriteReport first;
  WriteReport second;
  std::string error;
  bool ok = mounted && WriteOutputFolder(Output("v1"), out.string(), {}, &first, &error);
  if (ok) Write(out / "NOTES.md", "notes");
  ok = ok && WriteOutputFolder(Output("v2"), out.string(), {}, &second, &error);
  const std::string behavior = Read(out / "a_behavior.cc");
  const std::string notes = Read(out / "NOTES.md");
  const bool lock_left = fs::exists(out / ".kse-lock");
  umount2(out.c_str(), MNT_DETACH);
  umount2(parent.c_str(), MNT_DETACH);
  ASSERT_TRUE(mounted) << "cannot bind-mount and remount read-only";
  ASSERT_TRUE(ok) << error;
  EXPECT_TRUE(first.in_place && second.in_place);
  EXPECT_EQ(behavior, "v2");
  EXPECT_EQ(notes, "notes");
  EXPECT_FALSE(lock_left);
}

// Builds into one folder are serialised: while another holds the lock, a build waits, then fails
// clearly without writing anything.
TEST_F(OutputWriter, ASecondBuildWaitsForTheLockThenFailsClearly) {
  const fs::path lock = root_ / "out.kse-lock";
  const int fd = open(lock.c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(flock(fd, LOCK_EX), 0);
  WriteReport report;
  std::string error;
  WriteOptions options;
  options.lock_timeout = std::chrono::milliseconds(200);
  std::string waited_for;
  options.on_wait = [&](const std::string& path) { waited_for = path; };
  EXPECT_FALSE(WriteOutputFolder(Output("v1"), out_dir_, {}, &report, &error, options));
  EXPECT_EQ(waited_for, lock.string());
  EXPECT_NE(error.find("another kse build has been writing the same folder"), std::string::npos) << error;
  EXPECT_FALSE(fs::exists(out_dir_));
  flock(fd, LOCK_UN);
  close(fd);
  ASSERT_TRUE(WriteOutputFolder(Output("v1"), out_dir_, {}, &report, &error, options)) << error;
  EXPECT_FALSE(fs::exists(lock));  // removed once the build is done
}

// The states a build killed mid-swap leaves. Before: the next build deleted OUT.kse-tmp and
// OUT.kse-old with whatever they held.
TEST_F(OutputWriter, AKillBetweenTheTwoRenamesIsUndoneAndTheUserFilesComeBack) {
  WriteReport report;
  std::string error;
  ASSERT_TRUE(WriteOutputFolder(Output("v1"), out_dir_, {}, &report, &error)) << error;
  const fs::path out = out_dir_;
  const fs::path tmp = root_ / "out.kse-tmp";
  const fs::path old = root_ / "out.kse-old";
  // OUT -> OUT.kse-old happened, OUT.kse-tmp -> OUT did not: the user's files are in the new folder.
  fs::rename(out, old);
  fs::remove(old / "activities" / "a_step.cc");  // moved into the new folder, then edited there
  Write(tmp / ".kse-manifest", "a_behavior.cc\n");
  Write(tmp / "a_behavior.cc", "v2");
  Write(tmp / "activities" / "a_step.cc", "my step");
  Write(tmp / "build" / "deep" / "CMakeCache.txt", "cache");
  Write(tmp / "NOTES.md", "notes");
  WriteReport again;
  ASSERT_TRUE(WriteOutputFolder(Output("v3"), out_dir_, {}, &again, &error)) << error;
  EXPECT_EQ(Read(out / "activities" / "a_step.cc"), "my step");
  EXPECT_EQ(Read(out / "build" / "deep" / "CMakeCache.txt"), "cache");
  EXPECT_EQ(Read(out / "NOTES.md"), "notes");
  EXPECT_EQ(Read(out / "a_behavior.cc"), "v3");
  EXPECT_FALSE(fs::exists(tmp));
  EXPECT_FALSE(fs::exists(old));
  EXPECT_FALSE(again.notes.empty());
}

TEST_F(OutputWriter, AKillBeforeTheSwapLeavesUserFilesInTheTemporaryFolderAndTheyComeBack) {
  WriteReport report;
  std::string error;
  ASSERT_TRUE(WriteOutputFolder(Output("v1"), out_dir_, {}, &report, &error)) << error;
  const fs::path out = out_dir_;
  const fs::path tmp = root_ / "out.kse-tmp";
  // Half of the user's entries moved into the new folder, OUT still in place; the unchanged
  // generated file on its way too.
  Write(tmp / ".kse-manifest", "a_behavior.cc\n");
  Write(tmp / "mine" / "data.txt", "data");
  fs::rename(out / "activities" / "a_step.cc", tmp / "a_step.cc.moved");
  fs::create_directories(tmp / "activities");
  fs::rename(tmp / "a_step.cc.moved", tmp / "activities" / "a_step.cc");
  fs::rename(out / "a_behavior.cc", tmp / "a_behavior.cc");
  WriteReport again;
  ASSERT_TRUE(WriteOutputFolder(Output("v1"), out_dir_, {}, &again, &error)) << error;
  EXPECT_EQ(Read(out / "mine" / "data.txt"), "data");
  EXPECT_NE(Read(out / "activities" / "a_step.cc").find(kSkeletonMarker), std::string::npos);
  EXPECT_TRUE(again.created_user_files.empty());  // the skeleton came back, it was not made again
  EXPECT_EQ(Read(out / "a_behavior.cc"), "v1");
  EXPECT_FALSE(fs::exists(tmp));
}

TEST_F(OutputWriter, ALeftoverOldFolderKeepsWhatKseDidNotWrite) {
  WriteReport report;
  std::string error;
  ASSERT_TRUE(WriteOutputFolder(Output("v1"), out_dir_, {}, &report, &error)) << error;
  const fs::path old = root_ / "out.kse-old";
  // The swap finished but the old folder was not drained: a generated file, and two of the user's
  // (one that OUT lacks, one that differs from OUT's).
  Write(old / ".kse-manifest", "a_behavior.cc\n");
  Write(old / "a_behavior.cc", "v0");
  Write(old / "late.txt", "written during the build");
  Write(old / "activities" / "a_step.cc", "an older step");
  WriteReport again;
  ASSERT_TRUE(WriteOutputFolder(Output("v1"), out_dir_, {}, &again, &error)) << error;
  const fs::path out = out_dir_;
  EXPECT_EQ(Read(out / "late.txt"), "written during the build");
  EXPECT_EQ(Read(out / "activities" / "a_step.cc.kse-recovered"), "an older step");
  EXPECT_NE(Read(out / "activities" / "a_step.cc").find(kSkeletonMarker), std::string::npos);
  EXPECT_EQ(Read(out / "a_behavior.cc"), "v1");
  EXPECT_FALSE(fs::exists(old));
}

// A file of the user's that happens to have the name of kse's in-place temporary of a generated
// file. Before: a swap deleted it with the old folder, an in-place build truncated it and renamed
// it over the generated file, and both reported success.
TEST_F(OutputWriter, AFileNamedLikeAKseTemporaryIsKeptBySwapsAndRefusedInPlace) {
  WriteReport report;
  std::string error;
  ASSERT_TRUE(WriteOutputFolder(Output("v1"), out_dir_, {}, &report, &error)) << error;
  const fs::path out = out_dir_;
  Write(out / "a_behavior.cc.kse-new", "the user's file");
  ASSERT_TRUE(WriteOutputFolder(Output("v2"), out_dir_, {}, &report, &error)) << error;
  EXPECT_EQ(Read(out / "a_behavior.cc.kse-new"), "the user's file");
  WriteOptions in_place;
  in_place.in_place = true;
  EXPECT_FALSE(WriteOutputFolder(Output("v3"), out_dir_, {}, &report, &error, in_place));
  EXPECT_NE(error.find("kse did not write it"), std::string::npos) << error;
  EXPECT_EQ(Read(out / "a_behavior.cc.kse-new"), "the user's file");
  EXPECT_EQ(Read(out / "a_behavior.cc"), "v2");
}

// A file named like the lock kse takes inside OUT when OUT's parent is read-only. Before: a swap
// dropped it with OUT.kse-old and reported success.
TEST_F(OutputWriter, AFileNamedLikeTheInsideLockIsKeptByASwap) {
  WriteReport report;
  std::string error;
  ASSERT_TRUE(WriteOutputFolder(Output("v1"), out_dir_, {}, &report, &error)) << error;
  Write(fs::path(out_dir_) / ".kse-lock", "the user's file");
  ASSERT_TRUE(WriteOutputFolder(Output("v2"), out_dir_, {}, &report, &error)) << error;
  EXPECT_TRUE(report.swapped);
  EXPECT_EQ(Read(fs::path(out_dir_) / ".kse-lock"), "the user's file");
}

// A shell in OUT, or in a folder of the user's in OUT, while another build swaps OUT: its working
// folder moves to OUT.kse-old (or, for the user's folder, into OUT.kse-tmp), so `.` and `..` name
// that build's leftover, whose lock is not OUT's. Before: the build wrote into it beside the other
// build's drain (found racing `-o .`, `-o ..` and `-o out` builds: the other build failed with
// "Directory not empty" and the user's files were left in OUT.kse-old.kse-tmp and as *.kse-recovered).
TEST_F(OutputWriter, AWorkingFolderMovedByAnotherBuildsSwapIsNotWrittenInto) {
  WriteReport report;
  std::string error;
  ASSERT_TRUE(WriteOutputFolder(Output("v1"), out_dir_, {}, &report, &error)) << error;
  const fs::path old = root_ / "out.kse-old";
  const fs::path tmp = root_ / "out.kse-tmp";
  fs::rename(out_dir_, old);  // the other build's OUT -> OUT.kse-old
  Write(tmp / "mine" / "data.txt", "data");  // a folder of the user's on its way into the new OUT
  {
    InFolder here(old);
    EXPECT_FALSE(WriteOutputFolder(Output("v2"), ".", {}, &report, &error));
    EXPECT_NE(error.find("the temporary folder of a kse build of 'out'"), std::string::npos) << error;
  }
  {
    InFolder here(tmp / "mine");
    EXPECT_FALSE(WriteOutputFolder(Output("v2"), "..", {}, &report, &error));
  }
  EXPECT_EQ(Read(old / "a_behavior.cc"), "v1");
  EXPECT_FALSE(fs::exists(tmp / "a_behavior.cc"));
  EXPECT_FALSE(fs::exists(root_ / "out.kse-old.kse-lock"));
  EXPECT_FALSE(fs::exists(root_ / "out.kse-tmp.kse-lock"));
}

// Before: the swap replaced OUT by a new folder made with the default mode, so a private
// `chmod 700 out` became world-readable (0777 & ~umask) after the next build.
TEST_F(OutputWriter, ASwapKeepsTheFoldersMode) {
  WriteReport report;
  std::string error;
  ASSERT_TRUE(WriteOutputFolder(Output("v1"), out_dir_, {}, &report, &error)) << error;
  for (const fs::perms mode : {fs::perms::owner_all, fs::perms::owner_all | fs::perms::group_all}) {
    fs::permissions(out_dir_, mode);
    const mode_t saved = umask(022);
    const bool ok = WriteOutputFolder(Output(mode == fs::perms::owner_all ? "v2" : "v3"), out_dir_, {}, &report, &error);
    umask(saved);
    ASSERT_TRUE(ok) << error;
    EXPECT_TRUE(report.swapped);
    EXPECT_EQ(fs::status(out_dir_).permissions(), mode);
  }
}

TEST_F(OutputWriter, AFileInTheWayOfTheLockFileIsKeptAndRefused) {
  Write(root_ / "out.kse-lock", "the user's file");
  WriteReport report;
  std::string error;
  EXPECT_FALSE(WriteOutputFolder(Output("v1"), out_dir_, {}, &report, &error));
  EXPECT_NE(error.find("is in the way"), std::string::npos) << error;
  EXPECT_EQ(Read(root_ / "out.kse-lock"), "the user's file");
}

TEST_F(OutputWriter, AFileInTheWayOfTheTemporaryFolderIsKeptAndRefused) {
  Write(root_ / "out.kse-tmp", "the user's file");
  WriteReport report;
  std::string error;
  EXPECT_FALSE(WriteOutputFolder(Output("v1"), out_dir_, {}, &report, &error));
  EXPECT_NE(error.find("is in the way"), std::string::npos) << error;
  EXPECT_EQ(Read(root_ / "out.kse-tmp"), "the user's file");
}

}  // namespace
}  // namespace kse
