// Tests of the skills: pose helpers, the joint controller, the walk generator and keyframes.
#include "simspark/motion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <tuple>

namespace kse::simspark {
namespace {

double At(const JointPose& p, Joint j) { return p[static_cast<std::size_t>(j)]; }

TEST(Motion, StandPoseKeepsTheFeetFlatUnderTheLeaningTorsoAndTheLegsMirrored) {
  JointPose pose = StandPose();
  double lean = WalkGenerator::Params{}.lean;  // the hip pitch beyond a flat foot
  for (auto [hip, knee, ankle] : {std::tuple{Joint::kLLeg3, Joint::kLLeg4, Joint::kLLeg5},
                                  std::tuple{Joint::kRLeg3, Joint::kRLeg4, Joint::kRLeg5}}) {
    EXPECT_NEAR(At(pose, hip) + At(pose, knee) + At(pose, ankle), lean, 1e-9);
    EXPECT_LT(At(pose, knee), 0);
  }
  EXPECT_EQ(At(pose, Joint::kLArm2), -At(pose, Joint::kRArm2));
}

TEST(Motion, JointControllerDrivesTowardsTheTargetAndClamps) {
  JointController controller;
  JointPose current{}, target{};
  target[0] = 10;    // 10 degrees ahead: a positive speed
  target[1] = -500;  // far away: clamped
  controller.Reset(target);
  auto speeds = controller.Speeds(current, target, 0.02);
  EXPECT_GT(speeds[0], 0);
  EXPECT_NEAR(speeds[0], JointController::kGain * 10 * M_PI / 180, 1e-9);
  EXPECT_EQ(speeds[1], -JointController::kMaxSpeed);
  EXPECT_EQ(speeds[2], 0);
}

TEST(Motion, WalkAlternatesTheSwingingLegAndRampsUp) {
  WalkGenerator walk;
  int left_lifted = 0, right_lifted = 0;
  double first_forward = -1;
  for (int k = 0; k < 200; ++k) {
    JointPose p = walk.Step(0.02, 1, 0);
    if (k == 0) first_forward = walk.forward();
    double kl = At(p, Joint::kLLeg4), kr = At(p, Joint::kRLeg4);
    if (kl < kr - 5) ++left_lifted;
    if (kr < kl - 5) ++right_lifted;
    EXPECT_FALSE(kl < kr - 5 && kr < kl - 5);
  }
  EXPECT_LT(first_forward, 0.1);  // no jump to full speed
  EXPECT_NEAR(walk.forward(), 1, 1e-9);
  EXPECT_GT(left_lifted, 40);
  EXPECT_GT(right_lifted, 40);
  EXPECT_NEAR(left_lifted, right_lifted, 10);
}

TEST(Motion, TurningOpensOnlyTheHipOnTheTurnSide) {
  for (double dir : {1.0, -1.0}) {
    WalkGenerator walk;
    double min_left = 0, min_right = 0;
    for (int k = 0; k < 150; ++k) {
      JointPose p = walk.Step(0.02, 0, dir);
      min_left = std::min(min_left, At(p, Joint::kLLeg1));
      min_right = std::min(min_right, At(p, Joint::kRLeg1));
    }
    if (dir > 0) {
      EXPECT_LT(min_left, -10);
      EXPECT_EQ(min_right, 0);
    } else {
      EXPECT_LT(min_right, -10);
      EXPECT_EQ(min_left, 0);
    }
  }
}

TEST(Motion, KeyframesInterpolateAndFinish) {
  KeyframePlayer player;
  JointPose from{}, to{};
  to[3] = 40;
  player.Start({{0.2, to}}, from);
  JointPose mid = player.Step(0.1);
  EXPECT_NEAR(mid[3], 20, 1e-9);
  EXPECT_FALSE(player.done());
  JointPose end = player.Step(0.2);
  EXPECT_TRUE(player.done());
  EXPECT_EQ(end[3], 40);
  EXPECT_FALSE(GetUpFromFront().empty());
  EXPECT_FALSE(GetUpFromBack().empty());
  EXPECT_EQ(GetUpFromBack().back().pose, StandPose());
}

TEST(Motion, EffectorCommandsNameEveryJoint) {
  std::array<double, kJointCount> speeds{};
  speeds[0] = 1;
  std::string out;
  AppendJointCommands(speeds, &out);
  EXPECT_EQ(out.rfind("(he1 1.0000)(he2 0.0000)(rae1 0.0000)", 0), 0u) << out;
  EXPECT_NE(out.find("(lle6 0.0000)"), std::string::npos);
  PerceptionParser parser;  // the output is a valid S-expression sequence
  SexpDocument doc;
  EXPECT_TRUE(doc.Parse(out));
  EXPECT_EQ(doc.Count(SexpDocument::kRoot), kJointCount);
}

TEST(Motion, EngineBeamsOnceBeforeKickOff) {
  MotionEngine engine;
  WorldModel world;
  PerceptionParser parser;
  Perception p;
  std::string error;
  ASSERT_TRUE(parser.Parse("(time (now 1.00))(GS (sl 0) (sr 0) (t 0.00) (pm BeforeKickOff))", &p,
                           &error));
  world.Update(p);
  MotionRequest beam = MotionRequest::Beam(-2, 1, 30);
  std::string commands;
  engine.Step(beam, world, &commands);
  EXPECT_EQ(commands.rfind("(beam -2.00 1.00 30.0)", 0), 0u) << commands;
  commands.clear();
  engine.Step(beam, world, &commands);
  EXPECT_EQ(commands.find("beam"), std::string::npos);
}

}  // namespace
}  // namespace kse::simspark
