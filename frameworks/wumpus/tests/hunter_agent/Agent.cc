// Agent.cc: the hunter test agent; the map is kept across the tries of a trial.
#include "Agent.h"

Agent::Agent() = default;

Agent::~Agent() = default;

void Agent::Initialize() { knowledge_.StartTry(); }

Action Agent::Process(Percept& percept) {
  knowledge_.Update(percept);
  return knowledge_.Decide();
}

void Agent::GameOver(int /*score*/) {}
