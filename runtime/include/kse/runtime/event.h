// Events and their payloads: what the queue holds, including inter-agent messages P(sender,receiver,content).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "kse/runtime/chart.h"

namespace kse::rt {

/// A role id of the MessageHub; kNoRole outside messages, kAnyRole addresses every other member.
using RoleId = std::int16_t;
inline constexpr RoleId kNoRole = -1;
inline constexpr RoleId kAnyRole = -2;

/// A small fixed-size payload, copied by value: no heap, trivially copyable.
struct Payload {
  static constexpr std::size_t kCapacity = 32;

  RoleId sender = kNoRole;    // set by Engine::Send for messages
  RoleId receiver = kNoRole;  // the addressed role (kAnyRole for a broadcast)
  std::uint8_t size = 0;      // bytes used in data
  std::array<unsigned char, kCapacity> data{};

  /// A payload holding a copy of `value` (a trivially copyable type of at most kCapacity bytes).
  template <class T>
  static Payload Of(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>, "payloads are copied bytewise");
    static_assert(sizeof(T) <= kCapacity, "payload type too large");
    Payload p;
    std::memcpy(p.data.data(), &value, sizeof(T));
    p.size = static_cast<std::uint8_t>(sizeof(T));
    return p;
  }
  /// A payload holding `text`, truncated to kCapacity - 1 bytes and NUL-terminated.
  static Payload Text(const char* text);

  /// Copies the payload into *out if it holds exactly sizeof(T) bytes.
  template <class T>
  bool Get(T* out) const {
    static_assert(std::is_trivially_copyable_v<T>, "payloads are copied bytewise");
    if (size != sizeof(T)) return false;
    std::memcpy(out, data.data(), sizeof(T));
    return true;
  }
  /// The payload as text (valid for payloads made by Text()).
  const char* AsText() const { return reinterpret_cast<const char*>(data.data()); }
};

/// An event instance: its id and payload.
struct Event {
  EventId id = kNoEvent;
  Payload payload;
};

}  // namespace kse::rt
