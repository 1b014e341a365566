// Golden files: every bundled model x the framework it targets and x console, generated in memory twice (determinism)
// and compared with tests/golden/<framework>/<model>/. KSE_UPDATE_GOLDENS=1 rewrites them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli/pipeline.h"
#include "emit/cpp/cpp_emitter.h"
#include "profile/build_profile.h"
#include "profile/profile_search.h"

namespace kse {
namespace {

namespace fs = std::filesystem;

struct Pairing {
  std::string model;      // folder name under models/
  std::string framework;  // the model's `framework:` (else console), or console mocking it
};

std::string ReadAll(const fs::path& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

std::string Framework(const fs::path& model_dir) {
  for (const auto& entry : fs::directory_iterator(model_dir)) {
    const std::string name = entry.path().filename().string();
    if (name.size() <= 9 || name.compare(name.size() - 9, 9, ".kse.yaml") != 0) continue;
    std::istringstream lines(ReadAll(entry.path()));
    for (std::string line; std::getline(lines, line);) {
      if (line.rfind("framework:", 0) != 0) continue;
      std::string value = line.substr(10);
      value.erase(0, value.find_first_not_of(" \t\"'"));
      value.erase(value.find_last_not_of(" \t\"'\r") + 1);
      const size_t comment = value.find(" #");
      if (comment != std::string::npos) value.erase(value.find_last_not_of(" \t", comment) + 1);
      if (!value.empty()) return value;
    }
  }
  return "console";
}

std::vector<Pairing> Pairings() {
  std::vector<Pairing> out;
  for (const auto& entry : fs::directory_iterator(fs::path(KSE_SOURCE_DIR) / "models")) {
    if (!entry.is_directory()) continue;
    const std::string model = entry.path().filename().string();
    const std::string framework = Framework(entry.path());
    out.push_back({model, framework});
    // Every model also builds for the console, its framework mocked (docs/profiles.md).
    if (framework != "console") out.push_back({model, "console"});
  }
  std::sort(out.begin(), out.end(), [](const Pairing& a, const Pairing& b) {
    return a.model != b.model ? a.model < b.model : a.framework < b.framework;
  });
  return out;
}

/// The first differing line of two texts, with its number, for a readable failure.
std::string FirstDifference(const std::string& want, const std::string& got) {
  std::istringstream a(want);
  std::istringstream b(got);
  std::string la;
  std::string lb;
  for (int line = 1;; ++line) {
    const bool ea = !std::getline(a, la);
    const bool eb = !std::getline(b, lb);
    if (ea && eb) return "no difference";
    if (ea != eb || la != lb) {
      return "line " + std::to_string(line) + ":\n- " + (ea ? "<end of file>" : la) + "\n+ " + (eb ? "<end of file>" : lb);
    }
  }
}

bool Generate(const Pairing& p, OutputContext& out, std::string* errors) {
  DiagnosticSink sink;
  SourceFiles sources;
  // The model path as a user in the source tree would give it: diagnostics only, never in the output.
  PipelineResult result = RunPipeline(std::string(KSE_SOURCE_DIR) + "/models/" + p.model, sources, sink, p.framework);
  std::optional<Profile> profile;
  if (!sink.has_errors() && result.chart) {
    profile = LoadBuildProfile(*result.chart, p.framework, result.profile, DefaultProfileSearchPath({}), sources, sink);
  }
  const bool ok = profile && !sink.has_errors() && NewCppEmitter()->Generate(*result.chart, *profile, out, sink);
  *errors = RenderDiagnostics(sink, sources);
  return ok && !sink.has_errors();
}

class Golden : public testing::TestWithParam<Pairing> {};

TEST_P(Golden, GeneratedCodeMatchesTheGoldenFilesAndIsDeterministic) {
  const Pairing& p = GetParam();
  OutputContext first;
  OutputContext second;
  std::string errors;
  ASSERT_TRUE(Generate(p, first, &errors)) << errors;
  ASSERT_TRUE(Generate(p, second, &errors)) << errors;
  EXPECT_EQ(first.files(), second.files()) << "two runs generated different bytes";

  const fs::path dir = fs::path(KSE_GOLDEN_DIR) / p.framework / p.model;
  const char* update = std::getenv("KSE_UPDATE_GOLDENS");
  if (update != nullptr && std::string(update) == "1") {
    fs::remove_all(dir);
    for (const auto& [path, text] : first.files()) {
      fs::create_directories((dir / path).parent_path());
      std::ofstream(dir / path, std::ios::binary) << text;
    }
    return;
  }
  ASSERT_TRUE(fs::is_directory(dir)) << dir << " is missing; run KSE_UPDATE_GOLDENS=1 ctest -R Golden";
  for (const auto& [path, text] : first.files()) {
    const fs::path golden = dir / path;
    ASSERT_TRUE(fs::exists(golden)) << golden << " is missing; run KSE_UPDATE_GOLDENS=1 ctest -R Golden";
    const std::string want = ReadAll(golden);
    EXPECT_EQ(want, text) << path << " differs from its golden file at " << FirstDifference(want, text)
                          << "\n(refresh with KSE_UPDATE_GOLDENS=1 ctest -R Golden)";
  }
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    const std::string rel = fs::relative(entry.path(), dir).generic_string();
    EXPECT_EQ(first.files().count(rel), 1u) << "stale golden file " << rel << " is no longer generated";
  }
}

INSTANTIATE_TEST_SUITE_P(Models, Golden, testing::ValuesIn(Pairings()), [](const testing::TestParamInfo<Pairing>& param) {
  std::string name = param.param.framework + "_" + param.param.model;
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
});

}  // namespace
}  // namespace kse
