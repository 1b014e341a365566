// The C++ emitter on hand-built charts: files, tables, guards, skeletons, determinism, rejected names.
#include "emit/cpp/cpp_emitter.h"

#include <gtest/gtest.h>

#include "cpp_test_chart.h"
#include "model/source_files.h"

namespace kse {
namespace {

bool Contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(CppEmitter, AModelWithoutItsStepPlanIsAnInternalErrorNotACrash) {
  OutputContext out;
  DiagnosticSink sink;
  Statechart unplanned = testing_chart::Demo();
  unplanned.step_plan = StepPlan{};
  EXPECT_FALSE(NewCppEmitter()->Generate(unplanned, testing_chart::DemoProfile(), out, sink));
  ASSERT_EQ(sink.diagnostics().size(), 1u);
  EXPECT_EQ(sink.diagnostics()[0].message,
            "internal error: the model has no step plan (the step-plan pass did not run on it)");
  EXPECT_TRUE(out.files().empty());
}

TEST(CppEmitter, WritesTheBehaviorFilesGlueAndCMakeLists) {
  OutputContext out;
  DiagnosticSink sink;
  ASSERT_TRUE(NewCppEmitter()->Generate(testing_chart::Planned(testing_chart::Demo()), testing_chart::DemoProfile(), out, sink))
      << RenderDiagnostics(sink, SourceFiles());
  std::vector<std::string> paths;
  for (const auto& [path, text] : out.files()) paths.push_back(path);
  EXPECT_EQ(paths, (std::vector<std::string>{"CMakeLists.txt", "activities/demo_idle.cc", "demo_activities.h",
                                             "demo_behavior.cc", "demo_behavior.h", "demo_glue.cc"}));
  EXPECT_TRUE(out.IsUserOwned("activities/demo_idle.cc"));
  EXPECT_FALSE(out.IsUserOwned("demo_behavior.cc"));
  const std::string& header = out.files().at("demo_behavior.h");
  EXPECT_TRUE(Contains(header, "int count = 0;  // steps taken"));
  EXPECT_TRUE(Contains(header, "int getVar_count() const { return count; }"));
  EXPECT_TRUE(Contains(header, "bool getStatechartIsRunning() const"));
  EXPECT_TRUE(Contains(header, "kEvent_go,"));
  const std::string& source = out.files().at("demo_behavior.cc");
  EXPECT_TRUE(Contains(source, "// demo.kse.yaml:7  0.3TO0.3  Work -> Work  go[count < 3]/count += 1"));
  EXPECT_TRUE(Contains(source, "bool Guard_Work_to_Work(Blackboard& bb, const Engine& /*k*/) {\n  return bb.count < 3;\n}"));
  EXPECT_TRUE(Contains(source, "void Action_Work_to_Work(Blackboard& bb, Engine& /*k*/) {\n  bb.count += 1;\n}"));
  EXPECT_TRUE(Contains(source, "bb.log = 1;"));  // the profile activity's statement
  // The compiled step: states as enumerators with their origin, functions named after them, no
  // numeric template specializations.
  EXPECT_TRUE(Contains(source, "  kWork = 3,  // demo.live:"));
  EXPECT_TRUE(Contains(source, "KSE_RT_STEP_INLINE bool CompiledMachine::Pass_Demo() {"));
  EXPECT_TRUE(Contains(source, "    case kWork:  // demo.live:"));
  EXPECT_FALSE(Contains(source, "template <>"));
  EXPECT_TRUE(Contains(header, "  inline bool Pass_Demo();\n"));
  EXPECT_TRUE(Contains(source, "\"demo/Work/step\"},"));
  EXPECT_TRUE(Contains(out.files().at("demo_glue.cc"), "demo::Behavior behavior;"));
  EXPECT_TRUE(Contains(out.files().at("CMakeLists.txt"), "\"activities/demo_idle.cc\""));
}

TEST(CppEmitter, IsDeterministic) {
  OutputContext a;
  OutputContext b;
  DiagnosticSink sink;
  ASSERT_TRUE(NewCppEmitter()->Generate(testing_chart::Planned(testing_chart::Demo()), testing_chart::DemoProfile(), a, sink));
  ASSERT_TRUE(NewCppEmitter()->Generate(testing_chart::Planned(testing_chart::Demo()), testing_chart::DemoProfile(), b, sink));
  EXPECT_EQ(a.files(), b.files());
}

TEST(CppEmitter, RejectsNamesThatAreNotCppIdentifiers) {
  Statechart chart = testing_chart::Demo();
  chart.states[2].name = "delete";
  chart.variables[0].name = "a; system(\"x\")";
  OutputContext out;
  DiagnosticSink sink;
  EXPECT_FALSE(NewCppEmitter()->Generate(testing_chart::Planned(chart), testing_chart::DemoProfile(), out, sink));
  EXPECT_EQ(RenderDiagnostics(sink, SourceFiles()),
            "demo.kse.yaml:3:3: error: variable 'a; system(\"x\")' is not a C++ identifier (letters, digits and '_', "
            "not starting with a digit)\n"
            "demo.live:1:8: error: activity 'delete' is a C++ keyword\n");
  EXPECT_TRUE(out.files().empty());
}

TEST(CppEmitter, EscapesStringsFromTheModel) {
  Statechart chart = testing_chart::Demo();
  chart.transitions[3].expr_text = "x */ \n#include <evil>";
  chart.variables.push_back(Variable{"name", "string", "\"a\\\"b\"", "", {}});
  OutputContext out;
  DiagnosticSink sink;
  ASSERT_TRUE(NewCppEmitter()->Generate(testing_chart::Planned(chart), testing_chart::DemoProfile(), out, sink));
  const std::string& source = out.files().at("demo_behavior.cc");
  EXPECT_FALSE(Contains(source, "\n#include <evil>"));
  EXPECT_TRUE(Contains(source, "x */  #include <evil>"));
}

TEST(CppEmitter, LineDirectivesPointGuardsBackToTheModelWhenTheProfileAsks) {
  Profile profile = testing_chart::DemoProfile();
  profile.line_directives = true;
  OutputContext out;
  DiagnosticSink sink;
  ASSERT_TRUE(NewCppEmitter()->Generate(testing_chart::Planned(testing_chart::Demo()), profile, out, sink));
  const std::string& source = out.files().at("demo_behavior.cc");
  EXPECT_TRUE(Contains(source, "bool Guard_Work_to_Work(Blackboard& bb, const Engine& /*k*/) {\n#line 7 \"demo.kse.yaml\"\n"));
  // After the function the numbering is the generated file's again: the directive names its own next line.
  const size_t back = source.find("#line", source.find("#line 7") + 1);
  ASSERT_NE(back, std::string::npos);
  int line = 1;
  for (size_t i = 0; i < back; ++i) line += source[i] == '\n';
  EXPECT_EQ(source.substr(back, source.find('\n', back) - back),
            "#line " + std::to_string(line + 1) + " \"demo_behavior.cc\"");
}

}  // namespace
}  // namespace kse
