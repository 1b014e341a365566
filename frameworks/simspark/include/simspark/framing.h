// The SimSpark wire framing: a 4-byte big-endian length, then that many bytes of payload.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace kse::simspark {

/// Appends one framed message to `out`.
void AppendFrame(std::string_view payload, std::string* out);

/// Reassembles frames from a byte stream that arrives in arbitrary pieces.
class FrameDecoder {
 public:
  static constexpr std::size_t kMaxFrame = 1 << 20;  // real messages are a few KB (10 KB monitor)

  enum class Status { kFrame, kNeedMore, kTooLarge };

  void Append(const char* data, std::size_t size);
  /// Yields the next complete frame; the view stays valid until the next Append or Next.
  Status Next(std::string_view* frame);
  /// Bytes received but not yet returned as frames.
  std::size_t buffered() const { return buffer_.size() - read_; }

 private:
  std::string buffer_;
  std::size_t read_ = 0;
};

}  // namespace kse::simspark
