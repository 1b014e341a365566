// Tests of the check-types analysis: each check once failing (exact text) and once passing.
#include "transform/check_types.h"

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "chart_builder.h"
#include "model/source_files.h"

namespace kse {
namespace {

// One basic state looping on itself; each test puts its expressions on the transitions.
std::string Chart(const std::string& first, const std::string& second = "") {
  return "or m\n  start start\n  basic a\n  basic b\n--\nstart -> a : " + first + "\na -> b : " + second + "\n";
}

Variable Var(const std::string& name, const std::string& type) { return Variable{name, type, {}, "", {}}; }

ProfileInstance Instance(const std::string& name, const std::string& type, bool writable) {
  ProfileInstance i;
  i.name = name;
  i.type = type;
  i.writable = writable;
  return i;
}

ProfileFunction Function(const std::string& name, const std::string& returns, std::vector<std::string> params) {
  ProfileFunction f;
  f.name = name;
  f.return_type = returns;
  f.parameter_types = std::move(params);
  return f;
}

// Field by field, so the test keeps compiling as the profile schema grows.
Profile WumpusLike() {
  Profile p;
  p.name = "wumpus";
  ProfileType percept;
  percept.name = "Percept";
  percept.members = {{"Glitter", "bool"}, {"Bump", "bool"}};
  p.types.push_back(percept);
  p.instances.push_back(Instance("percept", "Percept", false));
  p.instances.push_back(Instance("action", "int", true));
  p.functions.push_back(Function("DistanceTo", "double", {"int", "int"}));
  p.functions.push_back(Function("Say", "", {"string"}));
  ProfileActivity grab;
  grab.name = "Grab";
  p.activities.push_back(grab);
  return p;
}

std::string Check(const std::string& chart_text, const Profile* profile = nullptr) {
  Statechart chart = BuildChart(chart_text);
  chart.variables = {Var("glitter", "bool"), Var("posX", "int"), Var("speed", "double"), Var("name", "string")};
  chart.events = {EventDecl{"bump", {}, {}}};
  DiagnosticSink sink;
  CheckTypes(chart, profile, sink);
  return RenderDiagnostics(sink, SourceFiles());
}

TEST(CheckTypes, WellTypedExpressionsPass) {
  EXPECT_EQ(Check(Chart("bump[glitter && posX + 1 > speed * 2 || name == \"x\"]/posX += 1; speed = posX",
                        "[!(posX % 2 == 0) & glitter]/name = \"y\"; raise bump")),
            "");
}

TEST(CheckTypes, UnknownVariableSuggestsTheClosest) {
  EXPECT_EQ(Check(Chart("[gliter]")), "m.kse.yaml:6:2: error: unknown variable 'gliter'; did you mean 'glitter'?\n");
  EXPECT_EQ(Check(Chart("[zzz]")), "m.kse.yaml:6:2: error: unknown variable 'zzz'\n");
}

TEST(CheckTypes, TypeMismatchInComparison) {
  EXPECT_EQ(Check(Chart("[posX == glitter]")), "m.kse.yaml:6:2: error: type mismatch: int == bool\n");
  EXPECT_EQ(Check(Chart("[posX == speed]")), "");
  EXPECT_EQ(Check(Chart("[name < 3]")), "m.kse.yaml:6:2: error: type mismatch: string < int\n");
}

TEST(CheckTypes, ConditionMustBeBool) {
  EXPECT_EQ(Check(Chart("[posX + 1]")), "m.kse.yaml:6:2: error: condition must be bool, found int\n");
  EXPECT_EQ(Check(Chart("[posX + 1 > 0]")), "");
}

TEST(CheckTypes, LogicalOperandsMustBeBool) {
  EXPECT_EQ(Check(Chart("[glitter && posX]")), "m.kse.yaml:6:13: error: operand of '&&' must be bool, found int\n");
  EXPECT_EQ(Check(Chart("[!speed]")), "m.kse.yaml:6:3: error: operand of '!' must be bool, found double\n");
  EXPECT_EQ(Check(Chart("[(posX & glitter) == 1]")),
            "m.kse.yaml:6:3: error: operands of '&' must be both bool or both int, found int and bool\n");
  EXPECT_EQ(Check(Chart("[speed % 2 == 0]")), "m.kse.yaml:6:2: error: operands of '%' must be int, found double and int\n");
}

TEST(CheckTypes, AssignmentTypes) {
  EXPECT_EQ(Check(Chart("/posX = speed")),
            "m.kse.yaml:6:2: error: type mismatch: cannot assign double to 'posX' of type int\n");
  EXPECT_EQ(Check(Chart("/glitter += 1")), "m.kse.yaml:6:2: error: '+=' needs numbers, found bool and int\n");
  EXPECT_EQ(Check(Chart("/speed = posX; speed -= 1")), "");
}

TEST(CheckTypes, ReadOnlyFrameworkValueCannotBeAssigned) {
  const Profile p = WumpusLike();
  EXPECT_EQ(Check(Chart("/percept.Glitter = true"), &p),
            "m.kse.yaml:6:2: error: cannot assign to read-only framework value 'percept.Glitter'\n");
  EXPECT_EQ(Check(Chart("[percept.Glitter]/action = 4"), &p), "");
}

TEST(CheckTypes, MembersComeFromProfileTypes) {
  const Profile p = WumpusLike();
  EXPECT_EQ(Check(Chart("[percept.Glitte]"), &p),
            "m.kse.yaml:6:2: error: type 'Percept' has no member 'Glitte'; did you mean 'Glitter'?\n");
  EXPECT_EQ(Check(Chart("[posX.y]"), &p), "m.kse.yaml:6:2: error: 'posX' has type int, which has no member 'y'\n");
}

TEST(CheckTypes, UnknownFunctionOrWrongArity) {
  const Profile p = WumpusLike();
  EXPECT_EQ(Check(Chart("[DistanceTo(1) < 2]"), &p), "m.kse.yaml:6:2: error: 'DistanceTo' takes 2 arguments, found 1\n");
  EXPECT_EQ(Check(Chart("[DistanseTo(1, 2) < 2]"), &p),
            "m.kse.yaml:6:2: error: unknown function 'DistanseTo'; did you mean 'DistanceTo'?\n");
  EXPECT_EQ(Check(Chart("[Ready()]")),
            "m.kse.yaml:6:2: error: unknown function 'Ready' (without a framework profile only TimeoutCheck exists)\n");
  EXPECT_EQ(Check(Chart("[DistanceTo(glitter, 2) < 2]"), &p),
            "m.kse.yaml:6:13: error: argument 1 of 'DistanceTo' must be int, found bool\n");
  EXPECT_EQ(Check(Chart("[Say(name)]"), &p),
            "m.kse.yaml:6:2: error: 'Say' returns nothing and cannot be used in a condition\n");
  EXPECT_EQ(Check(Chart("[DistanceTo(posX, 2) < 2.5]/Say(name)"), &p), "");
}

TEST(CheckTypes, UnknownEvent) {
  EXPECT_EQ(Check(Chart("bmp")), "m.kse.yaml:6:1: error: unknown event 'bmp'; did you mean 'bump'? (declare it under "
                                 "'events')\n");
  EXPECT_EQ(Check(Chart("/raise scream")), "m.kse.yaml:6:2: error: unknown event 'scream' (declare it under 'events')\n");
  EXPECT_EQ(Check(Chart("bump/raise bump")), "");
}

TEST(CheckTypes, TimeoutCheckOfATimerNeverArmed) {
  EXPECT_EQ(Check(Chart("[TimeoutCheck(behavior)]", "/TimeoutAction.behaviour.250")),
            "m.kse.yaml:6:15: error: timer 'behavior' is checked but never armed; did you mean 'behaviour'? (no "
            "action TimeoutAction.behavior.MS)\n");
  EXPECT_EQ(Check(Chart("[TimeoutCheck(glitter, 1)]")),
            "m.kse.yaml:6:2: error: TimeoutCheck takes one timer name, as in TimeoutCheck(behavior)\n");
  EXPECT_EQ(Check(Chart("/TimeoutAction.behavior.250", "[TimeoutCheck(behavior) && !glitter]")), "");
}

TEST(CheckTypes, VariableTypesMustExist) {
  Statechart chart = BuildChart(Chart(""));
  chart.variables = {Var("sens", "InertialSensor"), Var("p", "Percept"), Var("ok", "bool")};
  DiagnosticSink sink;
  CheckTypes(chart, nullptr, sink);
  EXPECT_EQ(RenderDiagnostics(sink, SourceFiles()),
            "error: unknown type 'InertialSensor' of variable 'sens' (expected bool, int, double, string)\n"
            "error: unknown type 'Percept' of variable 'p' (expected bool, int, double, string)\n");
  const Profile p = WumpusLike();
  DiagnosticSink with_profile;
  chart.variables = {Var("p", "Percept"), Var("q", "Percep")};
  CheckTypes(chart, &p, with_profile);
  EXPECT_EQ(RenderDiagnostics(with_profile, SourceFiles()),
            "error: unknown type 'Percep' of variable 'q'; did you mean 'Percept'? (expected bool, int, double, "
            "string or a type of profile 'wumpus')\n");
}

TEST(CheckTypes, VariableMustNotShadowAProfileValue) {
  Statechart chart = BuildChart(Chart(""));
  chart.variables = {Var("percept", "bool"), Var("mine", "bool")};
  const Profile p = WumpusLike();
  DiagnosticSink sink;
  CheckTypes(chart, &p, sink);
  EXPECT_EQ(RenderDiagnostics(sink, SourceFiles()),
            "error: variable 'percept' has the name of a value of profile 'wumpus'; rename it or use the profile's\n");
}

TEST(CheckTypes, ProfileConstantsAndEventsAreKnown) {
  Profile p = WumpusLike();
  ProfileConstant grab;
  grab.name = "GRAB";
  grab.type = "int";
  p.constants.push_back(grab);
  ProfileEvent frame;
  frame.name = "frame";
  p.events.push_back(frame);
  EXPECT_EQ(Check(Chart("frame[action != GRAB]/action = GRAB"), &p), "");
  EXPECT_EQ(Check(Chart("/GRAB = 1"), &p), "m.kse.yaml:6:2: error: cannot assign to read-only framework value 'GRAB'\n");
}

TEST(CheckTypes, ProfileActivityBindingsMustExist) {
  Statechart chart = BuildChart(Chart(""));
  chart.activities.push_back(ActivityBinding{"a", ActivityBinding::Kind::kProfile, "Grb", "", {}});
  chart.activities.push_back(ActivityBinding{"b", ActivityBinding::Kind::kProfile, "Grab", "", {}});
  const Profile p = WumpusLike();
  DiagnosticSink sink;
  CheckTypes(chart, &p, sink);
  EXPECT_EQ(RenderDiagnostics(sink, SourceFiles()),
            "error: activity 'a' is bound to 'Grb', which profile 'wumpus' does not provide; did you mean 'Grab'?\n");
}

// The one naming rule (model/cpp_names.h) in the pass `kse check` and `kse build` both run.
std::string CheckNames(const std::vector<Variable>& variables, const std::string& live = "") {
  Statechart chart = BuildChart(live.empty() ? Chart("") : live);
  chart.variables = variables;
  DiagnosticSink sink;
  CheckTypes(chart, nullptr, sink);
  return RenderDiagnostics(sink, SourceFiles());
}

TEST(CheckTypes, NamesThatAreMacrosOfTheCompilerOrLibraryAreErrors) {
  EXPECT_EQ(CheckNames({Var("unix", "int"), Var("linux", "int"), Var("SIZE_MAX", "int"), Var("RAND_MAX", "int"),
                        Var("errno", "int"), Var("NULL", "int"), Var("assert", "bool")}),
            "error: variable 'unix' is a macro of the C++ compiler or standard library\n"
            "error: variable 'linux' is a macro of the C++ compiler or standard library\n"
            "error: variable 'SIZE_MAX' is a macro of the C++ compiler or standard library\n"
            "error: variable 'RAND_MAX' is a macro of the C++ compiler or standard library\n"
            "error: variable 'errno' is a macro of the C++ compiler or standard library\n"
            "error: variable 'NULL' is a macro of the C++ compiler or standard library\n"
            "error: variable 'assert' is a macro of the C++ compiler or standard library\n");
  EXPECT_EQ(CheckNames({Var("Unix", "int"), Var("size_max", "int"), Var("value", "int")}), "");
}

TEST(CheckTypes, KeywordsReservedAndGeneratedNamesAreErrors) {
  EXPECT_EQ(CheckNames({Var("class", "int"), Var("std", "int"), Var("main", "int"), Var("_x", "int"),
                        Var("a__b", "int"), Var("Blackboard", "int")}),
            "error: variable 'class' is a C++ keyword\n"
            "error: variable 'std' is a reserved name in generated C++\n"
            "error: variable 'main' is a reserved name in generated C++\n"
            "error: variable '_x' is a reserved name in generated C++\n"
            "error: variable 'a__b' is a reserved name in generated C++\n"
            "error: variable 'Blackboard' is a reserved name in generated C++\n");
  // Activities and timers too, not only in `kse build`.
  EXPECT_EQ(CheckNames({}, "or m\n  start start\n  basic int\n--\nstart -> int : /TimeoutAction.bool.5\n"),
            "m.kse.yaml:5:2: error: timer 'bool' is a C++ keyword\nm.live:1:1: error: activity 'int' is a C++ keyword\n");
}

TEST(CheckTypes, AVariableMustNotTakeTheNameOfAGeneratedAccessor) {
  EXPECT_EQ(CheckNames({Var("y", "int"), Var("getVar_y", "int"), Var("setVar_y", "bool")}),
            "error: variable 'getVar_y' has the name of the accessor kse generates for variable 'y'\n"
            "error: variable 'setVar_y' has the name of the accessor kse generates for variable 'y'\n");
  EXPECT_EQ(CheckNames({Var("getVar_y", "int"), Var("setVar_z", "bool")}), "");
}

TEST(CheckTypes, ProfileReservedWordsAndBlackboardTypeNamesAreErrors) {
  Profile wumpus = WumpusLike();
  wumpus.naming.reserved = {"Agent"};
  wumpus.types[0].cpp = "Percept";
  Statechart chart = BuildChart(Chart(""));
  chart.variables = {Var("Agent", "int"), Var("Percept", "bool"), Var("agent", "int")};
  DiagnosticSink sink;
  CheckTypes(chart, &wumpus, sink);
  EXPECT_EQ(RenderDiagnostics(sink, SourceFiles()),
            "error: variable 'Agent' is reserved by the framework profile\n"
            "error: variable 'Percept' has the name of a C++ type the generated blackboard uses\n");
}

TEST(CheckTypes, ConstantsThatOverflowIntAreErrors) {
  EXPECT_EQ(Check(Chart("/posX = 4294967296")), "m.kse.yaml:6:9: error: integer constant 4294967296 is too large for int (at most 2147483647)\n");
  EXPECT_EQ(Check(Chart("[2147483647 + 1 > 0]")),
            "m.kse.yaml:6:2: error: constant expression 2147483647 + 1 overflows int (-2147483648..2147483647)\n");
  EXPECT_EQ(Check(Chart("[46341 * 46341 > posX]")),
            "m.kse.yaml:6:2: error: constant expression 46341 * 46341 overflows int (-2147483648..2147483647)\n");
  EXPECT_EQ(Check(Chart("[(-2147483647 - 1) / -1 > posX]")),
            "m.kse.yaml:6:2: error: constant expression (-2147483647 - 1) / -1 overflows int (-2147483648..2147483647)\n");
  EXPECT_EQ(Check(Chart("[-(-2147483648) > posX]")),
            "m.kse.yaml:6:2: error: constant expression - -2147483648 overflows int (-2147483648..2147483647)\n");
  EXPECT_EQ(Check(Chart("[speed < 1e308 * 10]")), "m.kse.yaml:6:10: error: constant expression 1e308 * 10 overflows double\n");
  // The extremes themselves, and arithmetic that stays in range, are fine.
  EXPECT_EQ(Check(Chart("/posX = -2147483648; posX = 2147483647; posX = -2147483647 - 1; posX = 46340 * 46340",
                        "[2147483647 - 1 + 1 > posX && 1e308 * 1.5 > speed && posX + 2147483647 > 0]")),
            "");
}

TEST(CheckTypes, ConstantZeroDivisorsAreErrors) {
  EXPECT_EQ(Check(Chart("[posX / 0 == 1]")), "m.kse.yaml:6:9: error: division by zero\n");
  EXPECT_EQ(Check(Chart("[posX % (3 - 3) == 1]")), "m.kse.yaml:6:10: error: remainder by zero: the divisor 3 - 3 is 0\n");
  EXPECT_EQ(Check(Chart("[speed / 0.0 > 1]")), "m.kse.yaml:6:10: error: division by zero\n");
  EXPECT_EQ(Check(Chart("[posX / posX == 1 && posX % 2 == 0 && speed / 2 > 0]")), "");
}

}  // namespace
}  // namespace kse
