// A framed TCP connection: blocking sends, receives with a timeout, robust to partial reads.
#include "simspark/connection.h"

#include <cerrno>
#include <cstring>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <utility>

namespace kse::simspark {

Connection::~Connection() { Close(); }

Connection::Connection(Connection&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)),
      decoder_(std::move(other.decoder_)),
      error_(std::move(other.error_)) {}

Connection& Connection::operator=(Connection&& other) noexcept {
  if (this != &other) {
    Close();
    fd_ = std::exchange(other.fd_, -1);
    decoder_ = std::move(other.decoder_);
    error_ = std::move(other.error_);
  }
  return *this;
}

void Connection::Close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

bool Connection::Connect(const std::string& host, int port, std::string* error) {
  Close();
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* list = nullptr;
  std::string service = std::to_string(port);
  int rc = ::getaddrinfo(host.c_str(), service.c_str(), &hints, &list);
  if (rc != 0) {
    *error = "cannot resolve " + host + ": " + ::gai_strerror(rc);
    return false;
  }
  std::string last = "no address";
  for (addrinfo* a = list; a != nullptr; a = a->ai_next) {
    int fd = ::socket(a->ai_family, a->ai_socktype, a->ai_protocol);
    if (fd < 0) continue;
    if (::connect(fd, a->ai_addr, a->ai_addrlen) == 0) {
      int one = 1;
      ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
      fd_ = fd;
      break;
    }
    last = std::strerror(errno);
    ::close(fd);
  }
  ::freeaddrinfo(list);
  if (fd_ < 0) {
    *error = "cannot connect to " + host + ":" + service + ": " + last;
    return false;
  }
  decoder_ = FrameDecoder();
  return true;
}

Connection::Result Connection::Send(std::string_view payload) {
  if (fd_ < 0) return Result::kClosed;
  out_.clear();
  AppendFrame(payload, &out_);
  std::size_t sent = 0;
  while (sent < out_.size()) {
    ssize_t n = ::send(fd_, out_.data() + sent, out_.size() - sent, MSG_NOSIGNAL);
    if (n < 0) {
      if (errno == EINTR) continue;
      if (errno == EAGAIN || errno == EWOULDBLOCK) {
        pollfd p{fd_, POLLOUT, 0};
        ::poll(&p, 1, 100);
        continue;
      }
      error_ = std::strerror(errno);
      return errno == EPIPE || errno == ECONNRESET ? Result::kClosed : Result::kError;
    }
    sent += static_cast<std::size_t>(n);
  }
  return Result::kOk;
}

bool Connection::TakeFrame(std::string* payload) {
  std::string_view frame;
  if (decoder_.Next(&frame) != FrameDecoder::Status::kFrame) return false;
  payload->assign(frame.data(), frame.size());
  return true;
}

Connection::Result Connection::ReadSome(int timeout_ms) {
  pollfd p{fd_, POLLIN, 0};
  int rc;
  do {
    rc = ::poll(&p, 1, timeout_ms);
  } while (rc < 0 && errno == EINTR);
  if (rc < 0) {
    error_ = std::strerror(errno);
    return Result::kError;
  }
  if (rc == 0) return Result::kTimeout;
  char buffer[16384];
  ssize_t n;
  do {
    n = ::recv(fd_, buffer, sizeof buffer, 0);
  } while (n < 0 && errno == EINTR);
  if (n == 0) return Result::kClosed;
  if (n < 0) {
    if (errno == EAGAIN || errno == EWOULDBLOCK) return Result::kTimeout;
    error_ = std::strerror(errno);
    return errno == ECONNRESET ? Result::kClosed : Result::kError;
  }
  decoder_.Append(buffer, static_cast<std::size_t>(n));
  return Result::kOk;
}

Connection::Result Connection::Receive(std::string* payload, int timeout_ms) {
  if (fd_ < 0) return Result::kClosed;
  for (;;) {
    std::string_view frame;
    auto status = decoder_.Next(&frame);
    if (status == FrameDecoder::Status::kTooLarge) {
      error_ = "frame longer than the 1 MiB limit";
      return Result::kError;
    }
    if (status == FrameDecoder::Status::kFrame) {
      payload->assign(frame.data(), frame.size());
      return Result::kOk;
    }
    Result r = ReadSome(timeout_ms);
    if (r != Result::kOk) return r;
  }
}

Connection::Result Connection::Poll(std::string* payload) {
  if (fd_ < 0) return Result::kClosed;
  if (TakeFrame(payload)) return Result::kOk;
  Result r = ReadSome(0);
  if (r != Result::kOk) return r;
  if (TakeFrame(payload)) return Result::kOk;
  if (decoder_.buffered() >= 4) {
    std::string_view frame;
    if (decoder_.Next(&frame) == FrameDecoder::Status::kTooLarge) {
      error_ = "frame longer than the 1 MiB limit";
      return Result::kError;
    }
  }
  return Result::kTimeout;
}

}  // namespace kse::simspark
