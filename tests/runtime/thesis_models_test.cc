// The thesis's wumpie and LogicalAgent, built from the Gaia templates, run through scripted steps.
#include <gtest/gtest.h>

#include "test_chart.h"
#include "thesis_charts.h"

namespace kse::rt::testing {
namespace {

TEST(ThesisModels, WumpieStructureMatchesThesisLabels) {
  ChartBuilder b("wumpie");
  const Wumpie w = BuildWumpie(b);
  EXPECT_EQ(Label(b, w.move), "0.3.2.3.3");
  EXPECT_EQ(Label(b, b.Child(w.move, "condition")), "0.3.2.3.3.2");
  EXPECT_EQ(Label(b, w.moves[1]), "0.3.2.3.3.4");  // the thesis's 0.3.2.3.3.2TOturnLeft
}

TEST(ThesisModels, WumpiePlaysOneMovePerStep) {
  ChartBuilder b("wumpie");
  BuildWumpie(b);
  TB bb;
  ManualClock clock;
  Machine<TB> m(b.Build(), bb, clock);
  m.Start();
  m.Step();  // init, percept, forward
  bb.flag[2] = true;
  m.Step();  // percept, turnLeft
  bb.flag[2] = false;
  bb.flag[3] = true;
  m.Step();  // percept, grab
  bb.flag[3] = false;
  bb.flag[4] = true;
  EXPECT_EQ(m.Step().status, StepStatus::kProgressed);  // percept, climb
  EXPECT_EQ(Config(m), "wumpie/(Play|NoPlay)+/(Play|NoPlay)/end");
  bb.flag[0] = true;                                  // done: the + loop's exit is taken at the next step
  EXPECT_EQ(m.Step().status, StepStatus::kFinished);
  EXPECT_EQ(Order(bb), "1 2 10 2 11 2 13 2 15");
  EXPECT_EQ(Config(m), "wumpie/end");
}

TEST(ThesisModels, WumpieNoPlayIsTheElse) {
  ChartBuilder b("wumpie");
  BuildWumpie(b);
  TB bb;
  bb.flag[1] = true;
  ManualClock clock;
  Machine<TB> m(b.Build(), bb, clock);
  m.Start();
  m.Step();
  m.Step();
  EXPECT_EQ(Order(bb), "1 3 3");
}

TEST(ThesisModels, LogicalAgentStructureMatchesThesisLabels) {
  ChartBuilder b("LogicalAgent");
  const LogicalAgent a = BuildLogicalAgent(b);
  EXPECT_EQ(Label(b, a.play), "0.3.2.3");
  EXPECT_EQ(Label(b, a.opt_stand_up), "0.3.2.3.2");
  EXPECT_EQ(Label(b, a.stand_up), "0.3.2.3.2.3");
  EXPECT_EQ(Label(b, a.turn), "0.3.2.3.3.3.3");
}

TEST(ThesisModels, LogicalAgentScansUntilBallFound) {
  ChartBuilder b("LogicalAgent");
  BuildLogicalAgent(b);
  TB bb;
  ManualClock clock;
  Machine<TB> m(b.Build(), bb, clock);
  m.Start();
  m.Step();  // Init, [StandUp] skipped, ScanBall
  EXPECT_EQ(Order(bb), "1 5");
  EXPECT_EQ(Config(m, "LogicalAgent/(Play|NoPlay)+/(Play|NoPlay)/"), "end");  // one iteration per step
  m.Step();
  bb.flag[6] = true;  // ballFound
  bb.flag[7] = true;  // turn towards it
  m.Step();
  bb.flag[7] = false;
  bb.flag[5] = true;  // fell: StandUp first (its own region), then Walk in PlayBall's region
  m.Step();
  EXPECT_EQ(Order(bb), "1 5 5 6 4 7");
}

}  // namespace
}  // namespace kse::rt::testing
