// Tests of `kse scaffold`: the skeleton binds back to every transition, updates only insert.
#include "cli/scaffold.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "chart_builder.h"
#include "cli/atomic_file.h"
#include "model/source_files.h"
#include "parse/annotations_loader.h"
#include "transform/bind_annotations.h"

namespace kse {
namespace {

const char kChart[] = R"(or m
  start start
  condition choice
  basic a
  basic b
  or box
    start start
    basic a
    end end
  end end
--
start -> choice
choice -> a
choice -> b
choice -> box
a -> end
b -> end
box -> end
box/start -> box/a
box/a -> box/end
)";

Annotations Load(const std::string& text) {
  DiagnosticSink sink;
  std::optional<Annotations> a = LoadAnnotations(text, "m.kse.yaml", sink);
  EXPECT_EQ(RenderDiagnostics(sink, SourceFiles()), "");
  return a.value_or(Annotations{});
}

TEST(Scaffold, SkeletonListsEveryTransitionInModelOrderWithLabels) {
  const std::string text = ScaffoldText(BuildChart(kChart), "m.live");
  EXPECT_EQ(text,
            "# Annotations of the model 'm' (m.live), started by `kse scaffold`.\n"
            "# Expressions are event[condition]/action; action (docs/annotations.md); empty = unguarded.\n"
            "framework: console\n"
            "\n"
            "# Blackboard variables: `name: type` (bool, int, double, string or a profile type),\n"
            "# or `name: {type: int, init: 0, doc: \"what it means\"}`.\n"
            "variables:\n"
            "\n"
            "# Events transitions wait for or raise: `name:`, or `name: {fields: {field: type}}`.\n"
            "events:\n"
            "\n"
            "# Every transition in model order; the comment gives its original Gaia labels.\n"
            "transitions:\n"
            "  \"start -> choice\": \"\"  # 0.1 -> 0.2\n"
            "  \"choice -> a\": \"\"      # 0.2 -> 0.3\n"
            "  \"choice -> b\": \"\"      # 0.2 -> 0.4\n"
            "  \"choice -> box\": \"\"    # 0.2 -> 0.5\n"
            "  \"m/a -> end\": \"\"       # 0.3 -> 0.6\n"
            "  \"b -> end\": \"\"         # 0.4 -> 0.6\n"
            "  \"box -> end\": \"\"       # 0.5 -> 0.6\n"
            "  \"start -> a\": \"\"       # 0.5.1 -> 0.5.2\n"
            "  \"box/a -> end\": \"\"     # 0.5.2 -> 0.5.3\n"
            "\n"
            "# Basic activities: empty = a user skeleton, a profile activity name, or\n"
            "# `{call: \"ns::Function\", header: \"file.h\"}`.\n"
            "activities:\n"
            "  a:\n"
            "  b:\n");
}

TEST(Scaffold, SkeletonBindsWithoutDiagnostics) {
  const Statechart chart = BuildChart(kChart);
  const Annotations a = Load(ScaffoldText(chart, "m.live"));
  ASSERT_EQ(a.transitions.size(), chart.transitions.size());
  DiagnosticSink sink;
  std::optional<Statechart> bound = BindAnnotations(chart, a, sink);
  EXPECT_EQ(RenderDiagnostics(sink, SourceFiles()), "");
  ASSERT_TRUE(bound.has_value());
  EXPECT_EQ(bound->activities.size(), 2u);
}

TEST(Scaffold, UpdateAddsOnlyWhatIsMissingAndKeepsEverythingElse) {
  const std::string text =
      "# my notes\n"
      "variables:\n"
      "  x: bool   # keep me\n"
      "\n"
      "transitions:\n"
      "    # the choice\n"
      "    \"choice -> b\": \"[x]\"\n"
      "    stale -> gone: \"[x]\"\n"
      "    box -> end: |\n"
      "      [x]\n"
      "\n"
      "# about activities\n"
      "activities:\n"
      "  b: {call: \"m::B\"}\n";
  const Statechart chart = BuildChart(kChart);
  DiagnosticSink sink;
  std::optional<Annotations> a = LoadAnnotations(text, "m.kse.yaml", sink);
  ASSERT_TRUE(a.has_value());
  const ScaffoldUpdate update = UpdateScaffold(chart, *a, text);
  EXPECT_EQ(update.error, "");
  EXPECT_EQ(update.added_transitions, 7);
  EXPECT_EQ(update.added_activities, 1);
  EXPECT_EQ(update.text,
            "# my notes\n"
            "variables:\n"
            "  x: bool   # keep me\n"
            "\n"
            "transitions:\n"
            "    # the choice\n"
            "    \"choice -> b\": \"[x]\"\n"
            "    stale -> gone: \"[x]\"\n"
            "    box -> end: |\n"
            "      [x]\n"
            "    \"start -> choice\": \"\"  # 0.1 -> 0.2\n"
            "    \"choice -> a\": \"\"      # 0.2 -> 0.3\n"
            "    \"choice -> box\": \"\"    # 0.2 -> 0.5\n"
            "    \"m/a -> end\": \"\"       # 0.3 -> 0.6\n"
            "    \"b -> end\": \"\"         # 0.4 -> 0.6\n"
            "    \"start -> a\": \"\"       # 0.5.1 -> 0.5.2\n"
            "    \"box/a -> end\": \"\"     # 0.5.2 -> 0.5.3\n"
            "\n"
            "# about activities\n"
            "activities:\n"
            "  b: {call: \"m::B\"}\n"
            "  a:\n");
  // A second update finds nothing missing and changes nothing.
  std::optional<Annotations> again = LoadAnnotations(update.text, "m.kse.yaml", sink);
  const ScaffoldUpdate second = UpdateScaffold(chart, *again, update.text);
  EXPECT_EQ(second.added_transitions, 0);
  EXPECT_EQ(second.added_activities, 0);
  EXPECT_EQ(second.text, update.text);
}

TEST(Scaffold, UpdateCreatesMissingSectionsAndReplacesAnEmptyFlowMapping) {
  const std::string text = "framework: console\ntransitions: {}  # none yet\n";
  const Statechart chart = BuildChart(kChart);
  const ScaffoldUpdate update = UpdateScaffold(chart, Load(text), text);
  EXPECT_EQ(update.error, "");
  EXPECT_EQ(update.text.substr(0, 83),
            "framework: console\ntransitions:   # none yet\n  \"start -> choice\": \"\"  # 0.1 -> 0.2\n");
  EXPECT_NE(update.text.find("\nactivities:\n  a:\n  b:\n"), std::string::npos);
  EXPECT_EQ(Load(update.text).transitions.size(), chart.transitions.size());
}

TEST(Scaffold, UpdateRefusesAFlowMappingWithEntries) {
  const std::string text = "transitions: {\"choice -> a\": \"[x]\"}\n";
  const ScaffoldUpdate update = UpdateScaffold(BuildChart(kChart), Load(text), text);
  EXPECT_EQ(update.error,
            "the 'transitions:' section is written in flow style; write it one entry per line to update it");
  EXPECT_EQ(update.text, text);
}

}  // namespace
// `kse scaffold -o FILE` writes through this: a new file, whole or not at all, never over one.
TEST(Scaffold, WriteNewFileAtomicallyCreatesAFileAndNeverReplacesOne) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "kse_scaffold_new_file";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "m.kse.yaml").string();
  bool exists = true;
  std::string error;
  ASSERT_TRUE(WriteNewFileAtomically(path, "first\n", &exists, error)) << error;
  EXPECT_FALSE(exists);
  EXPECT_FALSE(WriteNewFileAtomically(path, "second\n", &exists, error));
  EXPECT_TRUE(exists);
  std::ifstream f(path);
  std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, "first\n");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()), 1);
  std::filesystem::remove_all(dir);
}

}  // namespace kse
