// WriteOutputFolder: all-or-nothing output, user-owned files survive, foreign files are kept.
#include "cli/output_writer.h"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace kse {
namespace {

namespace fs = std::filesystem;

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

}  // namespace
}  // namespace kse
