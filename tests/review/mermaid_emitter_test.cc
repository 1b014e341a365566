// The Mermaid emitter on hand-built charts: pseudo-state shapes, nesting, AND regions, escaping.
#include "emit/mermaid/mermaid_emitter.h"

#include <gtest/gtest.h>

#include <string>

namespace kse {
namespace {

Transition Edge(StateId source, StateId target, const std::string& expr = "") {
  Transition t;
  t.source = source;
  t.target = target;
  t.expr_text = expr;
  return t;
}

TEST(MermaidEmitter, DrawsStartEndChoiceAndNestedCompositesWithExpressionsOnEdges) {
  Statechart chart;
  chart.name = "r";
  const StateId root = chart.AddState(StateKind::kOr, "r", "0", kNoState, {});
  const StateId start = chart.AddState(StateKind::kStart, "start", "0.1", root, {});
  const StateId choice = chart.AddState(StateKind::kCondition, "choice", "0.2", root, {});
  const StateId inner = chart.AddState(StateKind::kOr, "(a|b)+", "0.3", root, {});
  const StateId inner_start = chart.AddState(StateKind::kStart, "start", "0.3.1", inner, {});
  const StateId a = chart.AddState(StateKind::kBasic, "a", "0.3.2", inner, {});
  const StateId inner_end = chart.AddState(StateKind::kEnd, "end", "0.3.3", inner, {});
  const StateId end = chart.AddState(StateKind::kEnd, "end", "0.4", root, {});
  chart.transitions = {Edge(start, choice), Edge(choice, inner, "[x > 1 && y]"), Edge(choice, end),
                       Edge(inner_start, a), Edge(a, inner_end, "/n = 1; m = 2"), Edge(inner, end)};
  EXPECT_EQ(MermaidDiagram(chart),
            "stateDiagram-v2\n"
            "  state \"r\" as s0{\n"
            "    state s2 <<choice>>\n"
            "    state \"(a|b)+\" as s3{\n"
            "      state \"a\" as s5\n"
            "      [*] --> s5\n"
            "      s5 --> [*] : /n = 1#59; m = 2\n"
            "    }\n"
            "    [*] --> s2\n"
            "    s2 --> s3 : [x #62; 1 && y]\n"
            "    s2 --> [*]\n"
            "    s3 --> [*]\n"
            "  }\n");
}

TEST(MermaidEmitter, SeparatesTheRegionsOfAnAndStateWithDashes) {
  Statechart chart;
  chart.name = "p";
  const StateId root = chart.AddState(StateKind::kOr, "p", "0", kNoState, {});
  const StateId both = chart.AddState(StateKind::kAnd, "a||b", "0.1", root, {});
  const StateId r1 = chart.AddState(StateKind::kOr, "region1", "0.1.1", both, {});
  chart.AddState(StateKind::kBasic, "a", "0.1.1.1", r1, {});
  const StateId r2 = chart.AddState(StateKind::kOr, "region2", "0.1.2", both, {});
  chart.AddState(StateKind::kBasic, "b", "0.1.2.1", r2, {});
  EXPECT_EQ(MermaidDiagram(chart),
            "stateDiagram-v2\n"
            "  state \"p\" as s0{\n"
            "    state \"a||b\" as s1{\n"
            "      state \"region1\" as s2{\n"
            "        state \"a\" as s3\n"
            "      }\n"
            "      --\n"
            "      state \"region2\" as s4{\n"
            "        state \"b\" as s5\n"
            "      }\n"
            "    }\n"
            "  }\n");
}

TEST(MermaidEmitter, NamesAPseudoStateWhoseEdgeLeavesItsComposite) {
  Statechart chart;
  chart.name = "x";
  const StateId root = chart.AddState(StateKind::kOr, "x", "0", kNoState, {});
  const StateId box = chart.AddState(StateKind::kOr, "box", "0.1", root, {});
  const StateId inner_end = chart.AddState(StateKind::kEnd, "end", "0.1.1", box, {});
  const StateId b = chart.AddState(StateKind::kBasic, "b", "0.2", root, {});
  chart.transitions = {Edge(inner_end, b)};
  // `[*]` inside box would mean box's own end; written at the root it must be a named node.
  EXPECT_EQ(MermaidDiagram(chart),
            "stateDiagram-v2\n"
            "  state \"x\" as s0{\n"
            "    state \"box\" as s1{\n"
            "      state \"end\" as s2\n"
            "    }\n"
            "    state \"b\" as s3\n"
            "    s2 --> s3\n"
            "  }\n");
}

TEST(MermaidEmitter, EscapesEveryCharacterMermaidWouldParse) {
  EXPECT_EQ(MermaidEscape("a#2"), "a#35;2");
  EXPECT_EQ(MermaidEscape("say(\"hi\"); x: {y} <z> `q`"),
            "say(#34;hi#34;)#59; x#58; #123;y#125; #60;z#62; #96;q#96;");
  EXPECT_EQ(MermaidEscape("a && b || !c"), "a && b || !c");  // readable where it is safe
  EXPECT_EQ(MermaidEscape("&amp; &#1"), "#38;amp#59; #38;#35;1");
  EXPECT_EQ(MermaidEscape("two\nlines"), "two lines");
}

TEST(MermaidEmitter, WritesNameDotMmdIntoTheOutputContext) {
  Statechart chart;
  chart.name = "one";
  chart.AddState(StateKind::kOr, "one", "0", kNoState, {});
  OutputContext out;
  DiagnosticSink sink;
  ASSERT_TRUE(NewMermaidEmitter()->Generate(chart, Profile{}, out, sink));
  ASSERT_EQ(out.files().count("one.mmd"), 1u);
  EXPECT_EQ(out.files().at("one.mmd"), "stateDiagram-v2\n  state \"one\" as s0{\n  }\n");
}

}  // namespace
}  // namespace kse
