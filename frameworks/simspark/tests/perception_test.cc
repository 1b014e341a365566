// Tests of the typed perceptors on recorded real-server messages, truncated and garbage input.
#include "simspark/perception.h"

#include <gtest/gtest.h>

#include <string>

#include "recorded.h"

namespace kse::simspark {
namespace {

using testing::LoadRecorded;

TEST(Perception, ReadsEveryPerceptorOfTheFirstHandshakeMessage) {
  auto lines = LoadRecorded("handshake.txt");
  ASSERT_EQ(lines.size(), 11u);
  PerceptionParser parser;
  Perception p;
  std::string error;
  ASSERT_TRUE(parser.Parse(lines[0], &p, &error)) << error;
  EXPECT_TRUE(p.has_time);
  EXPECT_DOUBLE_EQ(p.now, 354.86);
  EXPECT_TRUE(p.game_state.present);
  EXPECT_EQ(p.game_state.play_mode, PlayMode::kBeforeKickOff);
  EXPECT_EQ(p.game_state.unum, 0);
  EXPECT_EQ(p.game_state.side, Side::kUnknown);
  EXPECT_TRUE(p.has_gyro);
  EXPECT_TRUE(p.has_acc);
  for (int j = 0; j < kJointCount; ++j) EXPECT_TRUE(p.joint_seen[static_cast<std::size_t>(j)]) << j;
  EXPECT_TRUE(p.vision.present);
  EXPECT_TRUE(p.vision.landmark_seen[static_cast<int>(Landmark::kF1L)]);
  EXPECT_TRUE(p.vision.landmark_seen[static_cast<int>(Landmark::kF1R)]);
  EXPECT_FALSE(p.vision.landmark_seen[static_cast<int>(Landmark::kG1R)]);
  EXPECT_DOUBLE_EQ(p.vision.landmark[static_cast<int>(Landmark::kF1L)].distance, 18.68);
  EXPECT_DOUBLE_EQ(p.vision.landmark[static_cast<int>(Landmark::kF1L)].azimuth, 53.79);
  ASSERT_TRUE(p.vision.ball_seen);
  EXPECT_DOUBLE_EQ(p.vision.ball.distance, 1.89);
  EXPECT_DOUBLE_EQ(p.vision.ball.elevation, -57.95);
  EXPECT_EQ(p.vision.lines.size(), 9u);
  EXPECT_FALSE(p.left_foot.contact);
}

TEST(Perception, TakesUnumAndSideFromTheOneMessageThatCarriesThem) {
  auto lines = LoadRecorded("handshake.txt");
  PerceptionParser parser;
  Perception p;
  std::string error;
  int carrying = 0;
  for (std::size_t k = 0; k < lines.size(); ++k) {
    ASSERT_TRUE(parser.Parse(lines[k], &p, &error)) << k << ": " << error;
    if (p.game_state.unum != 0) {
      ++carrying;
      EXPECT_EQ(k, 2u);
      EXPECT_EQ(p.game_state.unum, 1);
      EXPECT_EQ(p.game_state.side, Side::kLeft);
    }
  }
  EXPECT_EQ(carrying, 1);
}

TEST(Perception, SeesEveryThirdCycleAndFeelsBothFeetWhileStanding) {
  auto lines = LoadRecorded("cycles.txt");
  ASSERT_EQ(lines.size(), 60u);
  PerceptionParser parser;
  Perception p;
  std::string error;
  int sees = 0;
  for (std::size_t k = 0; k < lines.size(); ++k) {
    ASSERT_TRUE(parser.Parse(lines[k], &p, &error)) << k << ": " << error;
    EXPECT_EQ(p.vision.present, k % 3 == 2) << k;
    sees += p.vision.present ? 1 : 0;
    EXPECT_TRUE(p.left_foot.contact);
    EXPECT_TRUE(p.right_foot.contact);
    EXPECT_NEAR(p.left_foot.force.z, 22.59, 0.5);
    EXPECT_NEAR(p.acc.z, 9.81, 0.05);
  }
  EXPECT_EQ(sees, 20);
}

TEST(Perception, ReadsTheSelfAndTheOtherPlayerAndHear) {
  auto lines = LoadRecorded("two-agents.txt");
  ASSERT_GE(lines.size(), 3u);
  PerceptionParser parser;
  Perception p;
  std::string error;
  ASSERT_TRUE(parser.Parse(lines[2], &p, &error)) << error;
  ASSERT_EQ(p.hear.size(), 1u);
  EXPECT_EQ(p.hear[0].team, "KSE");
  EXPECT_DOUBLE_EQ(p.hear[0].game_time, 0.0);
  EXPECT_FALSE(p.hear[0].self);
  EXPECT_DOUBLE_EQ(p.hear[0].direction, -1.62);
  EXPECT_EQ(p.hear[0].message, "hello");
  ASSERT_EQ(p.vision.players.size(), 2u);
  const SeenPlayer& other = p.vision.players[0];
  EXPECT_EQ(other.team, "KSE");
  EXPECT_EQ(other.id, 1);
  EXPECT_EQ(other.parts.size(), 5u);
  EXPECT_DOUBLE_EQ(other.Centre().distance, 2.00);
  EXPECT_EQ(p.vision.players[1].parts.size(), 2u);

  auto own = LoadRecorded("two-agents-agent1.txt");
  ASSERT_TRUE(parser.Parse(own[2], &p, &error)) << error;
  ASSERT_EQ(p.hear.size(), 1u);
  EXPECT_TRUE(p.hear[0].self);
}

TEST(Perception, FollowsTheHeadJointAsItTurns) {
  auto lines = LoadRecorded("joints.txt");
  PerceptionParser parser;
  Perception p;
  std::string error;
  double last = -1;
  for (std::size_t k = 3; k < lines.size(); ++k) {
    ASSERT_TRUE(parser.Parse(lines[k], &p, &error)) << error;
    double hj1 = p.joint_deg[static_cast<int>(Joint::kHeadYaw)];
    EXPECT_GT(hj1, last) << k;
    last = hj1;
  }
  EXPECT_NEAR(last, 27.50, 0.01);
}

TEST(Perception, ParsesEveryRecordedMessage) {
  PerceptionParser parser;
  Perception p;
  std::string error;
  int count = 0;
  for (const char* file : {"handshake.txt", "cycles.txt", "beam.txt", "kickoff.txt", "joints.txt",
                           "two-agents.txt", "two-agents-agent1.txt"}) {
    for (const std::string& line : LoadRecorded(file)) {
      EXPECT_TRUE(parser.Parse(line, &p, &error)) << file << ": " << error;
      EXPECT_TRUE(p.has_time);
      ++count;
    }
  }
  EXPECT_EQ(count, 11 + 60 + 13 + 35 + 26 + 15 + 15);
}

TEST(Perception, ReadsKickOffPlayModeAndGameTime) {
  auto lines = LoadRecorded("kickoff.txt");
  PerceptionParser parser;
  Perception p;
  std::string error;
  ASSERT_TRUE(parser.Parse(lines[6], &p, &error));
  EXPECT_EQ(p.game_state.play_mode, PlayMode::kBeforeKickOff);
  ASSERT_TRUE(parser.Parse(lines[8], &p, &error));
  EXPECT_EQ(p.game_state.play_mode, PlayMode::kKickOffLeft);
  EXPECT_NEAR(p.game_state.game_time, 0.04, 1e-9);
}

TEST(Perception, RejectsTruncatedMessagesWithoutCrashing) {
  auto lines = LoadRecorded("cycles.txt");
  PerceptionParser parser;
  Perception p;
  std::string error;
  const std::string& line = lines[2];  // one with See
  int rejected = 0;
  for (std::size_t n = 1; n < line.size(); n += 7) {
    if (!parser.Parse(std::string_view(line).substr(0, n), &p, &error)) {
      EXPECT_FALSE(error.empty());
      ++rejected;
    }
  }
  EXPECT_GT(rejected, 0);
}

TEST(Perception, RejectsMalformedKnownPerceptors) {
  PerceptionParser parser;
  Perception p;
  std::string error;
  EXPECT_FALSE(parser.Parse("(time (now abc))", &p, &error));
  EXPECT_NE(error.find("bad time"), std::string::npos) << error;
  EXPECT_FALSE(parser.Parse("(HJ (n hj1) (ax))", &p, &error));
  EXPECT_FALSE(parser.Parse("(See (B (pol 1 2)))", &p, &error));
  EXPECT_FALSE(parser.Parse("(GS (sl x))", &p, &error));
  EXPECT_FALSE(parser.Parse("(hear)", &p, &error));
  EXPECT_FALSE(parser.Parse("oops", &p, &error));
  EXPECT_TRUE(parser.Parse("(AgentState (temp 21) (battery 100))(time (now 1.5))", &p, &error));
  EXPECT_DOUBLE_EQ(p.now, 1.5);
}

TEST(Perception, SkipsUnknownGameStateFieldsOfOtherServerVariants) {
  // Seen from a NaoTH build of rcssserver3d started with its SPL rules.
  PerceptionParser parser;
  Perception p;
  std::string error;
  ASSERT_TRUE(parser.Parse("(time (now 1.00))(GS (sl 0) (sr 0) (t 0.000) (pm initial) (k left) "
                           "(ti () ()))", &p, &error)) << error;
  EXPECT_EQ(p.game_state.play_mode, PlayMode::kUnknown);
  EXPECT_DOUBLE_EQ(p.game_state.game_time, 0.0);
  EXPECT_FALSE(parser.Parse("(GS (sl (x)))", &p, &error));
}

TEST(Perception, ReadsAnEmptySee) {
  PerceptionParser parser;
  Perception p;
  std::string error;
  ASSERT_TRUE(parser.Parse("(time (now 1.00))(See )", &p, &error)) << error;
  EXPECT_TRUE(p.vision.present);
  EXPECT_FALSE(p.vision.ball_seen);
}

}  // namespace
}  // namespace kse::simspark
