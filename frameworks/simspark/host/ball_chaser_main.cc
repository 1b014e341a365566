// Plugs the hand-written ball chaser into the agent program (kse_simspark_agent).
#include "simspark/ball_chaser.h"

std::unique_ptr<kse::simspark::AgentBehavior> kse::simspark::MakeAgentBehavior() {
  return std::make_unique<BallChaser>();
}
