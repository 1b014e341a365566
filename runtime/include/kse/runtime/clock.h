// The injected time source: milliseconds as int64, steady on robots, simulated in tests.
#pragma once

#include <cstdint>

namespace kse::rt {

/// Milliseconds since an arbitrary epoch. Must not go backwards; the engine reports it if it does.
class Clock {
 public:
  virtual ~Clock();
  virtual std::int64_t NowMs() const = 0;
};

/// std::chrono::steady_clock in milliseconds: the clock for robots and real-time hosts.
class SteadyClock final : public Clock {
 public:
  std::int64_t NowMs() const override;
};

/// Time that moves only when told: tests, simulators, replay.
class ManualClock final : public Clock {
 public:
  explicit ManualClock(std::int64_t start_ms = 0) : now_(start_ms) {}
  std::int64_t NowMs() const override { return now_; }
  void Set(std::int64_t ms) { now_ = ms; }
  /// Adds `ms`, saturating at INT64_MAX.
  void Advance(std::int64_t ms);

 private:
  std::int64_t now_;
};

/// a + b for b >= 0, saturating at INT64_MAX instead of overflowing.
std::int64_t SaturatingAdd(std::int64_t a, std::int64_t b);

}  // namespace kse::rt
