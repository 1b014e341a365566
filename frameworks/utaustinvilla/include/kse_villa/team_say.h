// The say/hear bridge of generated utaustinvilla behaviors: P(sender, receiver, content) messages over the server's say.
// A kse::rt::MessageHub::Remote that queues what the behavior sends, takes a say slot of the base code's
// own schedule for it, and decodes the team mates' kse messages out of the server's hear perceptions.
// Header-only (the glue of every generated behavior includes it), no base-code header needed.
#pragma once

#include <cstddef>
#include <cstring>
#include <deque>
#include <string>
#include <string_view>
#include <vector>

#include "kse/runtime/event.h"
#include "kse/runtime/message_hub.h"

namespace kse::villa {

/// The server relays at most 20 printable characters other than space and the round brackets.
inline constexpr std::size_t kSayMaxLength = 20;
/// A role on the wire: one base-62 digit, or '*' for every team mate.
inline constexpr int kWireMaxRole = 61;

/// One P message: the event's name, the sender's and receiver's roles, the content text.
struct SaidMessage {
  kse::rt::RoleId sender = kse::rt::kNoRole;
  kse::rt::RoleId receiver = kse::rt::kAnyRole;
  std::string event;
  std::string content;
  bool operator==(const SaidMessage& o) const {
    return sender == o.sender && receiver == o.receiver && event == o.event && content == o.content;
  }
};

namespace wire {

inline constexpr char kDigits[] = "0123456789abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ";

inline int DigitValue(char c) {
  const char* at = std::strchr(kDigits, c);
  return c != 0 && at != nullptr ? static_cast<int>(at - kDigits) : -1;
}
inline bool IsWordChar(char c) { return c == '_' || DigitValue(c) >= 0; }
inline char Check(std::string_view text) {
  unsigned sum = 0;
  for (char c : text) sum = sum * 31u + static_cast<unsigned char>(c);
  return kDigits[sum % 62u];
}

}  // namespace wire

/// `K<s><r><event>.<content><check>`: s and r base-62 role digits (r '*': a broadcast), event and
/// content of [A-Za-z0-9_], check a base-62 digit over the rest. The '.' is outside the base code's
/// own message alphabet, so its decoder rejects these and this one rejects the base code's. False
/// when `m` cannot be said (too long, a role out of range, a character outside the alphabet).
inline bool EncodeSay(const SaidMessage& m, std::string* out) {
  if (m.sender < 0 || m.sender > kWireMaxRole) return false;
  if (m.receiver != kse::rt::kAnyRole && (m.receiver < 0 || m.receiver > kWireMaxRole)) return false;
  if (m.event.empty()) return false;
  for (char c : m.event + m.content) {
    if (!wire::IsWordChar(c)) return false;
  }
  std::string s = "K";
  s += wire::kDigits[m.sender];
  s += m.receiver == kse::rt::kAnyRole ? '*' : wire::kDigits[m.receiver];
  s += m.event + "." + m.content;
  s += wire::Check(s);
  if (s.size() > kSayMaxLength) return false;
  *out = std::move(s);
  return true;
}

/// The inverse of EncodeSay: false for anything else (never reads out of `text`).
inline bool DecodeSay(std::string_view text, SaidMessage* out) {
  if (text.size() < 6 || text.size() > kSayMaxLength || text[0] != 'K') return false;
  if (wire::Check(text.substr(0, text.size() - 1)) != text.back()) return false;
  const int sender = wire::DigitValue(text[1]);
  const int receiver = text[2] == '*' ? kse::rt::kAnyRole : wire::DigitValue(text[2]);
  if (sender < 0 || (receiver < 0 && receiver != kse::rt::kAnyRole)) return false;
  const std::string_view body = text.substr(3, text.size() - 4);
  const std::size_t dot = body.find('.');
  if (dot == std::string_view::npos || dot == 0) return false;
  for (std::size_t i = 0; i < body.size(); ++i) {
    if (i != dot && !wire::IsWordChar(body[i])) return false;
  }
  out->sender = static_cast<kse::rt::RoleId>(sender);
  out->receiver = static_cast<kse::rt::RoleId>(receiver);
  out->event.assign(body.substr(0, dot));
  out->content.assign(body.substr(dot + 1));
  return true;
}

/// The kse messages of one server message's hear perceptions, `(hear [team] time self|angle text)`:
/// the team mates' (team `team`, or no team field as older servers send), never our own ("self").
inline std::vector<SaidMessage> HeardMessages(std::string_view server_message, std::string_view team) {
  std::vector<SaidMessage> heard;
  for (std::size_t at = server_message.find("(hear "); at != std::string_view::npos;
       at = server_message.find("(hear ", at + 1)) {
    const std::size_t end = server_message.find(')', at);
    if (end == std::string_view::npos) break;
    std::vector<std::string_view> tokens;
    std::string_view rest = server_message.substr(at + 6, end - at - 6);
    while (!rest.empty()) {
      const std::size_t space = rest.find(' ');
      const std::string_view token = rest.substr(0, space);
      if (!token.empty()) tokens.push_back(token);
      if (space == std::string_view::npos) break;
      rest.remove_prefix(space + 1);
    }
    if (tokens.size() == 4 && tokens[0] != team) continue;  // the other team's
    if (tokens.size() != 3 && tokens.size() != 4) continue;
    if (tokens[tokens.size() - 2] == "self") continue;
    SaidMessage m;
    if (DecodeSay(tokens.back(), &m)) heard.push_back(std::move(m));
  }
  return heard;
}

/// The radio: MessageHub::Remote (Transmit queues), the say slot, and the hear side.
///
/// The base code says its own team message (ball and own position) in the slot of uniform number u:
/// server cycle c with c % (2 * agents) == 2 * (u - 1), one team mate every two cycles, which is all the
/// server lets a player hear. The radio takes every other one of those turns while a kse message waits
/// (the base code's message then goes out every 0.88 s instead of 0.44 s), and every turn in which the
/// base code has nothing to say. Identical waiting messages are sent once; at most kQueueCapacity wait
/// (the oldest is dropped).
class TeamSay final : public kse::rt::MessageHub::Remote {
 public:
  static constexpr std::size_t kQueueCapacity = 8;
  struct Stats {
    long queued = 0, merged = 0, dropped = 0, unencodable = 0, said = 0, heard = 0, delivered = 0;
  };

  void Transmit(const char* event_name, const kse::rt::Payload& payload) override {
    SaidMessage m;
    m.event = event_name != nullptr ? event_name : "";
    m.sender = payload.sender;
    m.receiver = payload.receiver;
    if (payload.size > 0) {
      const std::size_t n = payload.size - 1u;
      if (payload.size > kse::rt::Payload::kCapacity || payload.data[n] != 0 || std::strlen(payload.AsText()) != n) {
        ++stats_.unencodable;
        return;
      }
      m.content.assign(payload.AsText(), n);
    }
    std::string said;
    if (!EncodeSay(m, &said)) {
      ++stats_.unencodable;
      return;
    }
    for (const std::string& waiting : queue_) {
      if (waiting == said) {
        ++stats_.merged;
        return;
      }
    }
    if (queue_.size() == kQueueCapacity) {
      queue_.pop_front();
      ++stats_.dropped;
    }
    queue_.push_back(std::move(said));
    ++stats_.queued;
  }

  /// The action string of one cycle with the say command it should carry: `action` as the base code
  /// composed it, at server time `now` for uniform number `unum` of a team of `agents` slots.
  std::string Say(std::string action, double now, int unum, int agents) {
    const int slots = 2 * agents;
    const long cycle = static_cast<long>(now * 50 + 0.1);
    if (queue_.empty() || slots <= 0 || cycle % slots != 2 * (unum - 1)) return action;
    const std::size_t base = action.find("(say ");
    const bool base_says = base != std::string::npos;
    if (base_says && (cycle / slots) % 2 == 0) return action;  // the base code's turn
    if (base_says) action.erase(base, action.find(')', base) + 1 - base);
    action += "(say " + queue_.front() + ")";
    queue_.pop_front();
    ++stats_.said;
    return action;
  }

  /// Takes in the team mates' kse messages of one server message (the latest cycle's only).
  void Hear(std::string_view server_message, std::string_view team) {
    incoming_ = HeardMessages(server_message, team);
    stats_.heard += static_cast<long>(incoming_.size());
  }

  /// Posts the messages heard this cycle to the hub's members (once); returns the deliveries.
  int ReceiveInto(kse::rt::MessageHub& hub) {
    int deliveries = 0;
    for (const SaidMessage& m : incoming_) {
      kse::rt::Payload p = kse::rt::Payload::Text(m.content.c_str());
      p.sender = m.sender;
      p.receiver = m.receiver;
      deliveries += hub.Receive(m.event.c_str(), p);
    }
    incoming_.clear();
    stats_.delivered += deliveries;
    return deliveries;
  }

  std::size_t Waiting() const { return queue_.size(); }
  const Stats& stats() const { return stats_; }

 private:
  std::deque<std::string> queue_;
  std::vector<SaidMessage> incoming_;
  Stats stats_;
};

}  // namespace kse::villa
