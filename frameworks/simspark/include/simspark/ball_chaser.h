// A hand-written behavior for tests and until the emitter exists: find ball, turn, walk to it.
#pragma once

#include "simspark/agent.h"

namespace kse::simspark {

class BallChaser : public AgentBehavior {
 public:
  enum class State { kStandUp, kSearch, kTurn, kWalk, kPossess, kPause };
  void Step(AgentContext& context) override;
  State state() const { return state_; }

 private:
  void Enter(State state, AgentContext& context);
  State state_ = State::kPause;
  bool entered_ = false;
};

}  // namespace kse::simspark
