// Keyframe motions: the get-up sequences and the player that interpolates them.
#include "simspark/motion.h"

#include <initializer_list>
#include <vector>

#include "simspark/angles.h"

namespace kse::simspark {

namespace {

// One get-up keyframe: both legs and both arms. Roll and yaw angles are given for the left side
// and mirrored for the right (as SetLeg and SetArm do), so a sequence may be asymmetric only by
// giving the right side its own angles.
struct Leg {
  double hip_yaw_pitch, hip_roll, hip_pitch, knee, ankle_pitch, ankle_roll;
};
struct Arm {
  double shoulder_pitch, shoulder_roll, elbow_yaw, elbow_roll;
};
struct GetUpFrame {
  double seconds;
  Leg left_leg, right_leg;
  Arm left_arm, right_arm;
};

GetUpFrame Both(double seconds, Leg leg, Arm arm) { return {seconds, leg, leg, arm, arm}; }

JointPose FramePose(const GetUpFrame& f) {
  JointPose pose{};
  for (BodySide side : {BodySide::kLeft, BodySide::kRight}) {
    bool left = side == BodySide::kLeft;
    const Leg& l = left ? f.left_leg : f.right_leg;
    const Arm& a = left ? f.left_arm : f.right_arm;
    SetLeg(&pose, side, l.hip_yaw_pitch, l.hip_roll, l.hip_pitch, l.knee, l.ankle_pitch,
           l.ankle_roll);
    SetArm(&pose, side, a.shoulder_pitch, a.shoulder_roll, a.elbow_yaw, a.elbow_roll);
  }
  return pose;
}

// The frames, then the stand pose (the walk at rest) over `stand_seconds`.
std::vector<Keyframe> Sequence(std::initializer_list<GetUpFrame> frames, double stand_seconds) {
  std::vector<Keyframe> out;
  for (const GetUpFrame& f : frames) out.push_back({f.seconds, FramePose(f)});
  out.push_back({stand_seconds, StandPose()});
  return out;
}

}  // namespace

std::vector<Keyframe> GetUpFromFront() {
  // Lying on the belly. Found by a hill-climbing search on rcssserver3d 0.7.1 (official Nao
  // model) from a continuous fitness (torso height and weight on the feet): pike the hips up
  // with the arms back along the body, snap the knees under the hips while the arms swing out,
  // open the hip yaw-pitch (it adds hip flexion beyond the hip pitch's 100-degree limit), so the
  // hips can sit back between the heels; then the ankles flex fully to put the feet flat under
  // the hips, and from that squat the robot rises. It stood up after 14 of 15 front falls on
  // official 0.7.1 and 6 of 6 on NaoTH 0.7.3 (docs/frameworks/simspark-real-server.md). The
  // angles are the search's own: a candidate rounded to whole degrees failed 2 times in 3.
  // Legs: {hip yaw-pitch, hip roll, hip pitch, knee, ankle pitch, ankle roll};
  // arms: {shoulder pitch, shoulder roll, elbow yaw, elbow roll}.
  return Sequence(
      {
          Both(0.504, {-13.8, -12.7, 80, -18.8, -34.8, 12}, {-120, 1.7, -67, -85.7}),  // pike
          Both(0.1, {-29.6, 5.6, 83.7, -110.9, -31.5, -2}, {29.9, 45, 16.6, -34.7}),  // knees in
          Both(0.402, {-30.7, -24.7, 94.3, -102, -0.7, -12.8}, {-22, 53.2, -105.8, -14}),  // back
          Both(0.1, {-30, 1.1, 92, -95.2, 75, 12}, {-37, 52.2, -108.2, -12.7}),  // feet flat
          Both(0.545, {-29, -14, 99.1, -124.6, 67, 4.3}, {28.6, -0.9, -6.6, -11.1}),  // squat
      },
      0.8);
}

std::vector<Keyframe> GetUpFromBack() {
  // Lying on the back: a "frog" squat. A plain sit-up and tuck tips the robot back over (the hip
  // pitch stops at 100 degrees with the feet in front of the hips). Instead the hip yaw-pitch
  // opens to -67..-82 degrees and the hips roll out 45 degrees, so the legs spread wide and the
  // tilted joints add hip flexion; the arms, down behind the back, prop the torso up while the
  // knees tuck and the ankles flex fully, which puts the feet beside the hips instead of in front
  // of them; then the arms swing forward, the legs close under the hips and the robot rises from
  // that squat. Found by a hill-climbing search on rcssserver3d 0.7.1 (official Nao model) from
  // the same continuous fitness as GetUpFromFront, seeded by hand with this frog shape
  // (docs/frameworks/simspark-real-server.md, "Getting up"). It stood up after 13 of 13 back
  // falls on official 0.7.1 and 3 of 3 on NaoTH 0.7.3. The angles are the search's own.
  // Legs: {hip yaw-pitch, hip roll, hip pitch, knee, ankle pitch, ankle roll};
  // arms: {shoulder pitch, shoulder roll, elbow yaw, elbow roll}.
  return Sequence(
      {
          Both(0.741, {1, -13.1, -22.5, 1, -20.5, 0.1}, {-120, 26, 45.3, -4.5}),  // arms behind
          Both(1.022, {-66.7, 43.4, 100, -54.8, -29.4, 13.9}, {-120, -0.1, 59, 1}),  // sit, spread
          Both(0.701, {-75.2, 44.5, 100, -95.6, 38.6, -2.6}, {-92.9, 55.1, -55.7, -25.6}),  // tuck
          Both(0.371, {-82.2, 45, 71.3, -130, 75, 1.1}, {7.1, 56.6, 88.7, -50.8}),  // frog squat
          Both(0.541, {-14.4, -14.9, 100, -103.5, 47.4, 12}, {-5, 4.5, 97.5, 0.5}),  // legs in
      },
      0.8);
}

void KeyframePlayer::Start(std::vector<Keyframe> frames, const JointPose& from) {
  frames_ = std::move(frames);
  from_ = from;
  index_ = 0;
  t_ = 0;
}

JointPose KeyframePlayer::Step(double dt) {
  if (done()) return frames_.empty() ? from_ : frames_.back().pose;
  t_ += dt;
  while (index_ < frames_.size() && t_ >= frames_[index_].seconds) {
    t_ -= frames_[index_].seconds;
    from_ = frames_[index_].pose;
    ++index_;
  }
  if (done()) return from_;
  const Keyframe& k = frames_[index_];
  double a = k.seconds > 0 ? t_ / k.seconds : 1;
  JointPose pose{};
  for (std::size_t j = 0; j < pose.size(); ++j) pose[j] = from_[j] + a * (k.pose[j] - from_[j]);
  return pose;
}

}  // namespace kse::simspark
