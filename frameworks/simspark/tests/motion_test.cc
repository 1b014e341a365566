// Tests of the skills: pose helpers, the joint controller, the walk generator and keyframes.
#include "simspark/motion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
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

TEST(Motion, LegIkStraightensAtFullLengthAndSwingsTheThighTowardsTheFoot) {
  double hip = 0, knee = 0;
  EXPECT_TRUE(LegIk(0, 0.219, &hip, &knee));
  EXPECT_GT(knee, -15);  // nearly straight
  EXPECT_NEAR(hip, 0, 5);
  double hip_ahead = 0, knee_ahead = 0;
  EXPECT_TRUE(LegIk(0.04, 0.19, &hip_ahead, &knee_ahead));
  double hip_under = 0, knee_under = 0;
  EXPECT_TRUE(LegIk(0, 0.19, &hip_under, &knee_under));
  EXPECT_LT(knee_under, -30);  // a crouch bends the knee (negative on the Nao model)
  EXPECT_GT(hip_ahead, hip_under);  // a foot ahead pitches the thigh forward
  EXPECT_FALSE(LegIk(0, 0.5, &hip, &knee));  // out of reach: clamped, and said so
}

TEST(Motion, WalkParametersParseAndFormatRoundTrip) {
  WalkGenerator::Params p;
  std::string error;
  ASSERT_TRUE(ParseWalkParams("frequency=1.5,turn_deg=12", &p, &error)) << error;
  EXPECT_EQ(p.frequency, 1.5);
  EXPECT_EQ(p.turn_deg, 12);
  WalkGenerator::Params back;
  ASSERT_TRUE(ParseWalkParams(FormatWalkParams(p), &back, &error)) << error;
  EXPECT_EQ(FormatWalkParams(back), FormatWalkParams(p));
  EXPECT_FALSE(ParseWalkParams("frequency=fast", &p, &error));
  EXPECT_EQ(error, "bad walk parameter value 'frequency=fast': expected a number");
  EXPECT_FALSE(ParseWalkParams("frequency", &p, &error));
}

TEST(Motion, PitchRateFeedbackMovesTheAnklesAgainstAForwardFall) {
  WalkFeedback falling_forward;
  falling_forward.valid = true;
  falling_forward.gyro_x = -100;  // deg/s: the torso pitches forward
  falling_forward.left_contact = falling_forward.right_contact = true;
  WalkGenerator::Params params;
  params.gyro_pitch = 0.05;
  WalkGenerator calm(params), corrected(params);
  JointPose a = calm.Step(0.02, 0, 0), b = corrected.Step(0.02, 0, 0, falling_forward);
  double gain = params.gyro_pitch;
  // Toes down (a smaller ankle pitch) pushes the centre of pressure forward.
  EXPECT_NEAR(At(b, Joint::kLLeg5) - At(a, Joint::kLLeg5), -100 * gain, 1e-9);
  EXPECT_NEAR(At(b, Joint::kRLeg5) - At(a, Joint::kRLeg5), -100 * gain, 1e-9);
}

TEST(Motion, DefaultStanceIgnoresPitchRateNoise) {
  // The default gait has no pitch-rate feedback: a jittery gyro must not move the standing
  // robot's ankles (with feedback on, the real server's robot rocked itself at about 10 Hz).
  WalkFeedback noisy;
  noisy.valid = true;
  noisy.left_contact = noisy.right_contact = true;
  WalkGenerator quiet, shaken;
  for (int k = 0; k < 50; ++k) {
    noisy.gyro_x = k % 2 == 0 ? 15 : -15;  // deg/s
    JointPose a = quiet.Step(0.02, 0, 0), b = shaken.Step(0.02, 0, 0, noisy);
    ASSERT_EQ(At(a, Joint::kLLeg5), At(b, Joint::kLLeg5)) << "cycle " << k;
    ASSERT_EQ(At(a, Joint::kRLeg5), At(b, Joint::kRLeg5)) << "cycle " << k;
  }
}

TEST(Motion, PhaseWaitsBoundedlyForTheSwingFootToLand) {
  WalkFeedback air;  // valid, but no foot reports ground contact
  air.valid = true;
  WalkGenerator walk;
  double held_phase = -1;
  int held = 0, run = 0, longest = 0;
  for (int k = 0; k < 400; ++k) {
    double before = walk.phase();
    walk.Step(0.02, 1, 0, air);
    bool waiting = walk.phase() == before && walk.phase() > 0;
    run = waiting ? run + 1 : 0;
    longest = std::max(longest, run);
    if (waiting) {
      held_phase = before;
      ++held;
    }
  }
  EXPECT_GT(held, 0);        // it waited at the end of a swing ...
  EXPECT_LE(longest, 6);     // ... but never longer than 0.1 s (5 cycles) at a time
  EXPECT_LT(held, 400 / 2);  // and it kept walking
  EXPECT_NEAR(std::sin(held_phase), 0, 0.2);
}

TEST(Motion, TurningTakesBackTheYawPitchJointsPitchAtTheHip) {
  WalkGenerator::Params with, without;
  without.yaw_comp = 0;
  WalkGenerator a(with), b(without);
  double largest = 0;
  for (int k = 0; k < 150; ++k) {
    JointPose pa = a.Step(0.02, 0, 1), pb = b.Step(0.02, 0, 1);
    double yaw = At(pa, Joint::kLLeg1);
    EXPECT_NEAR(At(pa, Joint::kLLeg3) - At(pb, Joint::kLLeg3), 0.7071 * yaw, 1e-9);
    largest = std::min(largest, yaw);
  }
  EXPECT_LT(largest, -20);  // the left leg opened while turning left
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
}

TEST(Motion, GetUpsEndInTheStandPoseWithinTheNaoJointLimits) {
  // The official Nao model's limits (rcssserver3d naoleg.rsg / naoarm.rsg), left side; a target
  // beyond a stop only pushes against it, which hides what a keyframe table means.
  struct Range { Joint joint; double lo, hi; };
  const Range ranges[] = {
      {Joint::kLLeg1, -90, 1},   {Joint::kLLeg2, -25, 45},   {Joint::kLLeg3, -25, 100},
      {Joint::kLLeg4, -130, 1},  {Joint::kLLeg5, -45, 75},   {Joint::kLLeg6, -45, 25},
      {Joint::kLArm1, -120, 120}, {Joint::kLArm2, -1, 95},   {Joint::kLArm3, -120, 120},
      {Joint::kLArm4, -90, 1},
  };
  for (const auto& frames : {GetUpFromFront(), GetUpFromBack()}) {
    ASSERT_FALSE(frames.empty());
    EXPECT_EQ(frames.back().pose, StandPose());
    for (const Keyframe& k : frames) {
      EXPECT_GT(k.seconds, 0);
      for (const Range& r : ranges) {
        EXPECT_GE(At(k.pose, r.joint), r.lo) << static_cast<int>(r.joint);
        EXPECT_LE(At(k.pose, r.joint), r.hi) << static_cast<int>(r.joint);
      }
    }
  }
}

TEST(Motion, BackGetUpSquatsWithTheLegsSpreadAndTheFeetBesideTheHips) {
  // On rcssserver3d a sit-up and tuck with the feet in front of the hips tips the robot back
  // over; the back get-up that stands up goes through a "frog" squat: hip yaw-pitch opened, both
  // hips rolled out, knees and ankles fully flexed, both sides alike (rolls mirrored).
  bool frog = false;
  for (const Keyframe& k : GetUpFromBack()) {
    const JointPose& p = k.pose;
    frog = frog || (At(p, Joint::kLLeg1) <= -60 && At(p, Joint::kRLeg1) <= -60 &&
                    At(p, Joint::kLLeg2) >= 40 && At(p, Joint::kRLeg2) <= -40 &&
                    At(p, Joint::kLLeg4) <= -125 && At(p, Joint::kRLeg4) <= -125 &&
                    At(p, Joint::kLLeg5) >= 70 && At(p, Joint::kRLeg5) >= 70);
  }
  EXPECT_TRUE(frog);
}

// One perception: lying on the belly (ACC along -y) with the given gyro rates.
Perception Lying(double now, double gyro) {
  PerceptionParser parser;
  Perception p;
  std::string error;
  char text[256];
  std::snprintf(text, sizeof text,
                "(time (now %.2f))(GS (t 0.00) (pm PlayOn))(GYR (n torso) (rt %.1f 0 0))"
                "(ACC (n torso) (a 0 -9.8 0))",
                now, gyro);
  EXPECT_TRUE(parser.Parse(text, &p, &error)) << error;
  return p;
}

TEST(Motion, GetUpWaitsUntilTheBodyIsAtRestOrTheSettleTimeIsOver) {
  for (double gyro : {0.0, 200.0}) {
    MotionEngine engine;
    WorldModel world;
    double now = 1.0;
    int cycles = 0;
    std::string commands;
    // The accelerometer is low-pass filtered: step until the world model calls it a fall.
    while (!world.posture().fallen && cycles < 200) {
      world.Update(Lying(now += 0.02, gyro));
      ++cycles;
    }
    ASSERT_TRUE(world.posture().fallen);
    int waited = 0;
    while (engine.activity() != MotionEngine::Activity::kGetUp && waited < 100) {
      world.Update(Lying(now += 0.02, gyro));
      engine.Step(MotionRequest::GetUp(), world, &commands);
      ++waited;
    }
    EXPECT_EQ(engine.activity(), MotionEngine::Activity::kGetUp) << gyro;
    if (gyro == 0) {
      EXPECT_EQ(waited, 1);  // at rest: at once
    } else {
      // Still turning: only after the settle time (30 cycles of 0.02 s).
      EXPECT_NEAR(waited * 0.02, MotionEngine::kSettleSeconds, 0.03);
    }
    EXPECT_EQ(engine.get_ups(), 1);
  }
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
