// Tests of LoadAnnotations: the .kse.yaml schema, positions of diagnostics, duplicate keys.
#include "parse/annotations_loader.h"

#include <gtest/gtest.h>

#include <string>

#include "model/source_files.h"

namespace kse {
namespace {

struct Loaded {
  std::optional<Annotations> annotations;
  std::string diagnostics;  // rendered without source lines
};

Loaded Load(const std::string& text) {
  DiagnosticSink sink;
  Loaded result;
  result.annotations = LoadAnnotations(text, "m.kse.yaml", sink);
  result.diagnostics = RenderDiagnostics(sink, SourceFiles());
  return result;
}

TEST(AnnotationsLoader, ReadsEverySection) {
  Loaded l = Load(
      "framework: console\n"
      "variables:\n"
      "  glitter: bool\n"
      "  posX: {type: int, init: 1, doc: column}\n"
      "  name:\n"
      "    type: string\n"
      "    init: 'a\"b'\n"
      "events: [bump, scream]\n"
      "transitions:\n"
      "  \"choice -> grab\": \"[glitter]/posX += 1\"\n"
      "  'Move/choice -> turnLeft #2': bump\n"
      "  start -> init:\n"
      "activities:\n"
      "  grab: Grab\n"
      "  climb: {call: \"hunter::Climb\", header: \"hunter/climb.h\"}\n"
      "  init:\n");
  EXPECT_EQ(l.diagnostics, "");
  ASSERT_TRUE(l.annotations.has_value());
  const Annotations& a = *l.annotations;
  EXPECT_EQ(a.framework, "console");
  ASSERT_EQ(a.variables.size(), 3u);
  EXPECT_EQ(a.variables[0].type, "bool");
  EXPECT_FALSE(a.variables[0].init.has_value());
  EXPECT_EQ(a.variables[1].init, "1");
  EXPECT_EQ(a.variables[1].doc, "column");
  EXPECT_EQ(a.variables[2].init, "\"a\\\"b\"");
  EXPECT_EQ(a.variables[1].origin.begin.line, 4);
  EXPECT_EQ(a.variables[1].origin.begin.column, 3);
  ASSERT_EQ(a.events.size(), 2u);
  EXPECT_EQ(a.events[1].name, "scream");
  ASSERT_EQ(a.transitions.size(), 3u);
  EXPECT_EQ(a.transitions[0].source_ref, "choice");
  EXPECT_EQ(a.transitions[0].target_ref, "grab");
  EXPECT_EQ(a.transitions[0].index, 0);
  ASSERT_TRUE(a.transitions[0].expr.has_value());
  EXPECT_EQ(FormatTransExpr(*a.transitions[0].expr), "[glitter]/posX += 1");
  EXPECT_EQ(a.transitions[1].source_ref, "Move/choice");
  EXPECT_EQ(a.transitions[1].index, 2);
  EXPECT_TRUE(a.transitions[2].expr->empty());
  ASSERT_EQ(a.activities.size(), 3u);
  EXPECT_EQ(a.activities[0].kind, ActivityBinding::Kind::kProfile);
  EXPECT_EQ(a.activities[1].kind, ActivityBinding::Kind::kUser);
  EXPECT_EQ(a.activities[1].target, "hunter::Climb");
  EXPECT_EQ(a.activities[1].header, "hunter/climb.h");
  EXPECT_EQ(a.activities[2].kind, ActivityBinding::Kind::kSkeleton);
}

TEST(AnnotationsLoader, EmptyFileIsValid) {
  Loaded l = Load("# nothing yet\n");
  EXPECT_EQ(l.diagnostics, "");
  ASSERT_TRUE(l.annotations.has_value());
  EXPECT_TRUE(l.annotations->transitions.empty());
}

TEST(AnnotationsLoader, EventsMayHavePayloadFields) {
  Loaded l = Load("events:\n  seen: {fields: {distance: double}}\n  lost:\n");
  EXPECT_EQ(l.diagnostics, "");
  ASSERT_EQ(l.annotations->events.size(), 2u);
  ASSERT_EQ(l.annotations->events[0].fields.size(), 1u);
  EXPECT_EQ(l.annotations->events[0].fields[0].second, "double");
}

TEST(AnnotationsLoader, ExpressionErrorsPointInsideTheQuotedScalar) {
  Loaded l = Load("transitions:\n  \"a -> b\": \"[x && ]\"\n");
  EXPECT_EQ(l.diagnostics, "m.kse.yaml:2:20: error: syntax error in transition expression: unexpected ']'\n");
}

TEST(AnnotationsLoader, ExpressionErrorsPointInsideAPlainScalar) {
  Loaded l = Load("transitions:\n  a -> b: ev[x &&]\n");
  EXPECT_EQ(l.diagnostics, "m.kse.yaml:2:18: error: syntax error in transition expression: unexpected ']'\n");
}

TEST(AnnotationsLoader, ExpressionErrorsPointInsideABlockScalar) {
  Loaded l = Load("transitions:\n  a -> b: |\n    [x &&]\n");
  EXPECT_EQ(l.diagnostics, "m.kse.yaml:3:10: error: syntax error in transition expression: unexpected ']'\n");
}

TEST(AnnotationsLoader, UnknownKeysSuggestTheClosest) {
  Loaded l = Load("framwork: console\nvariables:\n  x: {type: int, iinit: 2}\n");
  EXPECT_EQ(l.diagnostics,
            "m.kse.yaml:1:1: error: unknown key 'framwork'; did you mean 'framework'? (expected 'framework', "
            "'types', 'variables', 'events', 'roles', 'transitions' and 'activities')\n"
            "m.kse.yaml:3:18: error: unknown key 'iinit'; did you mean 'init'? (expected 'type', 'init' and 'doc')\n");
}

TEST(AnnotationsLoader, DuplicateKeysAreReported) {
  Loaded l = Load("variables:\n  x: int\n  y: bool\n  x: double\ntransitions:\n  a -> b: ''\n  a -> b: '[x]'\n");
  EXPECT_EQ(l.diagnostics,
            "m.kse.yaml:4:3: error: duplicate key 'x'; the first is on line 2\n"
            "m.kse.yaml:7:3: error: duplicate key 'a -> b'; the first is on line 6\n");
  ASSERT_EQ(l.annotations->variables.size(), 2u);
  EXPECT_EQ(l.annotations->variables[0].type, "int");
}

TEST(AnnotationsLoader, UnquotedBracketIsExplained) {
  Loaded l = Load("transitions:\n  a -> b: [x]\n");
  EXPECT_EQ(l.diagnostics, "m.kse.yaml:2:11: error: the expression of 'a -> b' must be a string; quote it: YAML "
                           "reads an unquoted '[' as a list\n");
}

TEST(AnnotationsLoader, BadKeysAndNames) {
  Loaded l = Load("variables:\n  2x: int\n  raise: bool\ntransitions:\n  a to b: ''\n  'a -> b #0': ''\n");
  EXPECT_EQ(l.diagnostics,
            "m.kse.yaml:2:3: error: variable name '2x' is not an identifier ([A-Za-z_][A-Za-z0-9_]*)\n"
            "m.kse.yaml:3:3: error: variable name 'raise' is reserved in transition expressions\n"
            "m.kse.yaml:5:3: error: transition key 'a to b' must be 'SOURCE -> TARGET', optionally followed by '#N'\n"
            "m.kse.yaml:6:3: error: transition key 'a -> b #0' must be 'SOURCE -> TARGET', optionally followed by "
            "'#N'\n");
}

TEST(AnnotationsLoader, InitialValuesAreCheckedAgainstTheType) {
  Loaded l = Load(
      "variables:\n"
      "  a: {type: bool, init: yes}\n"
      "  b: {type: int, init: 1.5}\n"
      "  c: {type: int, init: 99999999999}\n"
      "  d: {type: double, init: nan}\n"
      "  e: {type: Percept, init: x}\n"
      "  f: {type: double, init: \"-0.25\"}\n"
      "  g: {init: 1}\n");
  EXPECT_EQ(l.diagnostics,
            "m.kse.yaml:2:25: error: initial value 'yes' of bool variable 'a' must be true or false\n"
            "m.kse.yaml:3:24: error: initial value '1.5' of int variable 'b' is not an integer\n"
            "m.kse.yaml:4:24: error: initial value '99999999999' of int variable 'c' is out of range\n"
            "m.kse.yaml:5:27: error: initial value 'nan' of double variable 'd' is not a number\n"
            "m.kse.yaml:6:28: error: 'init' is allowed only for bool, int, double and string variables, not Percept\n"
            "m.kse.yaml:8:3: error: variable 'g' has no 'type'\n");
  ASSERT_EQ(l.annotations->variables.size(), 1u);
  EXPECT_EQ(l.annotations->variables[0].init, "-0.25");
}

TEST(AnnotationsLoader, ActivityBindingsAreValidated) {
  Loaded l = Load(
      "activities:\n"
      "  a: {call: \"system(x)\"}\n"
      "  b: {call: f, header: ../etc/passwd}\n"
      "  c: {header: c.h}\n"
      "  d: [x]\n"
      "  e: {cal: f}\n");
  EXPECT_EQ(l.diagnostics,
            "m.kse.yaml:2:13: error: activity 'a': 'call' must be a C++ function name like 'ns::Function', found "
            "'system(x)'\n"
            "m.kse.yaml:3:24: error: activity 'b': 'header' must be a relative path without '..', found "
            "'../etc/passwd'\n"
            "m.kse.yaml:4:3: error: activity 'c' binds user code but has no 'call'\n"
            "m.kse.yaml:5:6: error: activity 'd' must be a profile activity name or a mapping with 'call' and "
            "'header'\n"
            "m.kse.yaml:6:7: error: unknown key 'cal'; did you mean 'call'? (expected 'call' and 'header')\n"
            "m.kse.yaml:6:3: error: activity 'e' binds user code but has no 'call'\n");
}

TEST(AnnotationsLoader, InvalidYamlIsOneError) {
  Loaded l = Load("variables:\n  x: [int\n");
  EXPECT_FALSE(l.annotations.has_value());
  EXPECT_EQ(l.diagnostics, "m.kse.yaml:3:1: error: invalid YAML: end of sequence flow not found\n");
}

TEST(AnnotationsLoader, TopLevelMustBeAMapping) {
  Loaded l = Load("- a\n- b\n");
  EXPECT_FALSE(l.annotations.has_value());
  EXPECT_EQ(l.diagnostics, "m.kse.yaml:1:1: error: expected a mapping with the keys 'framework', 'types', "
                           "'variables', 'events', 'roles', 'transitions' and 'activities'\n");
}

TEST(AnnotationsLoader, SplitTransitionKey) {
  std::string s;
  std::string t;
  int i = -1;
  ASSERT_TRUE(SplitTransitionKey("(Play|NoPlay)+/choice->Play #3", s, t, i));
  EXPECT_EQ(s, "(Play|NoPlay)+/choice");
  EXPECT_EQ(t, "Play");
  EXPECT_EQ(i, 3);
  ASSERT_TRUE(SplitTransitionKey("x -> a#2", s, t, i));  // a repeated state's name, not an index
  EXPECT_EQ(t, "a#2");
  EXPECT_EQ(i, 0);
  ASSERT_TRUE(SplitTransitionKey("x -> a#2 #3", s, t, i));
  EXPECT_EQ(t, "a#2");
  EXPECT_EQ(i, 3);
  EXPECT_FALSE(SplitTransitionKey("a -> ", s, t, i));
  EXPECT_FALSE(SplitTransitionKey("a -> b -> c", s, t, i));
}

}  // namespace
}  // namespace kse
