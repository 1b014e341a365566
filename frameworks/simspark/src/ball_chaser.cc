// A hand-written ball chaser: the LogicalAgent's logic as plain code, one decision per cycle.
#include "simspark/ball_chaser.h"

#include <cmath>

namespace kse::simspark {

void BallChaser::Enter(State state, AgentContext& context) {
  if (entered_ && state == state_) return;  // keep the request (and its serial) while in a state
  entered_ = true;
  state_ = state;
  switch (state) {
    case State::kStandUp: context.motion = MotionRequest::GetUp(); break;
    case State::kSearch: context.motion = MotionRequest::SearchBall(); break;
    case State::kTurn: context.motion = MotionRequest::TurnToBall(); break;
    case State::kWalk: context.motion = MotionRequest::WalkToBall(); break;
    case State::kPossess: context.motion = MotionRequest::Stand(); break;
    case State::kPause: context.motion = MotionRequest::Stand(); break;
  }
}

void BallChaser::Step(AgentContext& context) {
  const WorldModel& world = context.world;
  const BallPercept& ball = world.ball();
  if (world.posture().fallen) {
    Enter(State::kStandUp, context);
    return;
  }
  if (!world.game().playing) {
    Enter(State::kPause, context);
    return;
  }
  if (!ball.ballFound) {
    Enter(State::kSearch, context);
  } else if (ball.distance < 0.3) {
    Enter(State::kPossess, context);
  } else if (std::fabs(ball.horizontalAngle) > 20 && state_ != State::kWalk) {
    Enter(State::kTurn, context);
  } else if (std::fabs(ball.horizontalAngle) < 12 || state_ == State::kWalk) {
    Enter(State::kWalk, context);
  }
}

}  // namespace kse::simspark
