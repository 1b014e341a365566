// The C++ emitter on a model's own types (header, default-constructed member, method calls) and on
// messages (roles, P(sender, receiver, content) guards, send actions), on the hand-built demo chart.
#include <gtest/gtest.h>

#include "cpp_test_chart.h"
#include "emit/cpp/cpp_emitter.h"
#include "model/source_files.h"

namespace kse {
namespace {

using testing_chart::Binary;
using testing_chart::Int;
using testing_chart::Name;

bool Contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

Expr Call(std::vector<std::string> path, std::vector<Expr> args = {}) {
  Expr e;
  e.kind = Expr::Kind::kCall;
  e.path = std::move(path);
  e.operands = std::move(args);
  return e;
}

// demo with `knowledge` of the model type Knowledge (hunter::HunterKnowledge in "hunter_knowledge.h"):
// the `done` transition's guard asks knowledge.Safe(), the loop's action calls knowledge.Update(count).
Statechart WithKnowledge() {
  Statechart c = testing_chart::Demo();
  ProfileType k;
  k.name = "Knowledge";
  k.cpp = "hunter::HunterKnowledge";
  k.header = "hunter_knowledge.h";
  ProfileMethod safe;
  safe.name = "Safe";
  safe.return_type = "bool";
  safe.is_const = true;
  ProfileMethod update;
  update.name = "Update";
  update.parameter_types = {"int"};
  k.methods = {safe, update};
  c.types.push_back(k);
  c.variables.push_back(Variable{"knowledge", "Knowledge", std::nullopt, "", {}});
  c.transitions[2].expr->guard = Binary("&&", Call({"knowledge", "Safe"}), Binary(">=", Name("count"), Int("3")));
  Action update_call;
  update_call.kind = Action::Kind::kCall;
  update_call.value = Call({"knowledge", "Update"}, {Name("count")});
  c.transitions[3].expr->actions.push_back(update_call);
  return c;
}

TEST(CppModelTypes, HeaderIncludesTheTypeAndDefaultConstructsTheVariable) {
  OutputContext out;
  DiagnosticSink sink;
  ASSERT_TRUE(NewCppEmitter()->Generate(testing_chart::Planned(WithKnowledge()), testing_chart::DemoProfile(), out, sink))
      << RenderDiagnostics(sink, SourceFiles());
  const std::string& header = out.files().at("demo_behavior.h");
  EXPECT_TRUE(Contains(header, "// The model's own types (demo.kse.yaml `types:`).\n#include \"hunter_knowledge.h\"\n"));
  EXPECT_TRUE(Contains(header, "  hunter::HunterKnowledge knowledge{};\n"));
  EXPECT_TRUE(Contains(header, "const hunter::HunterKnowledge& getVar_knowledge() const { return knowledge; }\n"));
  EXPECT_FALSE(Contains(header, "setVar_knowledge"));  // a user type need not be copyable
  EXPECT_FALSE(Contains(header, "message_hub.h"));      // no messages: nothing about them
}

TEST(CppModelTypes, MethodCallsBecomeMemberCallsOnTheBlackboard) {
  OutputContext out;
  DiagnosticSink sink;
  ASSERT_TRUE(NewCppEmitter()->Generate(testing_chart::Planned(WithKnowledge()), testing_chart::DemoProfile(), out, sink))
      << RenderDiagnostics(sink, SourceFiles());
  const std::string& source = out.files().at("demo_behavior.cc");
  EXPECT_TRUE(Contains(source, "  return bb.knowledge.Safe() && bb.count >= 3;\n"));
  EXPECT_TRUE(Contains(source, "  bb.count += 1;\n  static_cast<void>(bb.knowledge.Update(bb.count));\n"));
}

// demo with roles goalie (1) and striker (2): Work -> Work fires on inform(goalie, _, "ball") and
// sends inform(striker, go); Work -> end on any inform(_, _, _) to the broadcast wildcard.
Statechart WithMessages() {
  Statechart c = testing_chart::Demo();
  c.roles = {RoleDecl{"goalie", 1, {}}, RoleDecl{"striker", 2, {}}};
  c.events.push_back(EventDecl{"inform", {}, {}});
  TransExpr& loop = *c.transitions[3].expr;
  loop.event = EventTrigger{"inform", {"goalie", "_", "\"ball\""}, true, {}};
  Action send;
  send.kind = Action::Kind::kSend;
  send.event = "inform";
  send.arguments = {"striker", "go"};
  loop.actions.push_back(send);
  Action broadcast = send;
  broadcast.arguments = {"_", "\"all \\\"in\\\"\""};
  loop.actions.push_back(broadcast);
  TransExpr& done = *c.transitions[2].expr;
  done.event = EventTrigger{"inform", {"_", "_", "_"}, true, {}};
  return c;
}

TEST(CppMessages, RolesJoinHubAndPayloadTestsAreGenerated) {
  OutputContext out;
  DiagnosticSink sink;
  ASSERT_TRUE(NewCppEmitter()->Generate(testing_chart::Planned(WithMessages()), testing_chart::DemoProfile(), out, sink))
      << RenderDiagnostics(sink, SourceFiles());
  const std::string& header = out.files().at("demo_behavior.h");
  EXPECT_TRUE(Contains(header, "#include \"kse/runtime/message_hub.h\"\n"));
  EXPECT_TRUE(Contains(header, "enum RoleId : kse::rt::RoleId {\n  kRole_goalie = 1,\n  kRole_striker = 2,\n};\n"));
  EXPECT_TRUE(Contains(header, "bool JoinHub(kse::rt::MessageHub& hub, kse::rt::RoleId role) { return hub.Join(machine_, role); }"));
  const std::string& source = out.files().at("demo_behavior.cc");
  // The loop's guard: the sender and the content, then the model's own condition.
  EXPECT_TRUE(Contains(source, "  return Message(k).sender == kRole_goalie && ContentIs(Message(k), \"ball\") && (bb.count < 3);\n"));
  EXPECT_TRUE(Contains(source, "  k.Send(kRole_striker, kEvent_inform, kse::rt::Payload::Text(\"go\"));\n"));
  EXPECT_TRUE(Contains(source, "  k.Send(kse::rt::kAnyRole, kEvent_inform, kse::rt::Payload::Text(\"all \\\"in\\\"\"));\n"));
  // All wildcards: the event alone decides, the guard is the model's.
  EXPECT_TRUE(Contains(source, "  return bb.count >= 3;\n"));
  EXPECT_TRUE(Contains(source, "bool ContentIs(const kse::rt::Payload& p, std::string_view text) {"));
}

}  // namespace
}  // namespace kse
