// Compile-fail: a table row only takes guards over its own blackboard type.
#include "kse/runtime/engine.h"

struct Mine {};
struct Other {};

bool MyGuard(Mine& /*bb*/, const kse::rt::Engine& /*k*/) { return true; }
bool OtherGuard(Other& /*bb*/, const kse::rt::Engine& /*k*/) { return true; }

#ifdef KSE_COMPILE_FAIL
constexpr kse::rt::Transition<Mine> kRow = {1, 2, kse::rt::kNoEvent, &OtherGuard, nullptr, 1, 0, 1, 1, kse::rt::kNoState, false, ""};
#else
constexpr kse::rt::Transition<Mine> kRow = {1, 2, kse::rt::kNoEvent, &MyGuard, nullptr, 1, 0, 1, 1, kse::rt::kNoState, false, ""};
#endif

int main() { return kRow.source == 1 && OtherGuard != nullptr ? 0 : 1; }
