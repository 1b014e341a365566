// Tests of the world model on recorded real messages: self-localisation, ball, game and posture.
#include "simspark/world_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "recorded.h"

namespace kse::simspark {
namespace {

using testing::LoadRecorded;

void Feed(WorldModel* world, const std::vector<std::string>& lines, std::size_t count) {
  PerceptionParser parser;
  Perception p;
  std::string error;
  for (std::size_t k = 0; k < count && k < lines.size(); ++k) {
    ASSERT_TRUE(parser.Parse(lines[k], &p, &error)) << error;
    world->Update(p);
  }
}

TEST(WorldModel, LocalisesAtTheBeamSpotAfterTheRecordedBeam) {
  auto lines = LoadRecorded("beam.txt");
  ASSERT_EQ(lines.size(), 13u);
  WorldModel world;
  // Line 3 (before the beam, robot at its start spot near the left side line).
  Feed(&world, lines, 3);
  ASSERT_TRUE(world.self().valid);
  EXPECT_NEAR(world.self().x, -14.2, 0.5);
  EXPECT_NEAR(world.self().y, 9.1, 0.5);
  EXPECT_NEAR(world.self().heading, 0, 3);
  // Lines 6, 9 and 12 see the field after (beam -3 0 0).
  Feed(&world, lines, 12);
  EXPECT_NEAR(world.self().x, -3.0, 0.3);
  EXPECT_NEAR(world.self().y, 0.0, 0.3);
  EXPECT_NEAR(world.self().heading, 0, 3);
  EXPECT_LT(world.self().age, 0.1);
  const BallPercept& ball = world.ball();
  EXPECT_TRUE(ball.ballFound);
  EXPECT_NEAR(ball.distance, 3.0, 0.15);
  EXPECT_NEAR(ball.fieldX, 0.0, 0.3);
  EXPECT_NEAR(ball.fieldY, 0.0, 0.3);
  EXPECT_TRUE(ball.selfLocalized);
}

TEST(WorldModel, LocalisesTheOtherRobotFacingBackAfterItsBeam) {
  // Agent 1 of the two-agent run beamed to (-1, 0) facing 180 degrees.
  auto lines = LoadRecorded("two-agents-agent1.txt");
  WorldModel world;
  Feed(&world, lines, lines.size());
  ASSERT_TRUE(world.self().valid);
  EXPECT_NEAR(world.self().x, -1.0, 0.4);
  EXPECT_NEAR(world.self().y, 0.0, 0.4);
  // The goal's centre shows about 5 degrees left of straight ahead in that See, so the robot
  // faced about 175 degrees, not exactly the beam's 180.
  EXPECT_NEAR(std::fabs(world.self().heading), 175, 3);
}

TEST(WorldModel, KeepsUnumAndSideThatArriveOnlyOnce) {
  auto lines = LoadRecorded("handshake.txt");
  WorldModel world;
  Feed(&world, lines, lines.size());
  EXPECT_EQ(world.game().unum, 1);
  EXPECT_TRUE(world.game().leftSide);
  EXPECT_EQ(world.side(), Side::kLeft);
  EXPECT_EQ(world.game().playMode, "BeforeKickOff");
  EXPECT_TRUE(world.game().beforeKickOff);
  EXPECT_FALSE(world.game().playing);
}

TEST(WorldModel, CountsTimeSinceTheBallWasSeen) {
  auto lines = LoadRecorded("cycles.txt");
  WorldModel world;
  Feed(&world, lines, 4);  // See on line 3, then one message without
  EXPECT_TRUE(world.ball().ballFound);
  EXPECT_NEAR(world.ball().timeSinceSeen, 0.02, 0.011);
  PerceptionParser parser;
  Perception p;
  std::string error;
  ASSERT_TRUE(parser.Parse("(time (now 500.00))(GS (sl 0) (sr 0) (t 0.00) (pm PlayOn))", &p,
                           &error));
  world.Update(p);
  EXPECT_FALSE(world.ball().ballFound);
  EXPECT_GT(world.ball().timeSinceSeen, 50);
  EXPECT_TRUE(world.game().playing);
}

TEST(WorldModel, TellsUprightFromFallenOnTheFrontOrTheBack) {
  WorldModel world;
  PerceptionParser parser;
  Perception p;
  std::string error;
  auto feed = [&](const char* acc, int times) {
    for (int k = 0; k < times; ++k) {
      ASSERT_TRUE(parser.Parse(std::string("(time (now 1.00))(ACC (n torso) (a ") + acc + "))", &p,
                               &error));
      world.Update(p);
    }
  };
  feed("0.00 0.00 0.00", 3);  // free fall before landing: not fallen
  EXPECT_FALSE(world.posture().fallen);
  feed("-0.00 0.00 9.81", 5);
  EXPECT_FALSE(world.posture().fallen);
  feed("0.00 -9.81 0.20", 20);
  EXPECT_TRUE(world.posture().fallen);
  EXPECT_TRUE(world.posture().fallenFront);
  EXPECT_FALSE(world.posture().fallenBack);
  feed("0.00 9.81 0.20", 20);
  EXPECT_TRUE(world.posture().fallenBack);
  feed("0.00 0.00 9.81", 20);
  EXPECT_FALSE(world.posture().fallen);
}

TEST(WorldModel, NeedsTwoLandmarksToLocalise) {
  WorldModel world;
  VisionPercept v;
  v.landmark_seen[0] = true;
  v.landmark[0] = Polar{10, 0, -3};
  SelfPose pose;
  EXPECT_FALSE(world.Localize(v, 0, &pose));
}

}  // namespace
}  // namespace kse::simspark

namespace kse::simspark {
namespace {

TEST(WorldModel, TeamMatesClaimTheBallBySayingMine) {
  WorldModel world;
  world.set_team_name("KSE");
  PerceptionParser parser;
  Perception p;
  std::string error;
  auto feed = [&](const std::string& message) {
    ASSERT_TRUE(parser.Parse(message, &p, &error)) << error;
    world.Update(p);
  };
  feed("(time (now 10.00))(hear KSE 0.00 self mine)(hear Other 0.00 12.5 mine)");
  EXPECT_FALSE(world.team().mateClaimed);  // our own message and the opponents' do not count
  EXPECT_EQ(world.team().heardCount, 0);
  feed("(time (now 10.02))(hear KSE 0.00 -30.00 mine)");
  EXPECT_TRUE(world.team().mateClaimed);
  EXPECT_EQ(world.team().lastMessage, "mine");
  EXPECT_DOUBLE_EQ(world.team().lastDirection, -30.0);
  EXPECT_EQ(world.team().heardCount, 1);
  feed("(time (now 12.50))");
  EXPECT_FALSE(world.team().mateClaimed);  // a claim holds for two seconds
  EXPECT_NEAR(world.team().timeSinceMateClaimed, 2.48, 1e-9);
}

}  // namespace
}  // namespace kse::simspark
