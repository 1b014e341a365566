// Agent.h: the keyboard agent (one of f l r g s c per line on stdin).
#ifndef AGENT_H
#define AGENT_H

#include "Action.h"
#include "Percept.h"

class Agent {
 public:
  Agent();
  ~Agent();
  void Initialize();
  Action Process(Percept& percept);
  void GameOver(int score);
};

#endif  // AGENT_H
