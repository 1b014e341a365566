// bwapi_standin_run: loads a bot module (--module LIB.so, via newAIModule/gameInit) and runs it in the stand-in.
#include "match.h"

int main(int argc, char** argv) { return kse::starcraft::RunHost(argc, argv, nullptr); }
