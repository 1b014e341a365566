// Tests of ParseTransExpr: the thesis examples, C precedence, actions, events and exact diagnostics.
#include "parse/trans_expr_parser.h"

#include <gtest/gtest.h>

#include <string>

#include "model/source_files.h"

namespace kse {
namespace {

// The expression sits at line 4, column 20 of a YAML file, as a scalar value would.
const SourceRange kStart{"m.kse.yaml", {4, 20}, {4, 20}};

std::string Normalised(const std::string& text) {
  DiagnosticSink sink;
  std::optional<TransExpr> expr = ParseTransExpr(text, kStart, sink);
  if (!expr) return "<error> " + RenderDiagnostics(sink, SourceFiles());
  return FormatTransExpr(*expr);
}

std::string Errors(const std::string& text) {
  DiagnosticSink sink;
  std::optional<TransExpr> expr = ParseTransExpr(text, kStart, sink);
  EXPECT_FALSE(expr.has_value()) << text;
  return RenderDiagnostics(sink, SourceFiles());
}

TEST(TransExprParser, ThesisExamplesParseUnchanged) {
  EXPECT_EQ(Normalised("event1[(x==true)&&(y==false)]/action1=false"),
            "event1[x == true && y == false]/action1 = false");
  EXPECT_EQ(Normalised("[(ballFound==true)&&(horizontalAngle<0.1)]"), "[ballFound == true && horizontalAngle < 0.1]");
  EXPECT_EQ(Normalised("[(breeze==true)&&(hasTurned==false)]"), "[breeze == true && hasTurned == false]");
  EXPECT_EQ(Normalised("[TimeoutCheck(behavior) && !done]/TimeoutAction.behavior.250"),
            "[TimeoutCheck(behavior) && !done]/TimeoutAction.behavior.250");
}

TEST(TransExprParser, EmptyTextIsUnguarded) {
  DiagnosticSink sink;
  std::optional<TransExpr> expr = ParseTransExpr("  ", kStart, sink);
  ASSERT_TRUE(expr.has_value());
  EXPECT_TRUE(expr->empty());
  EXPECT_EQ(FormatTransExpr(*expr), "");
}

TEST(TransExprParser, EachPartIsOptional) {
  EXPECT_EQ(Normalised("bump"), "bump");
  EXPECT_EQ(Normalised("[glitter]"), "[glitter]");
  EXPECT_EQ(Normalised("/gold=true"), "/gold = true");
  EXPECT_EQ(Normalised("bump/turned += 1"), "bump/turned += 1");
  EXPECT_EQ(Normalised("bump[a]"), "bump[a]");
}

TEST(TransExprParser, CPrecedenceLowestFirst) {
  // || < && < | < & < == != < relational < additive < multiplicative < unary.
  EXPECT_EQ(Normalised("[a || b && c]"), "[a || b && c]");
  EXPECT_EQ(Normalised("[(a || b) && c]"), "[(a || b) && c]");
  EXPECT_EQ(Normalised("[a && b | c]"), "[a && b | c]");
  EXPECT_EQ(Normalised("[(a && b) | c]"), "[(a && b) | c]");
  EXPECT_EQ(Normalised("[a | b & c]"), "[a | b & c]");
  EXPECT_EQ(Normalised("[(a | b) & c]"), "[(a | b) & c]");
  EXPECT_EQ(Normalised("[a == true & b == false]"), "[a == true & b == false]");
  EXPECT_EQ(Normalised("[(a & b) == c]"), "[(a & b) == c]");
  EXPECT_EQ(Normalised("[a < b == c > d]"), "[a < b == c > d]");
  EXPECT_EQ(Normalised("[(a == b) < c]"), "[(a == b) < c]");
  EXPECT_EQ(Normalised("[a + b < c * d]"), "[a + b < c * d]");
  EXPECT_EQ(Normalised("[(a + b) * c % d > 1]"), "[(a + b) * c % d > 1]");
  EXPECT_EQ(Normalised("[-a * b > 0]"), "[-a * b > 0]");
  EXPECT_EQ(Normalised("[-(a * b) > 0]"), "[-(a * b) > 0]");
  EXPECT_EQ(Normalised("[!a == b]"), "[!a == b]");
  EXPECT_EQ(Normalised("[!(a == b)]"), "[!(a == b)]");
}

TEST(TransExprParser, BinaryOperatorsAreLeftAssociative) {
  DiagnosticSink sink;
  std::optional<TransExpr> expr = ParseTransExpr("[a - b - c > 0]", kStart, sink);
  ASSERT_TRUE(expr.has_value());
  const Expr& minus = expr->guard->operands[0];
  ASSERT_EQ(minus.op, "-");
  EXPECT_EQ(FormatExpr(minus.operands[0]), "a - b");
  EXPECT_EQ(FormatExpr(minus.operands[1]), "c");
  EXPECT_EQ(Normalised("[a - (b - c) > 0]"), "[a - (b - c) > 0]");
}

TEST(TransExprParser, LiteralsMemberAccessAndCalls) {
  EXPECT_EQ(Normalised("[percept.Glitter && world.agent.x >= 2]"), "[percept.Glitter && world.agent.x >= 2]");
  EXPECT_EQ(Normalised("[DistanceTo(1, posY + 1) < 2.5e3]"), "[DistanceTo(1, posY + 1) < 2.5e3]");
  EXPECT_EQ(Normalised("[name == \"a\\\"b\"]"), "[name == \"a\\\"b\"]");
  EXPECT_EQ(Normalised("[Ready()]"), "[Ready()]");
  EXPECT_EQ(Normalised("[true]"), "[true]");
}

TEST(TransExprParser, ActionsSeparatedBySemicolons) {
  EXPECT_EQ(Normalised("/a = 1; b -= 2.5; world.Shoot(); TimeoutAction.t.0; raise Done;"),
            "/a = 1; b -= 2.5; world.Shoot(); TimeoutAction.t.0; raise Done");
  DiagnosticSink sink;
  std::optional<TransExpr> expr = ParseTransExpr("/TimeoutAction.t.250; raise Done; f(1)", kStart, sink);
  ASSERT_TRUE(expr.has_value());
  ASSERT_EQ(expr->actions.size(), 3u);
  EXPECT_EQ(expr->actions[0].kind, Action::Kind::kTimeout);
  EXPECT_EQ(expr->actions[0].timer, "t");
  EXPECT_EQ(expr->actions[0].milliseconds, 250);
  EXPECT_EQ(expr->actions[1].kind, Action::Kind::kRaise);
  EXPECT_EQ(expr->actions[1].event, "Done");
  EXPECT_EQ(expr->actions[2].kind, Action::Kind::kCall);
}

TEST(TransExprParser, MessagesAreEvents) {
  DiagnosticSink sink;
  std::optional<TransExpr> expr = ParseTransExpr("inform(goalie, striker, ballSeen)[x]", kStart, sink);
  ASSERT_TRUE(expr.has_value());
  ASSERT_TRUE(expr->event.has_value());
  EXPECT_TRUE(expr->event->is_message);
  EXPECT_EQ(expr->event->name, "inform");
  EXPECT_EQ(expr->event->arguments, (std::vector<std::string>{"goalie", "striker", "ballSeen"}));
  EXPECT_EQ(FormatTransExpr(*expr), "inform(goalie, striker, ballSeen)[x]");
}

TEST(TransExprParser, RangesMapBackToTheFile) {
  DiagnosticSink sink;
  std::optional<TransExpr> expr = ParseTransExpr("ev[a && bb]", kStart, sink);
  ASSERT_TRUE(expr.has_value());
  EXPECT_EQ(expr->event->range.begin.column, 20);
  const Expr& bb = expr->guard->operands[1];
  EXPECT_EQ(bb.range.file, "m.kse.yaml");
  EXPECT_EQ(bb.range.begin.line, 4);
  EXPECT_EQ(bb.range.begin.column, 28);
  EXPECT_EQ(bb.range.end.column, 30);
}

TEST(TransExprParser, SyntaxErrorPointsInsideTheExpression) {
  EXPECT_EQ(Errors("[a && ]"), "m.kse.yaml:4:26: error: syntax error in transition expression: unexpected ']'\n");
  EXPECT_EQ(Errors("[a"), "m.kse.yaml:4:22: error: syntax error in transition expression: unexpected end of "
                          "expression; expected ']'\n");
  EXPECT_EQ(Errors("[a] b"), "m.kse.yaml:4:24: error: syntax error in transition expression: unexpected 'b'; "
                             "expected end of expression or '/'\n");
  EXPECT_EQ(Errors("[a $ b]"), "m.kse.yaml:4:23: error: syntax error in transition expression: unexpected "
                               "character '$'\n");
}

TEST(TransExprParser, ReportsOnlyTheFirstSyntaxError) {
  DiagnosticSink sink;
  EXPECT_FALSE(ParseTransExpr("[a &&] ] ]/ = =", kStart, sink).has_value());
  EXPECT_EQ(sink.error_count(), 1);
}

TEST(TransExprParser, MessageArityIsChecked) {
  EXPECT_EQ(Errors("inform(a, b)"),
            "m.kse.yaml:4:20: error: message 'inform' takes 3 arguments (sender, receiver, content), found 2\n");
}

TEST(TransExprParser, OutOfRangeNumbersAreErrors) {
  EXPECT_EQ(Errors("/TimeoutAction.t.99999999999"),
            "m.kse.yaml:4:37: error: timer duration 99999999999 ms is out of range (at most 2147483647)\n");
  EXPECT_EQ(Errors("[x == 99999999999999999999]"),
            "m.kse.yaml:4:26: error: integer literal '99999999999999999999' is out of range\n");
}

TEST(TransExprParser, KeywordsAreNotNames) {
  EXPECT_EQ(Errors("/raise = 1"), "m.kse.yaml:4:27: error: syntax error in transition expression: unexpected '='; "
                                  "expected a name\n");
}

TEST(TransExprParser, HostileNestingIsRejectedWithoutRecursion) {
  EXPECT_EQ(Errors("[" + std::string(100, '(') + "a" + std::string(100, ')') + "]"),
            "m.kse.yaml:4:20: error: transition expression is nested too deeply (at most 64 parentheses and 256 "
            "unary operators)\n");
  EXPECT_EQ(Normalised("[" + std::string(30, '(') + "a" + std::string(30, ')') + "]"), "[a]");
}

}  // namespace
}  // namespace kse
