// Compile-fail: a machine owns its configuration, timers and queue; it cannot be copied.
#include "kse/runtime/machine.h"

struct Bb {};

void Use(kse::rt::Machine<Bb>& m) {
#ifdef KSE_COMPILE_FAIL
  kse::rt::Machine<Bb> copy = m;
  copy.Step();
#else
  m.Step();
#endif
}

int main() { return Use != nullptr ? 0 : 1; }
