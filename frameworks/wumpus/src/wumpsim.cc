// wumpsim.cc: the wumpsim program; links with whichever Agent implementation is built in.
#include "Agent.h"
#include "simulator.h"

int main(int argc, char** argv) { return wumpus::SimulatorMain<Agent>(argc, argv); }
