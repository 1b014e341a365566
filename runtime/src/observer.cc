// Defaults of the observer hook, kind names and payload text.
#include "kse/runtime/observer.h"

#include <algorithm>
#include <cstring>

namespace kse::rt {

Observer::~Observer() = default;
void Observer::OnEntered(const Engine& /*engine*/, StateId /*state*/) {}
void Observer::OnExited(const Engine& /*engine*/, StateId /*state*/) {}
void Observer::OnTransition(const Engine& /*engine*/, TransitionId /*transition*/) {}
void Observer::OnEvent(const Engine& /*engine*/, const Event& /*event*/, EventFate /*fate*/) {}
void Observer::OnTimerFired(const Engine& /*engine*/, TimerId /*timer*/) {}

const char* KindName(Kind kind) {
  switch (kind) {
    case Kind::kOr: return "or";
    case Kind::kAnd: return "and";
    case Kind::kBasic: return "basic";
    case Kind::kStart: return "start";
    case Kind::kEnd: return "end";
    case Kind::kCondition: return "condition";
  }
  return "?";
}

Payload Payload::Text(const char* text) {
  Payload p;
  const std::size_t n = text == nullptr ? 0 : std::min(std::strlen(text), kCapacity - 1);
  if (n > 0) std::memcpy(p.data.data(), text, n);
  p.data[n] = 0;
  p.size = static_cast<std::uint8_t>(n + 1);
  return p;
}

}  // namespace kse::rt
