// The profile reader: every schema field, and exact-text diagnostics for every kind of mistake.
#include "parse/profile_loader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "model/source_files.h"

namespace kse {
namespace {

// Renders the diagnostics without source lines: one `file:line:col: error: message` per line.
std::string Errors(const std::string& text) {
  DiagnosticSink sink;
  EXPECT_FALSE(ParseProfile(text, "p.yaml", "", sink).has_value());
  return RenderDiagnostics(sink, SourceFiles());
}

const char* const kFull = R"yaml(name: wumpus
description: the Wumpus World Simulator
includes: ["Percept.h", "<vector>"]
instances:
  percept: {type: Percept, doc: the current percept}
  action: {type: Action, access: write, init: GOFORWARD}
  world: {type: World, storage: reference}
types:
  Percept:
    members: {Stench: bool, Breeze: bool}
  Action: {cpp: "::Action"}
  World:
constants:
  GOFORWARD: {type: Action}
functions:
  Distance: {returns: double, params: [int, int], doc: manhattan}
  Log: {params: [string], cpp: "std::puts($0.c_str())"}
events:
  Hit: {fields: {damage: int}}
  Reset:
activities:
  GoForward: "bb.action = GOFORWARD;"
  Grab: {cpp: "bb.action = GRAB;", doc: take the gold}
glue:
  entry: "Action Agent::Process(Percept&)"
  files:
    Agent.h: "#include \"$behavior_header$\"\nstruct Agent { $behavior$ b; int cost = 1$$; };\n"
build:
  include_dirs: [include]
  sources: [src/world.cc]
  packages: [Threads]
  libraries: [Threads::Threads]
  definitions: [KSE_WUMPUS=1]
  host: {name: wumpsim, sources: [src/main.cc]}
naming: {header_suffix: .hpp, source_suffix: .cpp, reserved: [Agent]}
options: {line_directives: true}
)yaml";

TEST(ProfileLoader, ReadsEveryField) {
  DiagnosticSink sink;
  std::optional<Profile> p = ParseProfile(kFull, "p.yaml", "", sink);
  ASSERT_TRUE(p.has_value()) << RenderDiagnostics(sink, SourceFiles());
  EXPECT_EQ(p->name, "wumpus");
  EXPECT_EQ(p->includes, (std::vector<std::string>{"Percept.h", "<vector>"}));
  ASSERT_EQ(p->instances.size(), 3u);
  EXPECT_EQ(p->instances[0].name, "percept");
  EXPECT_FALSE(p->instances[0].writable);
  EXPECT_FALSE(p->instances[0].by_reference);
  EXPECT_EQ(p->instances[0].origin.begin.line, 5);
  EXPECT_EQ(p->instances[0].origin.begin.column, 3);
  EXPECT_TRUE(p->instances[1].writable);
  EXPECT_EQ(p->instances[1].init, "GOFORWARD");
  EXPECT_TRUE(p->instances[2].by_reference);
  ASSERT_NE(p->FindType("Percept"), nullptr);
  EXPECT_EQ(p->FindType("Percept")->members.size(), 2u);
  EXPECT_EQ(p->FindType("Action")->cpp, "::Action");
  EXPECT_EQ(p->FindType("World")->cpp, "World");
  EXPECT_EQ(p->FindConstant("GOFORWARD")->cpp, "GOFORWARD");
  EXPECT_EQ(p->FindFunction("Distance")->cpp, "Distance($0, $1)");
  EXPECT_EQ(p->FindFunction("Distance")->return_type, "double");
  EXPECT_EQ(p->FindFunction("Log")->return_type, "void");
  EXPECT_EQ(p->FindEvent("Hit")->fields.size(), 1u);
  EXPECT_NE(p->FindEvent("Reset"), nullptr);
  EXPECT_EQ(p->FindActivity("GoForward")->cpp, "bb.action = GOFORWARD;");
  EXPECT_EQ(p->FindActivity("Grab")->doc, "take the gold");
  EXPECT_EQ(p->glue.entry, "Action Agent::Process(Percept&)");
  ASSERT_EQ(p->glue.files.size(), 1u);
  EXPECT_EQ(p->glue.files[0].path, "Agent.h");
  EXPECT_EQ(p->build.sources, std::vector<std::string>{"src/world.cc"});
  ASSERT_TRUE(p->build.host.has_value());
  EXPECT_EQ(p->build.host->name, "wumpsim");
  EXPECT_EQ(p->naming.header_suffix, ".hpp");
  EXPECT_TRUE(p->line_directives);
}

TEST(ProfileLoader, RequiresNameAndDescription) {
  EXPECT_EQ(Errors("includes: []\n"),
            "p.yaml:1:1: error: the profile has no 'name'\n"
            "p.yaml:1:1: error: the profile has no 'description'\n");
}

TEST(ProfileLoader, UnknownKeySuggestsTheClosest) {
  EXPECT_EQ(Errors("name: x\ndescription: d\ninstnces: {}\n"),
            "p.yaml:3:1: error: unknown key 'instnces' in the profile; did you mean 'instances'?\n");
  EXPECT_EQ(Errors("name: x\ndescription: d\ninstances:\n  a: {type: int, acess: write}\n"),
            "p.yaml:4:18: error: unknown key 'acess' in instance 'a'; did you mean 'access'?\n");
}

TEST(ProfileLoader, DuplicateKeysAreErrors) {
  EXPECT_EQ(Errors("name: x\ndescription: d\nactivities:\n  A: \"f();\"\n  A: \"g();\"\n"),
            "p.yaml:5:3: error: duplicate key 'A' in 'activities'; the first is on line 4\n");
}

TEST(ProfileLoader, WrongYamlTypes) {
  EXPECT_EQ(Errors("name: x\ndescription: d\nincludes: a.h\n"),
            "p.yaml:3:11: error: 'includes' must be a list, found a scalar\n");
  EXPECT_EQ(Errors("name: x\ndescription: [d]\n"),
            "p.yaml:2:14: error: 'description' must be a string, found a list\n");
  EXPECT_EQ(Errors("name: x\ndescription: d\noptions: {line_directives: maybe}\n"),
            "p.yaml:3:28: error: 'line_directives' must be true or false\n");
}

TEST(ProfileLoader, ChoicesSuggestTheClosest) {
  EXPECT_EQ(Errors("name: x\ndescription: d\ninstances:\n  a: {type: int, storage: refrence}\n"),
            "p.yaml:4:27: error: 'storage' must be one of 'value', 'reference', found 'refrence'; "
            "did you mean 'reference'?\n");
}

TEST(ProfileLoader, NamesMustBeSafeIdentifiers) {
  EXPECT_EQ(Errors("name: x\ndescription: d\ninstances:\n  class: {type: int}\n"),
            "p.yaml:4:3: error: instance name 'class' is a C++ keyword\n");
  EXPECT_EQ(Errors("name: x\ndescription: d\nactivities:\n  \"a; system(x)\": \"f();\"\n"),
            "p.yaml:4:3: error: activity name 'a; system(x)' is not a C++ identifier (letters, digits and "
            "'_', not starting with a digit)\n");
}

TEST(ProfileLoader, UnknownTypesAreErrors) {
  EXPECT_EQ(Errors("name: x\ndescription: d\ninstances:\n  p: {type: Percet}\ntypes:\n  Percept:\n"),
            "p.yaml:4:13: error: unknown type 'Percet' for instance 'p' (declare it under 'types'); "
            "did you mean 'Percept'?\n");
  EXPECT_EQ(Errors("name: x\ndescription: d\nfunctions:\n  f: {params: [void]}\n"),
            "p.yaml:4:16: error: unknown type 'void' for a parameter of function 'f' (declare it under 'types')\n");
}

TEST(ProfileLoader, GluePlaceholdersAreChecked) {
  EXPECT_EQ(Errors("name: x\ndescription: d\nglue:\n  files:\n    a.h: \"$behaviour$\"\n"),
            "p.yaml:5:10: error: unknown glue placeholder '$behaviour$'; did you mean '$behavior$'?\n");
  EXPECT_EQ(Errors("name: x\ndescription: d\nglue:\n  files:\n    a.h: \"cost $ 3\"\n"),
            "p.yaml:5:10: error: glue template has an unmatched '$' (write '$$' for a literal '$')\n");
}

TEST(ProfileLoader, PathsStayInsideTheirFolder) {
  EXPECT_EQ(Errors("name: x\ndescription: d\nglue:\n  files:\n    ../evil.h: \"\"\n"),
            "p.yaml:5:5: error: glue file '../evil.h' must be a relative path inside the folder (no '..', no "
            "leading '/')\n");
  EXPECT_EQ(Errors("name: x\ndescription: d\nbuild:\n  sources: [/etc/passwd]\n"),
            "p.yaml:4:13: error: path '/etc/passwd' must be a relative path inside the folder (no '..', no "
            "leading '/')\n");
}

TEST(ProfileLoader, ExpressionNamesMustNotCollide) {
  EXPECT_EQ(Errors("name: x\ndescription: d\ninstances:\n  a: {type: int}\nconstants:\n  a: {type: int}\n"),
            "p.yaml:6:3: error: constant 'a' has the same name as instance 'a'\n");
}

TEST(ProfileLoader, InvalidYamlIsReportedWithItsPosition) {
  EXPECT_EQ(Errors("name: x\ndescription: [d\n"), "p.yaml:3:1: error: invalid YAML: end of sequence flow not found\n");
}

TEST(ProfileLoader, NameMustMatchTheFolder) {
  DiagnosticSink sink;
  EXPECT_FALSE(ParseProfile("name: x\ndescription: d\n", "p.yaml", "frameworks/y", sink).has_value());
  EXPECT_EQ(RenderDiagnostics(sink, SourceFiles()),
            "p.yaml:1:7: error: profile name 'x' differs from its folder name 'y'\n");
}

TEST(ProfileLoader, BundledProfilesAreValid) {
  const ProfileSearchPath path{{std::string(KSE_SOURCE_DIR) + "/frameworks"}};
  const auto profiles = ListProfileFiles(path);
  ASSERT_FALSE(profiles.empty());
  for (const auto& [name, file] : profiles) {
    DiagnosticSink sink;
    EXPECT_TRUE(LoadProfileFile(file, "frameworks/" + name + "/profile.yaml", sink).has_value())
        << RenderDiagnostics(sink, SourceFiles());
  }
}

TEST(ProfileLoader, FindsProfilesOnTheSearchPathInOrder) {
  namespace fs = std::filesystem;
  const fs::path root = fs::path(testing::TempDir()) / "kse_profile_search";
  fs::remove_all(root);
  fs::create_directories(root / "a" / "demo");
  fs::create_directories(root / "b" / "demo");
  fs::create_directories(root / "b" / "other");
  std::ofstream(root / "a" / "demo" / "profile.yaml") << "name: demo\ndescription: d\n";
  std::ofstream(root / "b" / "demo" / "profile.yaml") << "name: demo\ndescription: d\n";
  std::ofstream(root / "b" / "other" / "profile.yaml") << "name: other\ndescription: d\n";
  const ProfileSearchPath path{{(root / "a").string(), (root / "b").string()}};
  EXPECT_EQ(FindProfileFile("demo", path), (root / "a" / "demo" / "profile.yaml").string());
  EXPECT_EQ(FindProfileFile("../b/demo", path), "");
  EXPECT_EQ(FindProfileFile("missing", path), "");
  const auto all = ListProfileFiles(path);
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0].first, "demo");
  EXPECT_EQ(all[1].first, "other");
  fs::remove_all(root);
}

}  // namespace
}  // namespace kse
