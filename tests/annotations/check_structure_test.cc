// The original KSE audits (docs/gaia-templates.md) through the statechart verifier, on hand-built models: a model
// from the Gaia pass cannot break them, so each rule is broken here by hand, and kept once.
#include "model/statechart_verifier.h"

#include <gtest/gtest.h>

#include <string>

#include "chart_builder.h"
#include "model/source_files.h"

namespace kse {
namespace {

std::string Verify(const std::string& chart_text) {
  DiagnosticSink sink;
  const bool ok = VerifyStatechart(BuildChart(chart_text), sink);
  EXPECT_EQ(ok, !sink.has_errors());
  return RenderDiagnostics(sink, SourceFiles());
}

const char kGood[] = "or m\n  start start\n  basic a\n  end end\n--\nstart -> a\na -> end\n";

TEST(CheckStructure, WellFormedModelPasses) { EXPECT_EQ(Verify(kGood), ""); }

TEST(CheckStructure, OneRootThatIsAnOr) {
  EXPECT_EQ(Verify("and m\n  or r\n    start start\n"),
            "m.live:1:1: error: the root state 'm' must be an OR-state, found and\n");
  EXPECT_EQ(Verify("or m\n  start start\nor other\n  start start\n"),
            "m.live:1:1: error: state 'other' has no parent: a statechart has exactly one root\n");
}

TEST(CheckStructure, EveryOrHasExactlyOneStart) {
  EXPECT_EQ(Verify("or m\n  basic a\n  end end\n--\na -> end\n"),
            "m.live:1:1: error: OR-state 'm' (0) must have exactly one START, found 0\n");
  EXPECT_EQ(Verify("or m\n  start start\n  start start2\n  basic a\n--\nstart -> a\nstart2 -> a\n"),
            "m.live:1:1: error: OR-state 'm' (0) must have exactly one START, found 2\n");
}

TEST(CheckStructure, AtMostOneEndPerOr) {
  EXPECT_EQ(Verify("or m\n  start start\n  basic a\n  end end\n  end end2\n--\nstart -> a\na -> end\na -> end2\n"),
            "m.live:1:1: error: OR-state 'm' (0) has 2 ENDs, at most one allowed\n");
}

TEST(CheckStructure, StartIsNeverATarget) {
  EXPECT_EQ(Verify("or m\n  start start\n  basic a\n--\nstart -> a\na -> start\n"),
            "m.live:1:1: error: START 'm/start' (0.1) is the target of a transition from 'm/a' (0.2)\n");
}

TEST(CheckStructure, EndIsNeverASource) {
  EXPECT_EQ(Verify("or m\n  start start\n  basic a\n  end end\n--\nstart -> a\na -> end\nend -> a\n"),
            "m.live:1:1: error: END 'm/end' (0.3) is the source of a transition to 'm/a' (0.2)\n");
}

TEST(CheckStructure, AndChildrenAreOrs) {
  EXPECT_EQ(Verify("or m\n  start start\n  and both\n    or r1\n      start start\n    basic x\n--\nstart -> both\n"),
            "m.live:1:1: error: region 'm/both/x' (0.2.2) of AND-state 'both' must be an OR-state, found basic\n");
  EXPECT_EQ(Verify("or m\n  start start\n  and both\n    or r1\n      start start\n    or r2\n      start start\n"
                   "--\nstart -> both\n"),
            "");
}

}  // namespace
}  // namespace kse
