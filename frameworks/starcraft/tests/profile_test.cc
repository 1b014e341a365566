// frameworks/starcraft/profile.yaml: it loads without diagnostics and offers what the bots need.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "model/diagnostics.h"
#include "parse/profile_loader.h"

namespace kse {
namespace {

std::string Render(const DiagnosticSink& sink) {
  std::string out;
  for (const Diagnostic& d : sink.diagnostics()) {
    out += d.range.file + ":" + std::to_string(d.range.begin.line) + ":" + std::to_string(d.range.begin.column) +
           ": " + d.message + "\n";
  }
  return out;
}

TEST(StarcraftProfileTest, LoadsWithoutDiagnosticsAndOffersTheEconomyVocabulary) {
  DiagnosticSink sink;
  const std::string file = std::string(KSE_STARCRAFT_DIR) + "/profile.yaml";
  std::optional<Profile> p = LoadProfileFile(file, "profile.yaml", sink);
  ASSERT_TRUE(p.has_value()) << Render(sink);
  EXPECT_TRUE(sink.diagnostics().empty()) << Render(sink);
  EXPECT_EQ(p->name, "starcraft");
  for (const char* a : {"gatherIdleWorkers", "trainWorker", "buildSupply", "idle"}) {
    EXPECT_NE(p->FindActivity(a), nullptr) << a;
  }
  for (const char* f : {"idleWorkers", "minerals", "supplyLeft", "pendingSupply", "workers"}) {
    ASSERT_NE(p->FindFunction(f), nullptr) << f;
    EXPECT_EQ(p->FindFunction(f)->return_type, "int") << f;
  }
  for (const char* e : {"unitCompleted", "unitDestroyed", "workerCompleted", "gameEnded"}) {
    EXPECT_NE(p->FindEvent(e), nullptr) << e;
  }
  ASSERT_NE(p->FindInstance("game"), nullptr);
  EXPECT_EQ(p->FindInstance("game")->type, "GameState");
  ASSERT_EQ(p->glue.files.size(), 2u);
  EXPECT_NE(p->glue.files[1].text.find("newAIModule"), std::string::npos);
  EXPECT_NE(p->glue.files[1].text.find("gameInit"), std::string::npos);
}

TEST(StarcraftProfileTest, BuildsTheGlueThatExportsNewAIModuleAsALoadableModule) {
  DiagnosticSink sink;
  std::optional<Profile> p = LoadProfileFile(std::string(KSE_STARCRAFT_DIR) + "/profile.yaml", "profile.yaml", sink);
  ASSERT_TRUE(p.has_value()) << Render(sink);
  ASSERT_TRUE(p->build.module.has_value());
  EXPECT_EQ(p->build.module->sources, std::vector<std::string>{"bwapi_module.cc"});
  ASSERT_TRUE(p->build.host.has_value());
  EXPECT_EQ(p->build.host->name, "bwapi_standin_host");
}

TEST(StarcraftProfileTest, AModuleWithoutSourcesOrWithAnUnknownKeyIsAnError) {
  DiagnosticSink sink;
  EXPECT_FALSE(ParseProfile("name: x\ndescription: d\nbuild:\n  module: {libraries: [dl]}\n", "p.yaml", "", sink).has_value());
  EXPECT_EQ(Render(sink), "p.yaml:4:3: 'module' has no 'sources'\n");
  DiagnosticSink sink2;
  EXPECT_FALSE(ParseProfile("name: x\ndescription: d\nbuild:\n  module: {sources: [m.cc], name: y}\n", "p.yaml", "", sink2).has_value());
  EXPECT_NE(Render(sink2).find("name"), std::string::npos) << Render(sink2);
}

}  // namespace
}  // namespace kse
