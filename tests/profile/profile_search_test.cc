// The profile module: one loader (unknown names, the embedded console), glue templates beside a profile, build reuse.
#include "profile/profile_search.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "model/source_files.h"
#include "parse/profile_loader.h"
#include "profile/build_profile.h"

namespace kse {
namespace {

namespace fs = std::filesystem;

/// A clean folder for this test's frameworks.
fs::path Scratch() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::path(KSE_TEST_BINARY_DIR) / "scratch" / info->name();
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void Write(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

const char kGlueProfile[] =
    "name: fw\ndescription: d\nglue:\n  entry: main\n  files:\n    main.cc: {template: main.cc.in}\n";

TEST(ProfileSearch, AGlueTemplateIsReadFromTheFileBesideTheProfile) {
  const fs::path dir = Scratch();
  Write(dir / "fw" / "profile.yaml", kGlueProfile);
  Write(dir / "fw" / "main.cc.in", "// $model$ host\nint main() { return 0; }\n");
  DiagnosticSink sink;
  SourceFiles sources;
  std::optional<Profile> p = LoadNamedProfile("fw", ProfileSearchPath{{dir.string()}}, {}, sources, sink);
  ASSERT_TRUE(p) << RenderDiagnostics(sink, sources);
  ASSERT_EQ(p->glue.files.size(), 1u);
  EXPECT_EQ(p->glue.files[0].path, "main.cc");
  EXPECT_EQ(p->glue.files[0].text, "// $model$ host\nint main() { return 0; }\n");
}

TEST(ProfileSearch, AMissingOrBadGlueTemplateIsAnErrorAtItsName) {
  const fs::path dir = Scratch();
  Write(dir / "fw" / "profile.yaml", kGlueProfile);
  DiagnosticSink sink;
  SourceFiles sources;
  EXPECT_FALSE(LoadNamedProfile("fw", ProfileSearchPath{{dir.string()}}, {}, sources, sink));
  const std::string shown = fs::path(dir / "fw" / "profile.yaml").lexically_normal().string();
  EXPECT_EQ(RenderDiagnostics(sink, SourceFiles()),
            shown + ":6:25: error: cannot read glue template 'main.cc.in' beside the profile\n");

  Write(dir / "fw" / "main.cc.in", "// $modle$\n");
  DiagnosticSink bad;
  EXPECT_FALSE(LoadNamedProfile("fw", ProfileSearchPath{{dir.string()}}, {}, sources, bad));
  EXPECT_EQ(RenderDiagnostics(bad, SourceFiles()),
            shown + ":6:25: error: unknown glue placeholder '$modle$'; did you mean '$model$'?\n");
}

TEST(ProfileSearch, AGlueFileMappingNeedsATemplateAndNoOtherKey) {
  DiagnosticSink sink;
  EXPECT_FALSE(ParseProfile("name: fw\ndescription: d\nglue:\n  files:\n    main.cc: {templ: x}\n", "p.yaml", "", sink));
  const std::string text = RenderDiagnostics(sink, SourceFiles());
  EXPECT_NE(text.find("p.yaml:5:15: error: unknown key 'templ'"), std::string::npos) << text;
  EXPECT_NE(text.find("p.yaml:5:14: error: glue file 'main.cc' has no 'template'"), std::string::npos) << text;
  DiagnosticSink escape;
  EXPECT_FALSE(ParseProfile("name: fw\ndescription: d\nglue:\n  files:\n    main.cc: {template: ../x.in}\n", "p.yaml",
                            "/tmp", escape));
  EXPECT_NE(RenderDiagnostics(escape, SourceFiles()).find("glue template '../x.in' must be a relative path"),
            std::string::npos);
}

TEST(ProfileSearch, TheEmbeddedConsoleProfileIsTheBundledOneWithItsTemplate) {
  DiagnosticSink sink;
  std::optional<Profile> embedded = ParseEmbeddedProfile("console", "<embedded>/console/profile.yaml", sink);
  std::optional<Profile> bundled = LoadProfileFile(std::string(KSE_SOURCE_DIR) + "/frameworks/console/profile.yaml",
                                                   "console/profile.yaml", sink);
  ASSERT_TRUE(embedded && bundled) << RenderDiagnostics(sink, SourceFiles());
  ASSERT_EQ(embedded->glue.files.size(), 1u);
  ASSERT_EQ(bundled->glue.files.size(), 1u);
  EXPECT_EQ(embedded->glue.files[0].path, "console_main.cc");
  EXPECT_EQ(embedded->glue.files[0].text, bundled->glue.files[0].text);
  EXPECT_NE(embedded->glue.files[0].text.find("int main(int argc, char** argv)"), std::string::npos);
}

TEST(ProfileSearch, AnUnknownFrameworkIsReportedWhereItWasNamedWithTheKnownOnes) {
  const fs::path dir = Scratch();
  Write(dir / "simspark" / "profile.yaml", "name: simspark\ndescription: d\n");
  DiagnosticSink sink;
  SourceFiles sources;
  const SourceRange where{"m.kse.yaml", {1, 12}, {1, 20}};
  EXPECT_FALSE(LoadNamedProfile("simspar", ProfileSearchPath{{dir.string()}}, where, sources, sink));
  EXPECT_EQ(RenderDiagnostics(sink, SourceFiles()),
            "m.kse.yaml:1:12: error: unknown framework 'simspar'; did you mean 'simspark'?\n"
            "note: known frameworks: simspark, console\n");
}

TEST(ProfileSearch, TheBuildReusesTheProfileTheChecksLoaded) {
  Statechart chart;
  chart.name = "m";
  chart.framework = "fw";
  Profile checked;
  checked.name = "fw";
  checked.description = "as the checks loaded it";
  DiagnosticSink sink;
  SourceFiles sources;
  // An empty search path: reading the profile again would fail.
  std::optional<Profile> p = LoadBuildProfile(chart, "", checked, ProfileSearchPath{}, sources, sink);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->description, "as the checks loaded it");
  EXPECT_EQ(sink.error_count(), 0);
}

TEST(ProfileSearch, TheConsoleBuildOfAnotherFrameworksModelMocksTheCheckedProfile) {
  Statechart chart;
  chart.name = "m";
  chart.framework = "fw";
  Profile checked;
  checked.name = "fw";
  checked.description = "fw";
  DiagnosticSink sink;
  SourceFiles sources;
  std::optional<Profile> p = LoadBuildProfile(chart, "console", checked, ProfileSearchPath{}, sources, sink);
  ASSERT_TRUE(p) << RenderDiagnostics(sink, sources);
  EXPECT_EQ(p->name, "console");
  ASSERT_FALSE(p->glue.files.empty());
  EXPECT_EQ(p->glue.files[0].path, "console_main.cc");
}

}  // namespace
}  // namespace kse
