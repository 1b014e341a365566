// ThreadedRunner: the original engine's Start()/Stop() thread, stepping a machine at a fixed period.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>

#include "kse/runtime/engine.h"

namespace kse::rt {

/// Optional: the synchronous Engine::Step() stays the primary API. The runner owns one thread
/// that calls Step() every `period` (steady clock, no drift accumulation) under a mutex. While it
/// runs, touch the engine or its blackboard only through Post() or WithLock().
class ThreadedRunner {
 public:
  ThreadedRunner(Engine& engine, std::chrono::milliseconds period);
  ThreadedRunner(const ThreadedRunner&) = delete;
  ThreadedRunner& operator=(const ThreadedRunner&) = delete;
  ~ThreadedRunner();  // Stop()

  /// Starts the engine and the thread (no-op while running).
  void Start();
  /// Stops the thread (waits for the step in progress), then the engine.
  void Stop();
  bool IsRunning() const { return thread_.joinable(); }
  /// Thread-safe Engine::Post.
  bool Post(EventId event, const Payload& payload = {});
  /// Runs f() while holding the step lock: read or write the blackboard, query the engine.
  template <class F>
  decltype(auto) WithLock(F&& f) {
    std::lock_guard<std::mutex> lock(mutex_);
    return f();
  }
  /// Steps taken by the thread.
  std::int64_t Steps() const { return steps_.load(); }

 private:
  void Loop();

  Engine& engine_;
  std::chrono::milliseconds period_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_requested_ = false;
  std::atomic<std::int64_t> steps_{0};
  std::thread thread_;
};

}  // namespace kse::rt
