// frameworks/starcraft/profile.yaml: it loads without diagnostics and offers what the bots need.
#include <gtest/gtest.h>

#include <string>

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

}  // namespace
}  // namespace kse
