// The consumer's program: steps the generated wumpie behavior and prints what the test checks.
#include <cstdio>

#include "kse/runtime/clock.h"
#include "wumpie_behavior.h"

int main() {
  kse::rt::ManualClock clock;
  wumpie::Behavior behavior(&clock);
  std::printf("initial posY=%d\n", behavior.blackboard().getVar_posY());
  behavior.Start();
  for (int i = 0; i < 3; ++i) {
    clock.Advance(100);
    behavior.Step();
  }
  std::printf("running=%d config=%s\n", behavior.getStatechartIsRunning() ? 1 : 0, behavior.ConfigurationText().c_str());
  return 0;
}
