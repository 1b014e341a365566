// ThreadedRunner: one thread stepping one engine at a fixed period, under a mutex.
#include "kse/runtime/threaded_runner.h"

namespace kse::rt {

ThreadedRunner::ThreadedRunner(Engine& engine, std::chrono::milliseconds period)
    : engine_(engine), period_(period.count() > 0 ? period : std::chrono::milliseconds(1)) {}

ThreadedRunner::~ThreadedRunner() { Stop(); }

void ThreadedRunner::Start() {
  if (thread_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_requested_ = false;
    engine_.Start();
  }
  thread_ = std::thread(&ThreadedRunner::Loop, this);
}

void ThreadedRunner::Stop() {
  if (!thread_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_requested_ = true;
  }
  wake_.notify_all();
  thread_.join();
  std::lock_guard<std::mutex> lock(mutex_);
  engine_.Stop();
}

bool ThreadedRunner::Post(EventId event, const Payload& payload) {
  std::lock_guard<std::mutex> lock(mutex_);
  return engine_.Post(event, payload);
}

void ThreadedRunner::Loop() {
  auto next = std::chrono::steady_clock::now();
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stop_requested_) {
    engine_.Step();
    steps_.fetch_add(1);
    next += period_;
    const auto now = std::chrono::steady_clock::now();
    if (next < now) next = now;  // a slow step: no burst of catch-up steps
    wake_.wait_until(lock, next, [this] { return stop_requested_; });
  }
}

}  // namespace kse::rt
