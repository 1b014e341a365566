// The reference bots as BWAPI modules: newAIModule and gameInit, as a BWAPI 4.x host loads them.
#include <BWAPI.h>

#include "reference_bots.h"

#ifndef KSE_REFERENCE_BOT
#define KSE_REFERENCE_BOT ThesisBot
#endif

extern "C" __attribute__((visibility("default"))) void gameInit(BWAPI::Game* game) { BWAPI::BroodwarPtr = game; }

extern "C" __attribute__((visibility("default"))) BWAPI::AIModule* newAIModule() {
  return new kse::starcraft::KSE_REFERENCE_BOT();
}
