// flotillad speaks the systemd notify protocol itself: READY=1 after the first tick, STATUS=, WATCHDOG=1 from
// the loop thread only (a stalled loop stops the pings), STOPPING=1.
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <chrono>
#include <cstring>

#include "process.h"
#include "tests/support/test_files.h"

namespace flotilla::testing {
namespace {

class NotifySocket {
 public:
  explicit NotifySocket(const std::string& path) : path_(path) {
    fd_ = ::socket(AF_UNIX, SOCK_DGRAM, 0);
    sockaddr_un a{};
    a.sun_family = AF_UNIX;
    std::strncpy(a.sun_path, path.c_str(), sizeof(a.sun_path) - 1);
    ::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof(a));
  }
  ~NotifySocket() {
    ::close(fd_);
    ::unlink(path_.c_str());
  }
  /// Every message received within `ms`.
  std::vector<std::string> drain(int ms) {
    std::vector<std::string> out;
    const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(ms);
    while (true) {
      auto left =
          std::chrono::duration_cast<std::chrono::milliseconds>(until - std::chrono::steady_clock::now());
      if (left.count() <= 0) break;
      pollfd p{fd_, POLLIN, 0};
      if (::poll(&p, 1, static_cast<int>(left.count())) != 1) break;
      char buf[512];
      ssize_t n = ::recv(fd_, buf, sizeof(buf), 0);
      if (n > 0) out.emplace_back(buf, static_cast<size_t>(n));
    }
    return out;
  }

 private:
  std::string path_;
  int fd_ = -1;
};

size_t count(const std::vector<std::string>& msgs, const std::string& what) {
  size_t n = 0;
  for (const auto& m : msgs) n += m.rfind(what, 0) == 0 ? 1 : 0;
  return n;
}

// Tests the notify sequence, and that watchdog pings stop when the loop stalls while the process lives on.
TEST(SystemdNotify, ReadyWatchdogStallAndStopping) {
  const std::string dir = make_temp_dir("e2e");
  NotifySocket sock(dir + "/notify.sock");
  const uint16_t shell = free_udp_port();
  Process p({FLOTILLAD_PATH, "--set", "agent.id=boat9", "--set", "transport.mode=none", "--set", "loop.hz=50",
             "--set", "shell.port=" + std::to_string(shell), "--set", "debug.stall_at_tick=50"},
            dir + "/log", {"NOTIFY_SOCKET=" + dir + "/notify.sock", "WATCHDOG_USEC=200000"});
  auto first = sock.drain(800);  // ticks 0..40 at 50 Hz: running
  ASSERT_FALSE(first.empty()) << p.log();
  EXPECT_EQ(first.front(), "READY=1");
  EXPECT_GE(count(first, "WATCHDOG=1"), 3u);
  EXPECT_GE(count(first, "STATUS=tick"), 1u);

  (void)sock.drain(600);            // the loop stalls at tick 50 (1 s)
  auto stalled = sock.drain(1000);  // a full second without the loop
  EXPECT_EQ(count(stalled, "WATCHDOG=1"), 0u);
  EXPECT_TRUE(udp_request(shell, "stats", 1000).has_value()) << "the process is alive, only the loop stalled";

  p.signal(SIGTERM);
  EXPECT_EQ(p.wait(5000), 0) << p.log();
  auto last = sock.drain(200);
  EXPECT_EQ(count(last, "STOPPING=1"), 1u);
}

}  // namespace
}  // namespace flotilla::testing
