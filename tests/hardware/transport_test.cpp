// UDP and serial transports: link URLs, loopback exchange, a pseudo-terminal as serial port.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <array>
#include <string>
#include <vector>

#include "hardware/mavlink/channel.hpp"
#include "hardware/mavlink/messages.hpp"
#include "hardware/mavlink/serial_transport.hpp"
#include "hardware/mavlink/transport.hpp"
#include "hardware/mavlink/udp_transport.hpp"

namespace msh::mavlink {
namespace {

std::string error_of(const std::string& url) {
  try {
    (void)open_transport(url);
  } catch (const TransportError& e) {
    return e.what();
  }
  return "";
}

TEST(Transport, BadLinkUrlsAreClearErrors) {
  EXPECT_NE(error_of("tcp:127.0.0.1:5760").find("unknown scheme 'tcp'"), std::string::npos);
  EXPECT_NE(error_of("udp:127.0.0.1:99999").find("bad port '99999'"), std::string::npos);
  EXPECT_NE(error_of("udp:127.0.0.1").find("expected udp:HOST:PORT"), std::string::npos);
  EXPECT_NE(error_of("udpout:127.0.0.1:0").find("remote port 0"), std::string::npos);
  EXPECT_NE(error_of("udp:mars.example:14540").find("not a numeric IPv4"), std::string::npos);
  EXPECT_NE(error_of("serial:/nonexistent/tty").find("serial /nonexistent/tty: open"),
            std::string::npos);
  EXPECT_NE(error_of("serial:/dev/null:12345").find("unsupported baud rate 12345"),
            std::string::npos);
  EXPECT_NE(error_of("serial:/dev/null").find("not a terminal"), std::string::npos);
  EXPECT_NE(error_of("nonsense").find("expected udp:HOST:PORT"), std::string::npos);
}

TEST(Transport, UdpServerAnswersTheClientItHeard) {
  auto server = std::make_unique<UdpTransport>(UdpConfig{"127.0.0.1", 0, "", 0});
  const std::uint16_t port = server->local_port();
  ASSERT_NE(port, 0);
  EXPECT_FALSE(server->has_peer());
  Channel sim(std::move(server), 1, 1);
  Channel companion(open_transport("udpout:localhost:" + std::to_string(port)), 1, 191);
  EXPECT_FALSE(sim.send(Heartbeat{}));  // nobody to answer yet
  Heartbeat hb;
  hb.type = 18;
  ASSERT_TRUE(companion.send(hb));
  int got = 0;
  for (int i = 0; i < 100 && got == 0; ++i) {
    sim.poll([&](const Frame& f) { got += f.as<Heartbeat>()->type == 18 ? 1 : 0; });
  }
  ASSERT_EQ(got, 1);
  Heartbeat reply;
  reply.type = 2;
  ASSERT_TRUE(sim.send(reply));
  int back = 0;
  for (int i = 0; i < 100 && back == 0; ++i) {
    companion.poll([&](const Frame& f) {
      back += (f.as<Heartbeat>()->type == 2 && f.header.component_id == 1) ? 1 : 0;
    });
  }
  EXPECT_EQ(back, 1);
  EXPECT_EQ(companion.frames_sent(), 1U);
  EXPECT_EQ(sim.send_failures(), 1U);

  // Sequence numbers run on per channel (and wrap at 256).
  std::vector<std::uint8_t> seqs;
  for (int i = 0; i < 3; ++i)
    ASSERT_TRUE(companion.send(hb));
  for (int i = 0; i < 100 && seqs.size() < 3; ++i) {
    sim.poll([&](const Frame& f) { seqs.push_back(f.header.seq); });
  }
  EXPECT_EQ(seqs, (std::vector<std::uint8_t>{1, 2, 3}));
  EXPECT_EQ(sim.stats().frames, 4U);
}

TEST(Transport, SerialOverAPseudoTerminal) {
  const int master = ::posix_openpt(O_RDWR | O_NOCTTY);
  ASSERT_GE(master, 0);
  ASSERT_EQ(::grantpt(master), 0);
  ASSERT_EQ(::unlockpt(master), 0);
  const std::string slave = ::ptsname(master);
  {
    Channel link(open_transport("serial:" + slave + ":921600"), 1, 191);
    EXPECT_EQ(link.transport().describe(), "serial:" + slave + ":921600");
    // Flight controller -> companion.
    Heartbeat hb;
    hb.type = 2;
    hb.custom_mode = 0x00060000;
    const EncodedFrame f = encode(hb, FrameHeader{0, 1, 1});
    ASSERT_EQ(::write(master, f.bytes.data(), f.size), static_cast<ssize_t>(f.size));
    int got = 0;
    for (int i = 0; i < 1000 && got == 0; ++i) {
      link.poll([&](const Frame& fr) { got += fr.as<Heartbeat>()->custom_mode == 0x00060000; });
    }
    EXPECT_EQ(got, 1);
    // Companion -> flight controller: raw mode passes every byte unchanged (no CR/LF mapping).
    StatusText st;
    st.set_text("\r\n\x11\x13");
    ASSERT_TRUE(link.send(st));
    const EncodedFrame expect = encode(st, FrameHeader{0, 1, 191});
    std::array<std::uint8_t, 300> buf{};
    std::size_t n = 0;
    for (int i = 0; i < 1000 && n < expect.size; ++i) {
      const ssize_t r = ::read(master, buf.data() + n, buf.size() - n);
      if (r > 0) n += static_cast<std::size_t>(r);
    }
    ASSERT_EQ(n, expect.size);
    EXPECT_TRUE(std::equal(buf.begin(), buf.begin() + static_cast<long>(n), expect.bytes.begin()));
  }
  ::close(master);
}

}  // namespace
}  // namespace msh::mavlink
