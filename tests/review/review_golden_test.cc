// Goldens of the review outputs for every bundled model: the Mermaid and DOT drawings and the
// `kse doc` page, each generated twice (determinism) and compared with tests/review/golden/<model>/.
// KSE_UPDATE_GOLDENS=1 rewrites them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>
#include <vector>

#include "casefile/case_file.h"
#include "cli/pipeline.h"
#include "emit/doc/doc_page.h"
#include "emit/dot/dot_emitter.h"
#include "emit/mermaid/mermaid_emitter.h"

namespace kse {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> Models() {
  std::vector<std::string> out;
  for (const auto& entry : fs::directory_iterator(fs::path(KSE_SOURCE_DIR) / "models")) {
    if (entry.is_directory()) out.push_back(entry.path().filename().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

struct Outputs {
  std::string mermaid;
  std::string dot;
  std::string doc;
};

/// The three outputs of one model, or the rendered diagnostics in `errors`.
bool Generate(const std::string& model, Outputs& out, std::string& errors) {
  DiagnosticSink sink;
  SourceFiles sources;
  PipelineResult result = RunPipeline(std::string(KSE_SOURCE_DIR) + "/models/" + model, sources, sink);
  errors = RenderDiagnostics(sink, sources);
  if (sink.has_errors() || !result.chart) return false;
  out.mermaid = MermaidDiagram(*result.chart);
  OutputContext context;
  if (!NewDotEmitter()->Generate(*result.chart, Profile{}, context, sink)) return false;
  out.dot = context.files().begin()->second;
  // The page as it would sit beside the model: links are the files' own names.
  DocOptions options;
  options.links[result.files->live_display] = result.files->name + ".live";
  options.links[result.files->annotations_display] = result.files->name + ".kse.yaml";
  out.doc = DocPage(*result.chart, result.ast, options);
  return true;
}

std::string Golden(const std::string& model, const std::string& suffix) {
  const fs::path dir = fs::path(KSE_TEST_DIR) / "golden" / model;
  fs::create_directories(dir);
  return (dir / (model + suffix)).string();
}

class ReviewOutputs : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    std::string errors;
    ASSERT_TRUE(Generate(GetParam(), first_, errors)) << errors;
    ASSERT_TRUE(Generate(GetParam(), second_, errors)) << errors;
  }
  Outputs first_;
  Outputs second_;
};

TEST_P(ReviewOutputs, MermaidDiagramMatchesGoldenAndIsDeterministic) {
  EXPECT_EQ(first_.mermaid, second_.mermaid);
  EXPECT_EQ(first_.mermaid.rfind("stateDiagram-v2\n", 0), 0u);
  const std::string diff = testing::CheckGoldenFile(Golden(GetParam(), ".mmd"), first_.mermaid);
  EXPECT_EQ(diff, "") << diff;
}

TEST_P(ReviewOutputs, DotDrawingMatchesGoldenAndIsDeterministic) {
  EXPECT_EQ(first_.dot, second_.dot);
  const std::string diff = testing::CheckGoldenFile(Golden(GetParam(), ".dot"), first_.dot);
  EXPECT_EQ(diff, "") << diff;
}

TEST_P(ReviewOutputs, DocPageMatchesGoldenAndIsDeterministic) {
  EXPECT_EQ(first_.doc, second_.doc);
  // The page embeds the very diagram `kse graph --format mermaid` draws.
  EXPECT_NE(first_.doc.find("```mermaid\n" + first_.mermaid + "```\n"), std::string::npos);
  EXPECT_EQ(first_.doc.find(KSE_SOURCE_DIR), std::string::npos) << "the page names an absolute path";
  const std::string diff = testing::CheckGoldenFile(Golden(GetParam(), ".md"), first_.doc);
  EXPECT_EQ(diff, "") << diff;
}

INSTANTIATE_TEST_SUITE_P(Models, ReviewOutputs, ::testing::ValuesIn(Models()),
                         [](const ::testing::TestParamInfo<std::string>& param) {
                           std::string name = param.param;
                           for (char& c : name) {
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           }
                           return name;
                         });

}  // namespace
}  // namespace kse
