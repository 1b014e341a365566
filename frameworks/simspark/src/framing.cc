// The SimSpark wire framing: length-prefixed messages over a byte stream.
#include "simspark/framing.h"

#include <cstdint>

namespace kse::simspark {

void AppendFrame(std::string_view payload, std::string* out) {
  auto n = static_cast<std::uint32_t>(payload.size());
  out->push_back(static_cast<char>((n >> 24) & 0xff));
  out->push_back(static_cast<char>((n >> 16) & 0xff));
  out->push_back(static_cast<char>((n >> 8) & 0xff));
  out->push_back(static_cast<char>(n & 0xff));
  out->append(payload);
}

void FrameDecoder::Append(const char* data, std::size_t size) {
  // Drop what has been consumed before growing, so the buffer stays about one message long.
  if (read_ > 0 && (read_ == buffer_.size() || read_ > 4096)) {
    buffer_.erase(0, read_);
    read_ = 0;
  }
  buffer_.append(data, size);
}

FrameDecoder::Status FrameDecoder::Next(std::string_view* frame) {
  if (buffered() < 4) return Status::kNeedMore;
  auto byte = [&](std::size_t k) {
    return static_cast<std::uint32_t>(static_cast<unsigned char>(buffer_[read_ + k]));
  };
  std::uint32_t n = (byte(0) << 24) | (byte(1) << 16) | (byte(2) << 8) | byte(3);
  if (n > kMaxFrame) return Status::kTooLarge;
  if (buffered() < 4 + static_cast<std::size_t>(n)) return Status::kNeedMore;
  *frame = std::string_view(buffer_).substr(read_ + 4, n);
  read_ += 4 + n;
  return Status::kFrame;
}

}  // namespace kse::simspark
