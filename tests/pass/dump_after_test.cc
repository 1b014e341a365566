// `kse check --dump-after PASS`: one golden case file per pass (model in; dump, diagnostics out), and unknown names.
//
// A case's input is the `.live` text, then optionally a line `%%` and the `.kse.yaml` text; the
// model is written as m/m.live (and m/m.kse.yaml) and checked with `kse check --dump-after PASS m`,
// PASS being the case file's stem with '-' for '_'. The expectation is stdout (the dump), then stderr.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "casefile/case_file.h"
#include "transform/pass_registry.h"

namespace kse {
namespace {

namespace fs = std::filesystem;

struct KseRun {
  int status = -1;
  std::string out;
  std::string err;
};

/// `kse ARGS` in `dir`.
KseRun Kse(const fs::path& dir, const std::string& args) {
  const std::string out = (dir / "stdout.txt").string();
  const std::string err = (dir / "stderr.txt").string();
  const std::string command =
      "cd '" + dir.string() + "' && '" + KSE_BINARY + "' " + args + " >'" + out + "' 2>'" + err + "'";
  const int raw = std::system(command.c_str());
  KseRun r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = testing::ReadFile(out);
  r.err = testing::ReadFile(err);
  return r;
}

/// A clean scratch folder named after the running test.
fs::path Scratch() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = std::string(info->test_suite_name()) + "." + info->name();
  for (char& c : name) {
    if (c == '/') c = '_';
  }
  const fs::path dir = fs::path(KSE_TEST_BINARY_DIR) / "scratch" / name;
  fs::remove_all(dir);
  fs::create_directories(dir / "m");
  return dir;
}

/// The pass a case file is for: its stem, '_' read as '-'.
std::string PassOf(const testing::Case& c) {
  std::string stem = fs::path(c.file).filename().string();
  stem = stem.substr(0, stem.find('.'));
  for (char& ch : stem) {
    if (ch == '_') ch = '-';
  }
  return stem;
}

std::vector<testing::Case> AllCases() {
  std::vector<testing::Case> cases;
  for (const PassInfo& pass : kPasses) {
    std::string stem(pass.name);
    for (char& ch : stem) {
      if (ch == '-') ch = '_';
    }
    const std::string file = std::string(KSE_TEST_DIR) + "/" + stem + ".cases";
    if (!fs::exists(file)) continue;
    for (testing::Case& c : testing::LoadCases(file)) cases.push_back(std::move(c));
  }
  return cases;
}

class DumpAfter : public ::testing::TestWithParam<testing::Case> {};

TEST_P(DumpAfter, PrintsTheModelAfterThePass) {
  const testing::Case& c = GetParam();
  const fs::path dir = Scratch();
  const std::string separator = "%%\n";
  const size_t split = c.input.find(separator);
  std::ofstream(dir / "m" / "m.live", std::ios::binary) << c.input.substr(0, split);
  if (split != std::string::npos) {
    std::ofstream(dir / "m" / "m.kse.yaml", std::ios::binary) << c.input.substr(split + separator.size());
  }
  const KseRun r = Kse(dir, "check --dump-after " + PassOf(c) + " m");
  EXPECT_NE(r.status, 2) << r.err;
  const std::string diff = testing::CheckCase(c, r.out + r.err);
  EXPECT_EQ(diff, "") << c.file << " case '" << c.name << "':\n" << diff;
}

std::string Name(const ::testing::TestParamInfo<testing::Case>& param) { return testing::CaseTestName(param.param); }

INSTANTIATE_TEST_SUITE_P(Passes, DumpAfter, ::testing::ValuesIn(AllCases()), Name);

TEST(DumpAfterOption, EveryModelPassHasGoldenCases) {
  for (const PassInfo& pass : kPasses) {
    if (pass.run == nullptr) continue;  // input passes leave the chart as it was
    std::string stem(pass.name);
    for (char& ch : stem) {
      if (ch == '-') ch = '_';
    }
    EXPECT_TRUE(fs::exists(std::string(KSE_TEST_DIR) + "/" + stem + ".cases")) << pass.name;
  }
}

TEST(DumpAfterOption, AnUnknownPassIsAUsageErrorListingThePasses) {
  const fs::path dir = Scratch();
  std::ofstream(dir / "m" / "m.live", std::ios::binary) << "m = a.b\n";
  const KseRun r = Kse(dir, "check --dump-after gia m");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err,
            "kse check: unknown pass 'gia' for --dump-after; did you mean 'gaia'? (passes: parse, gaia, "
            "load-annotations, bind-annotations, load-profile, check-types, check-behavior, step-plan)\n");
}

TEST(DumpAfterOption, APassThePipelineDoesNotReachPrintsNothing) {
  const fs::path dir = Scratch();
  std::ofstream(dir / "m" / "m.live", std::ios::binary) << "m = a.(b\n";
  const KseRun r = Kse(dir, "check --dump-after gaia m");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("1 error, 0 warnings"), std::string::npos) << r.err;
}

TEST(DumpAfterOption, DumpsEachModelAfterThePass) {
  const fs::path dir = Scratch();
  std::ofstream(dir / "m" / "m.live", std::ios::binary) << "m = a\n";
  fs::create_directories(dir / "n");
  std::ofstream(dir / "n" / "n.live", std::ios::binary) << "n = b\n";
  const KseRun r = Kse(dir, "check --dump-after check-behavior m n");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out,
            "chart m\n0 or m\n  0.1 start start\n  0.2 basic a\n  0.3 end end\ntransitions\n"
            "  0.1 -> 0.2  start -> a\n  0.2 -> 0.3  a -> end\n"
            "chart n\n0 or n\n  0.1 start start\n  0.2 basic b\n  0.3 end end\ntransitions\n"
            "  0.1 -> 0.2  start -> b\n  0.2 -> 0.3  b -> end\n");
}

}  // namespace
}  // namespace kse
