// A framed TCP connection to a SimSpark server (or, in the stand-in, to an agent).
#pragma once

#include <string>
#include <string_view>

#include "simspark/framing.h"

namespace kse::simspark {

class Connection {
 public:
  enum class Result { kOk, kTimeout, kClosed, kError };

  Connection() = default;
  /// Adopts a connected socket (e.g. one end of a socketpair, or an accepted client).
  explicit Connection(int fd) : fd_(fd) {}
  ~Connection();
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;
  Connection(Connection&& other) noexcept;
  Connection& operator=(Connection&& other) noexcept;

  /// Connects to host:port; on failure, error says why.
  bool Connect(const std::string& host, int port, std::string* error);
  bool connected() const { return fd_ >= 0; }
  int fd() const { return fd_; }
  void Close();

  /// Sends one framed message, all of it (partial writes are retried).
  Result Send(std::string_view payload);
  /// Waits up to timeout_ms (-1: forever) for one whole message.
  Result Receive(std::string* payload, int timeout_ms);
  /// Reads what is available without blocking and returns complete messages one at a time.
  Result Poll(std::string* payload);

  const std::string& error() const { return error_; }

 private:
  Result ReadSome(int timeout_ms);
  bool TakeFrame(std::string* payload);

  int fd_ = -1;
  FrameDecoder decoder_;
  std::string error_;
  std::string out_;
};

}  // namespace kse::simspark
