// Runs every tests/bad/NAME.kse.yaml through the annotation stage of `kse check` against the
// bundled model its first line names (`# model: wumpie`) and compares the rendered diagnostics
// and summary with NAME.expected. KSE_UPDATE_GOLDENS=1 rewrites the expectations.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "casefile/case_file.h"
#include "cli/pipeline.h"

namespace kse {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> CaseNames() {
  std::vector<std::string> names;
  for (const fs::directory_entry& e : fs::directory_iterator(KSE_BAD_DIR)) {
    const std::string file = e.path().filename().string();
    const std::string suffix = ".kse.yaml";
    if (file.size() > suffix.size() && file.compare(file.size() - suffix.size(), suffix.size(), suffix) == 0) {
      names.push_back(file.substr(0, file.size() - suffix.size()));
    }
  }
  std::sort(names.begin(), names.end());
  return names;
}

/// What `kse check` prints for the model named on the case's first line with the case as annotations.
std::string CheckOutput(const std::string& name) {
  const std::string yaml = std::string(KSE_BAD_DIR) + "/" + name + ".kse.yaml";
  const std::string text = testing::ReadFile(yaml);
  const std::string prefix = "# model: ";
  EXPECT_EQ(text.rfind(prefix, 0), 0u) << name << " must start with '# model: NAME'";
  const std::string model = text.substr(prefix.size(), text.find('\n') - prefix.size());
  ModelFiles files;
  files.name = model;
  files.live_path = std::string(KSE_SOURCE_DIR) + "/models/" + model + "/" + model + ".live";
  files.live_display = model + ".live";
  files.annotations_path = yaml;
  files.annotations_display = "bad/" + name + ".kse.yaml";
  DiagnosticSink sink;
  SourceFiles sources;
  const PipelineResult result = RunPipelineOn(files, testing::ReadFile(files.live_path), sources, sink);
  EXPECT_TRUE(result.chart) << "the bundled model " << model << " must be valid";
  return RenderDiagnostics(sink, sources) + DiagnosticSummary(sink) + "\n";
}

class BadAnnotations : public ::testing::TestWithParam<std::string> {};

TEST_P(BadAnnotations, ReportsExactlyTheExpectedDiagnostics) {
  const std::string actual = CheckOutput(GetParam());
  EXPECT_NE(actual, "0 errors, 0 warnings\n") << "a bad file must produce at least one diagnostic";
  EXPECT_EQ(testing::CheckGoldenFile(std::string(KSE_BAD_DIR) + "/" + GetParam() + ".expected", actual), "");
}

INSTANTIATE_TEST_SUITE_P(Cases, BadAnnotations, ::testing::ValuesIn(CaseNames()),
                         [](const ::testing::TestParamInfo<std::string>& param) { return param.param; });

}  // namespace
}  // namespace kse
