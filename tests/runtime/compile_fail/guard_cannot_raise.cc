// Compile-fail: a guard gets a const Engine, so it cannot raise events or arm timers.
#include "kse/runtime/engine.h"

struct Bb {};

bool Guard(Bb& /*bb*/, const kse::rt::Engine& k) {
#ifdef KSE_COMPILE_FAIL
  k.Raise(0);
#endif
  return k.TimeoutCheck(0);
}

int main() { return Guard != nullptr ? 0 : 1; }
