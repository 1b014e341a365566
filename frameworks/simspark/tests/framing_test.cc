// Tests of the length framing and the connection over a socketpair that splits and joins frames.
#include "simspark/connection.h"
#include "simspark/framing.h"

#include <gtest/gtest.h>
#include <sys/socket.h>
#include <unistd.h>

#include <string>
#include <thread>

namespace kse::simspark {
namespace {

TEST(Framing, PrefixesTheBigEndianLength) {
  std::string out;
  AppendFrame("(syn)", &out);
  ASSERT_EQ(out.size(), 9u);
  EXPECT_EQ(out.substr(0, 4), std::string("\0\0\0\x05", 4));
  std::string big(0x010203, 'x');
  out.clear();
  AppendFrame(big, &out);
  EXPECT_EQ(out.substr(0, 4), std::string("\0\x01\x02\x03", 4));
}

TEST(Framing, ReassemblesFramesSplitAtEveryByte) {
  std::string stream;
  AppendFrame("(time (now 1.00))", &stream);
  AppendFrame("", &stream);
  AppendFrame("(syn)", &stream);
  FrameDecoder decoder;
  std::vector<std::string> frames;
  for (char c : stream) {
    decoder.Append(&c, 1);
    std::string_view frame;
    while (decoder.Next(&frame) == FrameDecoder::Status::kFrame) frames.emplace_back(frame);
  }
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(frames[0], "(time (now 1.00))");
  EXPECT_EQ(frames[1], "");
  EXPECT_EQ(frames[2], "(syn)");
  EXPECT_EQ(decoder.buffered(), 0u);
}

TEST(Framing, RefusesAnAbsurdLength) {
  FrameDecoder decoder;
  decoder.Append("\x7f\xff\xff\xff(", 5);
  std::string_view frame;
  EXPECT_EQ(decoder.Next(&frame), FrameDecoder::Status::kTooLarge);
}

TEST(Connection, ReceivesCoalescedAndSplitMessagesOverASocketpair) {
  int fds[2];
  ASSERT_EQ(::socketpair(AF_UNIX, SOCK_STREAM, 0, fds), 0);
  Connection agent(fds[0]);
  std::thread server([fd = fds[1]] {
    std::string stream;
    for (int k = 0; k < 50; ++k) AppendFrame("(time (now " + std::to_string(k) + "))", &stream);
    // Three messages in one write, then the rest in 3-byte pieces.
    std::size_t first = 3 * (4 + 12);
    ssize_t n = ::write(fd, stream.data(), first);
    (void)n;
    for (std::size_t i = first; i < stream.size(); i += 3) {
      n = ::write(fd, stream.data() + i, std::min<std::size_t>(3, stream.size() - i));
    }
    ::close(fd);
  });
  std::string payload;
  int received = 0;
  for (;;) {
    auto r = agent.Receive(&payload, 2000);
    if (r != Connection::Result::kOk) {
      EXPECT_EQ(r, Connection::Result::kClosed);
      break;
    }
    EXPECT_EQ(payload, "(time (now " + std::to_string(received) + "))");
    ++received;
  }
  server.join();
  EXPECT_EQ(received, 50);
}

TEST(Connection, SendsWholeFramesAndReportsTheClosedPeer) {
  int fds[2];
  ASSERT_EQ(::socketpair(AF_UNIX, SOCK_STREAM, 0, fds), 0);
  Connection a(fds[0]);
  Connection b(fds[1]);
  std::string big(200000, 'x');
  std::thread reader([&] {
    std::string payload;
    EXPECT_EQ(b.Receive(&payload, 5000), Connection::Result::kOk);
    EXPECT_EQ(payload.size(), big.size());
    EXPECT_EQ(b.Receive(&payload, 5000), Connection::Result::kOk);
    EXPECT_EQ(payload, "(syn)");
    b.Close();
  });
  EXPECT_EQ(a.Send(big), Connection::Result::kOk);
  EXPECT_EQ(a.Send("(syn)"), Connection::Result::kOk);
  reader.join();
  std::string payload;
  EXPECT_EQ(a.Receive(&payload, 2000), Connection::Result::kClosed);
  EXPECT_EQ(a.Send("(syn)"), Connection::Result::kClosed);
}

TEST(Connection, TimesOutWhenNothingArrives) {
  int fds[2];
  ASSERT_EQ(::socketpair(AF_UNIX, SOCK_STREAM, 0, fds), 0);
  Connection a(fds[0]);
  Connection b(fds[1]);
  std::string payload;
  EXPECT_EQ(a.Receive(&payload, 10), Connection::Result::kTimeout);
  EXPECT_EQ(a.Poll(&payload), Connection::Result::kTimeout);
}

}  // namespace
}  // namespace kse::simspark
