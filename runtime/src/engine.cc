// The chart-independent half of a machine: timers, the event queue, messages, errors, configuration text.
#include "kse/runtime/engine.h"

#include <cstring>
#include <limits>

#include "kse/runtime/message_hub.h"

namespace kse::rt {

Engine::Engine(const char* name, const char* const* event_names, int event_count, const char* const* timer_names,
               int timer_count, Clock& clock, const Options& options)
    : name_(name != nullptr ? name : ""),
      event_names_(event_names),
      timer_names_(timer_names),
      event_count_(event_count),
      timer_count_(timer_count),
      clock_(&clock),
      now_(std::numeric_limits<std::int64_t>::min()),
      queue_capacity_(options.queue_capacity) {
  if (event_count < 0 || event_count > 32767 || (event_count > 0 && event_names == nullptr) || timer_count < 0 ||
      timer_count > 32767 || (timer_count > 0 && timer_names == nullptr)) {
    Report(ErrorId::kChartInvalid, "event or timer table: bad count or missing names");
    valid_ = false;
    return;
  }
  if (queue_capacity_ < 1 || queue_capacity_ > 32766) {
    Report(ErrorId::kChartInvalid, "Options::queue_capacity must be 1..32766");
    valid_ = false;
    return;
  }
  timers_.assign(static_cast<std::size_t>(timer_count), TimerSlot{});
  // One spare slot: a deferred event goes back to the head even when actions filled the queue.
  queue_.assign(static_cast<std::size_t>(queue_capacity_ + 1), Event{});
}

Engine::~Engine() {
  if (hub_ != nullptr) hub_->Leave(*this);
}

std::vector<std::string> Engine::ActiveConfiguration() const {
  std::vector<StateId> leaves(static_cast<std::size_t>(valid_ ? StateCount() : 0));
  const int n = leaves.empty() ? 0 : CollectActiveLeaves(leaves.data(), static_cast<int>(leaves.size()));
  std::vector<std::string> paths;
  paths.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) paths.emplace_back(StatePath(leaves[static_cast<std::size_t>(i)]));
  return paths;
}

std::string Engine::ConfigurationText() const {
  std::string text;
  for (const std::string& path : ActiveConfiguration()) {
    if (!text.empty()) text += ", ";
    text += path;
  }
  return text;
}

bool Engine::Post(EventId event, const Payload& payload) {
  if (event < 0 || event >= event_count_) {
    Report(ErrorId::kBadEventId, "Post/Raise with an event id outside the chart's event table");
    return false;
  }
  if (queue_size_ >= queue_capacity_) {
    Report(ErrorId::kQueueFull, EventName(event));
    return false;
  }
  int slot = queue_head_ + queue_size_;  // < 2 * slots: a subtraction wraps it (no division per post)
  if (slot > queue_capacity_) slot -= queue_capacity_ + 1;
  Event& e = queue_[static_cast<std::size_t>(slot)];
  e.id = event;
  e.payload = payload;
  ++queue_size_;
  return true;
}

void Engine::TimeoutAction(TimerId timer, std::int64_t ms) {
  if (timer < 0 || timer >= timer_count_) return Report(ErrorId::kBadTimerId, "TimeoutAction");
  if (ms < 0) {
    Report(ErrorId::kNegativeTimeout, TimerName(timer));
    ms = 0;
  }
  TimerSlot& slot = timers_[static_cast<std::size_t>(timer)];
  slot.expiry = SaturatingAdd(now_, ms);
  slot.armed = true;
  slot.notified = false;
}

bool Engine::TimeoutCheck(TimerId timer) const {
  if (timer < 0 || timer >= timer_count_) {
    Report(ErrorId::kBadTimerId, "TimeoutCheck");
    return false;
  }
  const TimerSlot& slot = timers_[static_cast<std::size_t>(timer)];
  return slot.armed && now_ >= slot.expiry;
}

bool Engine::Send(RoleId receiver, EventId event, const Payload& content) {
  if (hub_ == nullptr) {
    Report(ErrorId::kNoHub, event >= 0 && event < event_count_ ? EventName(event) : "?");
    return false;
  }
  if (event < 0 || event >= event_count_) {
    Report(ErrorId::kBadEventId, "Send with an event id outside the chart's event table");
    return false;
  }
  Payload p = content;
  p.sender = role_;
  p.receiver = receiver;
  return hub_->Queue(*this, event, p);
}

EventId Engine::FindEvent(const char* name) const {
  for (int i = 0; i < event_count_; ++i) {
    if (std::strcmp(event_names_[i], name) == 0) return static_cast<EventId>(i);
  }
  return kNoEvent;
}

const char* Engine::EventName(EventId event) const {
  return event >= 0 && event < event_count_ ? event_names_[event] : "?";
}

const char* Engine::TimerName(TimerId timer) const {
  return timer >= 0 && timer < timer_count_ ? timer_names_[timer] : "?";
}

void Engine::Report(ErrorId id, const char* what) const {
  const Error error{ErrorModule(id), id, name_, what};
  if (error_handler_ != nullptr) {
    error_handler_(error, error_user_);
  } else {
    OnError(error);
  }
}

void ReportArithmeticError(const Engine& engine, ErrorId id) {
  engine.Report(id, id == ErrorId::kDivisionByZero ? "integer division by zero in a guard or action"
                                                   : "the lowest integer divided by -1 in a guard or action");
}

void Engine::SampleClock() {
  const std::int64_t t = clock_->NowMs();
  if (t < now_) {
    Report(ErrorId::kClockWentBackwards, "the step keeps the previous time");
    return;
  }
  now_ = t;
}

void Engine::NotifyExpiredTimers() {
  for (std::size_t i = 0; i < timers_.size(); ++i) {
    TimerSlot& slot = timers_[i];
    if (slot.armed && !slot.notified && now_ >= slot.expiry) {
      slot.notified = true;
      if (observer_ != nullptr) observer_->OnTimerFired(*this, static_cast<TimerId>(i));
    }
  }
}

void Engine::SettleEvent() {
  EventFate fate = EventFate::kDiscarded;
  if (event_state_ == EventState::kSpent) {
    fate = EventFate::kConsumed;
  } else if (event_state_ == EventState::kDeferred) {
    fate = EventFate::kDeferred;
    queue_head_ = queue_head_ == 0 ? queue_capacity_ : queue_head_ - 1;
    queue_[static_cast<std::size_t>(queue_head_)] = current_;
    ++queue_size_;
  }
  event_state_ = EventState::kNone;
  if (observer_ != nullptr) observer_->OnEvent(*this, current_, fate);
}

void Engine::ResetTimers() {
  for (TimerSlot& slot : timers_) slot = TimerSlot{};
}

void Engine::ResetServices() {
  ResetTimers();
  queue_head_ = 0;
  queue_size_ = 0;
  current_ = Event{};
  event_state_ = EventState::kNone;
  event_preloaded_ = false;
}

std::size_t Engine::ServiceHeapBytes() const {
  return timers_.capacity() * sizeof(TimerSlot) + queue_.capacity() * sizeof(Event);
}

}  // namespace kse::rt
