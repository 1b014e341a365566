// Clocks: the steady clock for robots, the manual clock for tests and simulators.
#include "kse/runtime/clock.h"

#include <chrono>
#include <limits>

namespace kse::rt {

Clock::~Clock() = default;

std::int64_t SteadyClock::NowMs() const {
  using std::chrono::duration_cast;
  using std::chrono::milliseconds;
  return duration_cast<milliseconds>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

void ManualClock::Advance(std::int64_t ms) { now_ = SaturatingAdd(now_, ms); }

std::int64_t SaturatingAdd(std::int64_t a, std::int64_t b) {
  constexpr std::int64_t kMax = std::numeric_limits<std::int64_t>::max();
  constexpr std::int64_t kMin = std::numeric_limits<std::int64_t>::min();
  if (b > 0 && a > kMax - b) return kMax;
  if (b < 0 && a < kMin - b) return kMin;
  return a + b;
}

}  // namespace kse::rt
