// Tests of a model's own C++ types (`types:` with methods and a header) and of messages
// P(sender, receiver, content) / `send`: loader, parser and check-types, each failing and passing.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "chart_builder.h"
#include "model/source_files.h"
#include "parse/annotations_loader.h"
#include "parse/profile_loader.h"
#include "parse/trans_expr_parser.h"
#include "transform/check_types.h"

namespace kse {
namespace {

std::string Rendered(const DiagnosticSink& sink) { return RenderDiagnostics(sink, SourceFiles()); }

// ---- the loader ------------------------------------------------------------------------------

TEST(ModelTypesLoader, ReadsTypesWithHeaderMethodsAndRoles) {
  DiagnosticSink sink;
  std::optional<Annotations> a = LoadAnnotations(
      "types:\n"
      "  Knowledge:\n"
      "    cpp: hunter::HunterKnowledge\n"
      "    header: hunter_knowledge.h\n"
      "    members: {size: int}\n"
      "    methods:\n"
      "      SafeUnvisitedReachable: \"bool () const\"\n"
      "      Risk: \"double(int, int) const\"\n"
      "      StartTry: \"void ()\"\n"
      "variables:\n"
      "  knowledge: {type: Knowledge}\n"
      "roles: {goalie: 1, striker: 2}\n",
      "m.kse.yaml", sink);
  ASSERT_TRUE(a) << Rendered(sink);
  EXPECT_EQ(Rendered(sink), "");
  ASSERT_EQ(a->types.size(), 1u);
  const ProfileType& t = a->types[0];
  EXPECT_EQ(t.cpp, "hunter::HunterKnowledge");
  EXPECT_EQ(t.header, "hunter_knowledge.h");
  ASSERT_EQ(t.methods.size(), 3u);
  EXPECT_EQ(t.methods[0].return_type, "bool");
  EXPECT_TRUE(t.methods[0].is_const);
  EXPECT_EQ(t.methods[1].parameter_types, (std::vector<std::string>{"int", "int"}));
  EXPECT_EQ(t.methods[2].return_type, "void");
  EXPECT_FALSE(t.methods[2].is_const);
  ASSERT_EQ(a->roles.size(), 2u);
  EXPECT_EQ(a->roles[1].name, "striker");
  EXPECT_EQ(a->roles[1].id, 2);
  ASSERT_EQ(a->variables.size(), 1u);
  EXPECT_FALSE(a->variables[0].init);
}

TEST(ModelTypesLoader, BadSignatureHeaderAndCppNameAreErrorsAtTheirPosition) {
  DiagnosticSink sink;
  LoadAnnotations(
      "types:\n"
      "  K:\n"
      "    cpp: \"a b\"\n"
      "    header: ../k.h\n"
      "    methods:\n"
      "      Q: \"bool const\"\n"
      "      R: \"bool () mutable\"\n",
      "m.kse.yaml", sink);
  EXPECT_EQ(Rendered(sink),
            "m.kse.yaml:3:10: error: 'cpp' of type 'K' must be a C++ name like 'ns::Type', found 'a b'\n"
            "m.kse.yaml:4:13: error: header '../k.h' must be a relative path inside the folder (no '..', no leading '/')\n"
            "m.kse.yaml:6:10: error: the signature of method 'K.Q' must look like 'bool (int, Location) const': a "
            "return type, the parameter types in parentheses, then optionally 'const'\n"
            "m.kse.yaml:7:10: error: the signature of method 'K.R' may end only with 'const', found 'mutable'\n");
}

TEST(ModelTypesLoader, RoleIdsMustBeSmallAndDistinct) {
  DiagnosticSink sink;
  LoadAnnotations("roles: {a: 1, b: 1, c: -4, _: 3}\n", "m.kse.yaml", sink);
  EXPECT_EQ(Rendered(sink),
            "m.kse.yaml:1:18: error: roles 'a' and 'b' have the same id 1\n"
            "m.kse.yaml:1:24: error: role 'c' needs an id from 0 to 32767, found '-4'\n"
            "m.kse.yaml:1:28: error: role name '_' is reserved in transition expressions\n");
}

TEST(ModelTypesLoader, ProfileTypesTakeMethodsButNoHeader) {
  DiagnosticSink sink;
  std::optional<Profile> p = ParseProfile(
      "name: fw\ndescription: d\ntypes:\n  World:\n    methods:\n      Idle: \"bool (int) const\"\n"
      "      Bad: \"bool (Nope)\"\n  Other:\n    header: x.h\n",
      "profile.yaml", "", sink);
  EXPECT_FALSE(p);
  EXPECT_EQ(Rendered(sink),
            "profile.yaml:9:5: error: unknown key 'header' in type 'Other'\n"
            "profile.yaml:7:12: error: unknown type 'Nope' for a parameter of method 'World.Bad' (declare it under "
            "'types')\n");
}

// ---- the grammar -----------------------------------------------------------------------------

TEST(MessageSyntax, SendParsesAndPrintsNormalised) {
  DiagnosticSink sink;
  std::optional<TransExpr> e = ParseTransExpr("inform(goalie,_,ball)/send inform(striker,\"go on\");x=1", {}, sink);
  ASSERT_TRUE(e) << Rendered(sink);
  ASSERT_EQ(e->actions.size(), 2u);
  EXPECT_EQ(e->actions[0].kind, Action::Kind::kSend);
  EXPECT_EQ(e->actions[0].event, "inform");
  EXPECT_EQ(e->actions[0].arguments, (std::vector<std::string>{"striker", "\"go on\""}));
  EXPECT_EQ(FormatTransExpr(*e), "inform(goalie, _, ball)/send inform(striker, \"go on\"); x = 1");
  EXPECT_EQ(MessageArgText("\"go on\""), "go on");
  EXPECT_EQ(MessageArgText("ball"), "ball");
}

TEST(MessageSyntax, SendNeedsReceiverAndContent) {
  DiagnosticSink sink;
  EXPECT_FALSE(ParseTransExpr("/send inform(striker)", {}, sink));
  EXPECT_NE(Rendered(sink), "");
}

// ---- check-types -----------------------------------------------------------------------------

ProfileMethod Method(const std::string& name, const std::string& returns, std::vector<std::string> params,
                     bool is_const) {
  ProfileMethod m;
  m.name = name;
  m.return_type = returns;
  m.parameter_types = std::move(params);
  m.is_const = is_const;
  return m;
}

// A chart whose blackboard holds `k` of the model type Knowledge, `map` (a read-only framework
// instance of the same type), `pos` of model type Cell with members, and roles goalie/striker.
std::string Check(const std::string& first, const std::string& second = "") {
  Statechart chart = BuildChart("or m\n  start start\n  basic a\n  basic b\n--\nstart -> a : " + first +
                                "\na -> b : " + second + "\n");
  ProfileType knowledge;
  knowledge.name = "Knowledge";
  knowledge.cpp = "hunter::HunterKnowledge";
  knowledge.header = "k.h";
  knowledge.methods = {Method("Safe", "bool", {}, true), Method("Risk", "double", {"int", "Cell"}, true),
                       Method("Update", "void", {"int"}, false), Method("Next", "int", {}, false)};
  ProfileType cell;
  cell.name = "Cell";
  cell.members = {{"x", "int"}, {"y", "int"}};
  chart.types = {knowledge, cell};
  chart.variables = {Variable{"k", "Knowledge", {}, "", {}}, Variable{"pos", "Cell", {}, "", {}},
                     Variable{"n", "int", {}, "", {}}};
  chart.events = {EventDecl{"inform", {}, {}}};
  chart.roles = {RoleDecl{"goalie", 1, {}}, RoleDecl{"striker", 2, {}}};
  Profile profile;
  profile.name = "fw";
  ProfileInstance map;
  map.name = "map";
  map.type = "Knowledge";
  profile.instances.push_back(map);
  DiagnosticSink sink;
  CheckTypes(chart, &profile, sink);
  return Rendered(sink);
}

TEST(CheckMethods, ConstQueriesInGuardsAndAnyMethodInActionsPass) {
  EXPECT_EQ(Check("[k.Safe() && k.Risk(n, pos) < 0.5 && pos.x == 1]/k.Update(pos.y); n = k.Next()",
                  "[map.Safe()]/n = 2"),
            "");
}

TEST(CheckMethods, NonConstMethodInAGuardIsAnErrorAtItsColumn) {
  EXPECT_EQ(Check("[k.Safe() && k.Next() > 0]"),
            "m.kse.yaml:6:14: error: non-const method 'Knowledge.Next' in a condition: a guard sees the blackboard "
            "read-only and may call only const methods (call it in an action)\n");
}

TEST(CheckMethods, UnknownMethodSuggestsTheClosest) {
  EXPECT_EQ(Check("[k.Saf()]"),
            "m.kse.yaml:6:2: error: 'k' has type Knowledge, which has no method 'Saf'; did you mean 'Safe'?\n");
  EXPECT_EQ(Check("[n.Safe()]"), "m.kse.yaml:6:2: error: 'n' has type int, which has no method 'Safe'\n");
}

TEST(CheckMethods, ArityArgumentAndResultTypesAreChecked) {
  EXPECT_EQ(Check("[k.Risk(n) < 1]"), "m.kse.yaml:6:2: error: 'Knowledge.Risk' takes 2 arguments, found 1\n");
  EXPECT_EQ(Check("[k.Risk(n, n) < 1]"),
            "m.kse.yaml:6:12: error: argument 2 of 'Knowledge.Risk' must be Cell, found int\n");
  EXPECT_EQ(Check("[k.Risk(n, pos)]"), "m.kse.yaml:6:2: error: condition must be bool, found double\n");
  EXPECT_EQ(Check("/n = k.Update(1)"),
            "m.kse.yaml:6:6: error: 'Knowledge.Update' returns nothing and cannot be used in a condition\n");
}

TEST(CheckMethods, NonConstMethodOfAReadOnlyInstanceIsAnError) {
  EXPECT_EQ(Check("/map.Update(1)"),
            "m.kse.yaml:6:2: error: cannot call non-const method 'Knowledge.Update' on read-only framework value "
            "'map'\n");
}

TEST(CheckMethods, MembersOfModelTypesAndAMethodWithoutParentheses) {
  EXPECT_EQ(Check("[pos.z == 1]"), "m.kse.yaml:6:2: error: type 'Cell' has no member 'z'; did you mean 'x'?\n");
  EXPECT_EQ(Check("[k.Safe]"), "m.kse.yaml:6:2: error: 'Safe' is a method of type 'Knowledge': call it, as in k.Safe()\n");
}

TEST(CheckMethods, ModelTypesUseKnownTypesAndDoNotShadowTheProfile) {
  Statechart chart = BuildChart("or m\n  start start\n  basic a\n--\nstart -> a : \n");
  ProfileType t;
  t.name = "Percept";
  t.origin = SourceRange{"m.kse.yaml", {2, 3}, {2, 10}};
  t.methods = {Method("Q", "Bogus", {}, true)};
  t.methods[0].origin = SourceRange{"m.kse.yaml", {4, 7}, {4, 8}};
  chart.types = {t};
  Profile profile;
  profile.name = "wumpus";
  ProfileType percept;
  percept.name = "Percept";
  profile.types.push_back(percept);
  DiagnosticSink sink;
  CheckTypes(chart, &profile, sink);
  EXPECT_EQ(Rendered(sink),
            "m.kse.yaml:2:3: error: type 'Percept' is already a type of profile 'wumpus'\n"
            "m.kse.yaml:4:7: error: unknown type 'Bogus' of the result of method 'Percept.Q' (expected bool, int, "
            "double, string or a type of profile 'wumpus' or under 'types')\n");
}

TEST(CheckMessages, DeclaredRolesWildcardsAndIdsPass) {
  EXPECT_EQ(Check("inform(goalie, _, ball)/send inform(striker, \"go\")", "inform(_, 2, \"x y\")/send inform(_, done)"),
            "");
}

TEST(CheckMessages, UnknownRoleSuggestsTheClosest) {
  EXPECT_EQ(Check("inform(goalee, _, ball)"),
            "m.kse.yaml:6:1: error: unknown sender role 'goalee'; did you mean 'goalie'? (declare it under 'roles', or "
            "write '_' for any)\n");
  EXPECT_EQ(Check("/send inform(strikr, x)"),
            "m.kse.yaml:6:2: error: unknown receiver role 'strikr'; did you mean 'striker'? (declare it under 'roles', "
            "or write '_' for any)\n");
}

TEST(CheckMessages, ContentLongerThanAPayloadAndUnknownEventsAreErrors) {
  EXPECT_EQ(Check("/send inform(_, \"0123456789012345678901234567890123\")"),
            "m.kse.yaml:6:2: error: message content '0123456789012345678901234567890123' has 34 characters; a payload "
            "holds at most 31\n");
  EXPECT_EQ(Check("/send infrm(_, x)"),
            "m.kse.yaml:6:2: error: unknown event 'infrm'; did you mean 'inform'? (declare it under 'events')\n");
}

}  // namespace
}  // namespace kse
