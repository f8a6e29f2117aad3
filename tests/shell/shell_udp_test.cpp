#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "daemon/shell_commands.h"
#include "daemon/shell_server.h"
#include "shell_server_test.h"
#include "shell_test_support.h"

namespace flotilla::daemon {
namespace {

using testing::UdpPeer;

class ShellUdpTest : public testing::ShellServerTest {};

// Tests that a request datagram (with a trailing newline, as nc sends it) gets its reply datagram.
TEST_F(ShellUdpTest, AnswersARequestDatagram) {
  start();
  UdpPeer peer(server_->bound_port());
  EXPECT_EQ(peer.ask("get agent.boat1.location\n"), "agent.boat1.location=[1.5,2.0]\n");
  EXPECT_EQ(peer.ask("get nope"), "ERR no such key: nope\n");
  EXPECT_EQ(server_->counters().requests, 2u);
}

// Tests that starting twice fails and that stop() is idempotent.
TEST_F(ShellUdpTest, StartTwiceFailsStopTwiceIsFine) {
  start();
  EXPECT_EQ(server_->start().message(), "shell: already started");
  server_->stop();
  server_->stop();
}

// Tests that a datagram over the size limit is dropped and counted, and the next request still answers.
TEST_F(ShellUdpTest, DropsOversizedDatagrams) {
  start();
  UdpPeer peer(server_->bound_port());
  peer.send("get " + std::string(kMaxShellDatagramBytes, 'k'));
  EXPECT_EQ(peer.ask("get agent.boat1.location"), "agent.boat1.location=[1.5,2.0]\n");
  EXPECT_EQ(server_->counters().dropped_oversized, 1u);
  EXPECT_EQ(server_->counters().requests, 1u);
}

// Tests that a flood of 5000 datagrams is mostly dropped by the rate limit and the shell still answers.
TEST_F(ShellUdpTest, FloodIsDroppedAndTheShellStaysResponsive) {
  ShellConfig cfg;
  cfg.max_requests_per_s = 20;
  start(cfg);
  {
    UdpPeer flood(server_->bound_port());
    for (int k = 0; k < 5000; ++k) flood.send("get agent.boat1.location");
  }
  // The bucket refills at 20/s: a probe repeated a few times gets through (bounded retries, no timing).
  UdpPeer probe(server_->bound_port());
  std::optional<std::string> reply;
  for (int attempt = 0; attempt < 100 && !reply; ++attempt)
    reply = probe.ask("get agent.boat1.location", 200);
  EXPECT_EQ(reply, "agent.boat1.location=[1.5,2.0]\n");
  const auto c = server_->counters();
  EXPECT_GT(c.dropped_rate_limited, 0u) << "requests " << c.requests;
  EXPECT_LT(c.requests, 5000u);
}

// Tests that a client keeps getting every reply while another address floods the shell: the flooder is held
// to its own per-source budget and cannot drain the global one (it used to get 32 of 40 replies) (issue 15,
// defect 12).
TEST_F(ShellUdpTest, AFlooderDoesNotStarveAnotherClient) {
  ShellConfig cfg;
  cfg.max_requests_per_s = 50;
  cfg.max_requests_per_source_per_s = 10;
  start(cfg);
  // The flooder sends from 127.0.0.2 (all of 127/8 is loopback), about 1000 datagrams/s: far over both
  // limits, well under what the shell thread drops per second, so the kernel never has to drop the probe's.
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  ASSERT_GE(fd, 0);
  sockaddr_in from{}, to{};
  from.sin_family = to.sin_family = AF_INET;
  ::inet_pton(AF_INET, "127.0.0.2", &from.sin_addr);
  ::inet_pton(AF_INET, "127.0.0.1", &to.sin_addr);
  to.sin_port = htons(server_->bound_port());
  ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&from), sizeof(from)), 0);
  std::atomic<bool> flooding{true};
  std::thread flooder([&] {
    const std::string request = "get agent.boat1.location";
    while (flooding.load()) {
      (void)::sendto(fd, request.data(), request.size(), 0, reinterpret_cast<sockaddr*>(&to), sizeof(to));
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // the global bucket would be empty by now
  UdpPeer probe(server_->bound_port());
  int answered = 0;
  // 8 requests, within the probe's own per-source burst of 10. Each may be sent 3 times, in case a loaded
  // machine starves the shell thread long enough for the kernel to drop it; with one global bucket a request
  // found a token about 1 time in 20 (a token every 20 ms, taken within 1 ms by the flood).
  for (int k = 0; k < 8; ++k) {
    bool got = false;
    for (int attempt = 0; attempt < 3 && !got; ++attempt)
      got = probe.ask("get agent.boat1.location", 1000).has_value();
    answered += got ? 1 : 0;
  }
  flooding.store(false);
  flooder.join();
  ::close(fd);
  EXPECT_EQ(answered, 8);
  EXPECT_GT(server_->counters().dropped_rate_limited, 0u);
}

}  // namespace
}  // namespace flotilla::daemon
