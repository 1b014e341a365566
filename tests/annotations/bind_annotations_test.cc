// Tests of the bind-annotations pass: key resolution by path suffix, indexes, errors, activities.
#include "transform/bind_annotations.h"

#include <gtest/gtest.h>

#include <string>

#include "chart_builder.h"
#include "model/source_files.h"
#include "parse/annotations_loader.h"

namespace kse {
namespace {

// wumpie's shape (docs/gaia-templates.md), with two transitions forward -> end to exercise `#N`.
const char kWumpie[] = R"(or wumpie
  start start
  basic init
  or (Play|NoPlay)+
    start start
    or (Play|NoPlay)
      start start
      condition choice
      or Play
        start start
        basic percept
        or Move
          start start
          condition choice
          basic forward
          basic turnLeft
          basic grab
          end end
        end end
      basic NoPlay
      end end
    end end
  end end
--
start -> init
init -> (Play|NoPlay)+
(Play|NoPlay)+/start -> (Play|NoPlay)+/(Play|NoPlay)
(Play|NoPlay)+/(Play|NoPlay) -> (Play|NoPlay)+/(Play|NoPlay)
(Play|NoPlay)+/(Play|NoPlay) -> (Play|NoPlay)+/end
(Play|NoPlay)+/(Play|NoPlay)/start -> (Play|NoPlay)+/(Play|NoPlay)/choice
(Play|NoPlay)+/(Play|NoPlay)/choice -> (Play|NoPlay)+/(Play|NoPlay)/Play
(Play|NoPlay)+/(Play|NoPlay)/choice -> (Play|NoPlay)+/(Play|NoPlay)/NoPlay
(Play|NoPlay)+/(Play|NoPlay)/Play/start -> (Play|NoPlay)+/(Play|NoPlay)/Play/percept
(Play|NoPlay)+/(Play|NoPlay)/Play/Move/start -> (Play|NoPlay)+/(Play|NoPlay)/Play/Move/choice
(Play|NoPlay)+/(Play|NoPlay)/Play/Move/choice -> (Play|NoPlay)+/(Play|NoPlay)/Play/Move/turnLeft
(Play|NoPlay)+/(Play|NoPlay)/Play/Move/forward -> (Play|NoPlay)+/(Play|NoPlay)/Play/Move/end
(Play|NoPlay)+/(Play|NoPlay)/Play/Move/forward -> (Play|NoPlay)+/(Play|NoPlay)/Play/Move/end
)";

struct Bound {
  std::optional<Statechart> chart;
  std::string diagnostics;
};

Bound Bind(const std::string& yaml) {
  DiagnosticSink sink;
  std::optional<Annotations> a = LoadAnnotations(yaml, "m.kse.yaml", sink);
  EXPECT_TRUE(a.has_value());
  Bound b;
  if (a) b.chart = BindAnnotations(BuildChart(kWumpie), *a, sink);
  b.diagnostics = RenderDiagnostics(sink, SourceFiles());
  return b;
}

const Transition* Find(const Statechart& chart, const std::string& source, const std::string& target) {
  for (const Transition& t : chart.transitions) {
    if (chart.Path(t.source) == source && chart.Path(t.target) == target) return &t;
  }
  return nullptr;
}

TEST(BindAnnotations, UniqueSuffixesAndFullPathsResolve) {
  Bound b = Bind(
      "transitions:\n"
      "  choice -> turnLeft: \"[x]/y = 1\"\n"
      "  Play/start -> percept: 'ev'\n"
      "  wumpie/start -> wumpie/init: /TimeoutAction.t.5\n");
  EXPECT_EQ(b.diagnostics, "");
  ASSERT_TRUE(b.chart.has_value());
  const Transition* t = Find(*b.chart, "wumpie/(Play|NoPlay)+/(Play|NoPlay)/Play/Move/choice",
                             "wumpie/(Play|NoPlay)+/(Play|NoPlay)/Play/Move/turnLeft");
  ASSERT_NE(t, nullptr);
  ASSERT_TRUE(t->expr.has_value());
  EXPECT_EQ(t->expr_text, "[x]/y = 1");
  EXPECT_EQ(t->expr_origin.begin.line, 2);
  EXPECT_EQ(t->expr_origin.begin.column, 24);
  EXPECT_EQ(Find(*b.chart, "wumpie/start", "wumpie/init")->expr_text, "/TimeoutAction.t.5");
  EXPECT_EQ(b.chart->annotations_file, "m.kse.yaml");
}

TEST(BindAnnotations, LongerSuffixResolvesTheSameTransition) {
  Bound b = Bind("transitions:\n  Move/choice -> turnLeft: '[x]'\n");
  EXPECT_EQ(b.diagnostics, "");
  EXPECT_EQ(Find(*b.chart, "wumpie/(Play|NoPlay)+/(Play|NoPlay)/Play/Move/choice",
                 "wumpie/(Play|NoPlay)+/(Play|NoPlay)/Play/Move/turnLeft")
                ->expr_text,
            "[x]");
}

TEST(BindAnnotations, AmbiguousKeyListsTheCandidates) {
  Bound b = Bind("transitions:\n  start -> choice: '[x]'\n");
  EXPECT_EQ(b.diagnostics,
            "m.kse.yaml:2:3: error: ambiguous transition key 'start -> choice': it matches "
            "'(Play|NoPlay)/start -> choice' and 'Move/start -> choice'\n");
}

TEST(BindAnnotations, UnknownStateSuggestsTheClosest) {
  Bound b = Bind("transitions:\n  choice -> turnLft: '[x]'\n");
  EXPECT_EQ(b.diagnostics,
            "m.kse.yaml:2:3: error: unknown state 'turnLft' in transition key 'choice -> turnLft'; did you mean "
            "'turnLeft'?\n");
}

TEST(BindAnnotations, StaleKeyIsAWarningThatListsTransitionsFromTheSource) {
  Bound b = Bind("transitions:\n  Move/choice -> percept: '[x]'\n");
  EXPECT_EQ(b.diagnostics,
            "m.kse.yaml:2:3: warning: annotation key 'Move/choice -> percept' matches no transition (stale); "
            "transitions from 'Move/choice': 'choice -> turnLeft'\n");
}

TEST(BindAnnotations, IndexTellsApartTransitionsOfOnePair) {
  Bound b = Bind("transitions:\n  'forward -> end #2': '[b]'\n  'forward -> end #1': '[a]'\n");
  EXPECT_EQ(b.diagnostics, "");
  std::vector<std::string> texts;
  for (const Transition& t : b.chart->transitions) {
    if (b.chart->state(t.source).name == "forward") texts.push_back(t.expr_text);
  }
  EXPECT_EQ(texts, (std::vector<std::string>{"[a]", "[b]"}));
}

TEST(BindAnnotations, PairWithoutIndexIsAnError) {
  Bound b = Bind("transitions:\n  forward -> end: '[a]'\n  'forward -> end #3': '[a]'\n");
  EXPECT_EQ(b.diagnostics,
            "m.kse.yaml:2:3: error: transition key 'forward -> end' matches 2 transitions between the same states; "
            "add '#1' to '#2' as `kse scaffold` prints\n"
            "m.kse.yaml:3:3: error: transition key 'forward -> end #3': no transition #3 joins these states\n");
}

TEST(BindAnnotations, TwoKeysForOneTransitionIsAnError) {
  Bound b = Bind("transitions:\n  choice -> turnLeft: '[a]'\n  Move/choice -> Move/turnLeft: '[b]'\n");
  EXPECT_EQ(b.diagnostics,
            "m.kse.yaml:3:3: error: transition 'choice -> turnLeft' is already annotated on line 2\n");
}

TEST(BindAnnotations, ActivitiesMustNameABasicState) {
  Bound b = Bind("activities:\n  grab: Grab\n  grabb: Grab\n  Move: Grab\n");
  EXPECT_EQ(b.diagnostics,
            "m.kse.yaml:3:3: error: activity 'grabb' is not a basic state of the model; did you mean 'grab'?\n"
            "m.kse.yaml:4:3: error: activity 'Move' is not a basic state of the model\n");
  ASSERT_EQ(b.chart->activities.size(), 1u);
  EXPECT_EQ(b.chart->activities[0].target, "Grab");
}

TEST(BindAnnotations, VariablesEventsAndFrameworkAreCopied) {
  Bound b = Bind("framework: wumpus\nvariables: {gold: bool}\nevents: [bump]\n");
  EXPECT_EQ(b.diagnostics, "");
  EXPECT_EQ(b.chart->framework, "wumpus");
  ASSERT_EQ(b.chart->variables.size(), 1u);
  ASSERT_EQ(b.chart->events.size(), 1u);
}

TEST(TransitionKeys, ShortestUniqueKeysInModelOrder) {
  const std::vector<std::string> keys = TransitionKeys(BuildChart(kWumpie));
  EXPECT_EQ(keys, (std::vector<std::string>{
                      "start -> init",
                      "init -> (Play|NoPlay)+",
                      "start -> (Play|NoPlay)",
                      "(Play|NoPlay) -> (Play|NoPlay)",
                      "(Play|NoPlay) -> end",
                      "(Play|NoPlay)/start -> choice",
                      "choice -> Play",
                      "choice -> NoPlay",
                      "start -> percept",
                      "Move/start -> choice",
                      "choice -> turnLeft",
                      "forward -> end #1",
                      "forward -> end #2",
                  }));
  // Every printed key binds back to its own transition.
  const Statechart chart = BuildChart(kWumpie);
  for (size_t i = 0; i < keys.size(); ++i) {
    std::string s;
    std::string t;
    int index = 0;
    ASSERT_TRUE(SplitTransitionKey(keys[i], s, t, index));
    EXPECT_EQ(MatchTransitionKey(chart, s, t, index), std::vector<size_t>{i}) << keys[i];
  }
}

TEST(TransitionKeys, RepeatedStateNamesAreNotIndexes) {
  const Statechart chart = BuildChart("or m\n  start start\n  basic a\n  basic a#2\n  end end\n--\n"
                                      "start -> a\na -> a#2\na#2 -> end\n");
  EXPECT_EQ(TransitionKeys(chart), (std::vector<std::string>{"start -> a", "a -> a#2", "a#2 -> end"}));
  DiagnosticSink sink;
  std::optional<Annotations> a = LoadAnnotations("transitions:\n  'a -> a#2': '[x]'\n", "m.kse.yaml", sink);
  std::optional<Statechart> bound = BindAnnotations(chart, *a, sink);
  EXPECT_EQ(RenderDiagnostics(sink, SourceFiles()), "");
  EXPECT_EQ(bound->transitions[1].expr_text, "[x]");
}

TEST(PathMatches, WholeComponentsOnly) {
  EXPECT_TRUE(PathMatches("a/b/choice", "choice"));
  EXPECT_TRUE(PathMatches("a/b/choice", "b/choice"));
  EXPECT_TRUE(PathMatches("a/b/choice", "a/b/choice"));
  EXPECT_FALSE(PathMatches("a/b/choice", "oice"));
  EXPECT_FALSE(PathMatches("a/b/choice", "a/b"));
}

}  // namespace
}  // namespace kse
