// Agent.h: a test agent that plays by the hunter's knowledge alone (HunterKnowledge::Decide).
#ifndef AGENT_H
#define AGENT_H

#include "Action.h"
#include "Percept.h"
#include "hunter_knowledge.h"

class Agent {
 public:
  Agent();
  ~Agent();
  void Initialize();
  Action Process(Percept& percept);
  void GameOver(int score);

 private:
  hunter::HunterKnowledge knowledge_;
};

#endif  // AGENT_H
