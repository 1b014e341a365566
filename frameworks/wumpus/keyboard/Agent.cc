// Agent.cc: the keyboard agent; unlike the original it stops the run at end of input.
#include "Agent.h"

#include <iostream>

#include "simulator.h"

Agent::Agent() = default;

Agent::~Agent() = default;

void Agent::Initialize() {}

Action Agent::Process(Percept& /*percept*/) {
  for (;;) {
    std::cout << "Action? " << std::flush;
    char key = 0;
    if (!(std::cin >> key)) {
      wumpus::RequestStop();
      return CLIMB;  // not carried out: the simulator ends the run
    }
    switch (key) {
      case 'f': return GOFORWARD;
      case 'l': return TURNLEFT;
      case 'r': return TURNRIGHT;
      case 'g': return GRAB;
      case 's': return SHOOT;
      case 'c': return CLIMB;
      default: std::cout << "Huh?" << std::endl;
    }
  }
}

void Agent::GameOver(int /*score*/) {}
