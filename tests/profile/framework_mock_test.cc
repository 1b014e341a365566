// MockFramework: what stands in for each name of a framework profile on the console.
#include "profile/framework_mock.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "model/source_files.h"
#include "parse/profile_loader.h"

namespace kse {
namespace {

const char* const kFramework = R"yaml(name: game
description: a game
includes: ["game.h"]
instances:
  percept: {type: Percept}
  world: {type: World, storage: reference}
  score: {type: int, init: "42"}
types:
  Percept:
    members: {Glitter: bool, range: double}
  World: {cpp: "::game::World"}
constants:
  NORTH: {type: World}
  SOUTH: {type: World}
functions:
  idle: {returns: int, cpp: "bb.world.Idle()"}
  near: {returns: bool, params: [int, double], cpp: "bb.world.Near($0, $1)"}
  say: {params: [string], cpp: "bb.world.Say($0)"}
events:
  frame:
activities:
  mine: {cpp: "bb.world.Mine();"}
build:
  include_dirs: [include]
  sources: [src/game.cc]
naming:
  reserved: [Game]
)yaml";

const char* const kConsole = R"yaml(name: console
description: the console
glue:
  files:
    console_main.cc: "int main() {}\n"
build:
  host: {name: console, sources: [console_main.cc]}
)yaml";

Profile Parse(const char* text) {
  DiagnosticSink sink;
  std::optional<Profile> p = ParseProfile(text, "p.yaml", "", sink);
  EXPECT_TRUE(p.has_value()) << RenderDiagnostics(sink, SourceFiles());
  return p ? *p : Profile{};
}

TEST(FrameworkMock, StandsInForEveryNameWithTheConsoleGlueAndHost) {
  const Profile mock = MockFramework(Parse(kFramework), Parse(kConsole), {"bot", false});
  EXPECT_EQ(mock.name, "console");
  EXPECT_EQ(mock.includes, std::vector<std::string>{"bot_mock.h"});
  ASSERT_NE(mock.FindType("Percept"), nullptr);
  EXPECT_EQ(mock.FindType("Percept")->cpp, "bot_mock::Percept");
  EXPECT_EQ(mock.FindType("World")->cpp, "bot_mock::World");
  EXPECT_EQ(mock.FindConstant("NORTH")->cpp, "bot_mock::World{1}");
  EXPECT_EQ(mock.FindConstant("SOUTH")->cpp, "bot_mock::World{2}");
  // Every instance is owned (the console host binds nothing), without the framework's initialiser.
  EXPECT_FALSE(mock.FindInstance("world")->by_reference);
  EXPECT_EQ(mock.FindInstance("score")->init, "");
  ASSERT_NE(mock.FindInstance(kStubsInstance), nullptr);
  const ProfileType* stubs = mock.FindType(kStubsType);
  ASSERT_NE(stubs, nullptr);
  const std::vector<std::pair<std::string, std::string>> results = {{"idle", "int"}, {"near", "bool"}};
  EXPECT_EQ(stubs->members, results);
  EXPECT_EQ(mock.FindFunction("idle")->cpp, "bb.stubs.idle");
  EXPECT_EQ(mock.FindFunction("near")->cpp, "(static_cast<void>($0), static_cast<void>($1), bb.stubs.near)");
  EXPECT_EQ(mock.FindFunction("near")->parameter_types, (std::vector<std::string>{"int", "double"}));
  EXPECT_EQ(mock.FindFunction("say")->cpp, "static_cast<void>($0)");
  EXPECT_EQ(mock.FindActivity("mine")->cpp, "std::puts(\"activity mine\");");
  ASSERT_NE(mock.FindEvent("frame"), nullptr);
  EXPECT_TRUE(mock.build.sources.empty());
  EXPECT_TRUE(mock.build.include_dirs.empty());
  ASSERT_TRUE(mock.build.host.has_value());
  EXPECT_EQ(mock.build.host->name, "console");
  ASSERT_EQ(mock.glue.files.size(), 2u);
  EXPECT_EQ(mock.glue.files[0].path, "console_main.cc");
  EXPECT_EQ(mock.glue.files[1].path, "bot_mock.h");
  const std::string& header = mock.glue.files[1].text;
  EXPECT_NE(header.find("namespace bot_mock {"), std::string::npos) << header;
  EXPECT_NE(header.find("struct World {\n  int id = 0;\n};"), std::string::npos) << header;
  EXPECT_NE(header.find("struct Percept {\n  bool Glitter = false;\n  double range = 0.0;\n};"), std::string::npos)
      << header;
  EXPECT_NE(header.find("struct FunctionStubs {\n  int idle = 0;\n  bool near = false;\n};"), std::string::npos)
      << header;
  EXPECT_NE(std::find(mock.naming.reserved.begin(), mock.naming.reserved.end(), "Game"), mock.naming.reserved.end());
}

TEST(FrameworkMock, RealTypesKeepTheFrameworksTypesHeadersAndSources) {
  const Profile framework = Parse(kFramework);
  const Profile mock = MockFramework(framework, Parse(kConsole), {"bot", true});
  EXPECT_EQ(mock.includes, (std::vector<std::string>{"game.h", "bot_mock.h"}));
  EXPECT_EQ(mock.FindType("World")->cpp, "::game::World");
  EXPECT_EQ(mock.FindConstant("NORTH")->cpp, "NORTH");
  EXPECT_EQ(mock.FindInstance("score")->init, "42");
  EXPECT_EQ(mock.build.sources, std::vector<std::string>{"src/game.cc"});
  EXPECT_EQ(mock.build.include_dirs, std::vector<std::string>{"include"});
  // Functions and activities are still stand-ins: they would need the running framework.
  EXPECT_EQ(mock.FindFunction("idle")->cpp, "bb.stubs.idle");
  EXPECT_EQ(mock.FindActivity("mine")->cpp, "std::puts(\"activity mine\");");
  EXPECT_EQ(mock.glue.files[1].text.find("struct World"), std::string::npos);
}

}  // namespace
}  // namespace kse
