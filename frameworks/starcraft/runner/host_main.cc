// main() for a host built with the bot linked in: the bot's newAIModule export makes the bot.
#include "BWAPI.h"
#include "match.h"

extern "C" BWAPI::AIModule* newAIModule();

int main(int argc, char** argv) { return kse::starcraft::RunHost(argc, argv, &newAIModule); }
