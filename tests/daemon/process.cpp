#include "process.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <sstream>
#include <thread>
#include <vector>

#include "tests/support/test_files.h"

namespace flotilla::testing {

Process::Process(const std::vector<std::string>& argv, const std::string& log_path,
                 const std::vector<std::string>& env)
    : log_path_(log_path) {
  pid_ = ::fork();
  if (pid_ == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    int fd = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    for (const std::string& e : env) ::putenv(const_cast<char*>(e.c_str()));
    // Cross builds run the test binaries under qemu-user, which cannot exec a foreign binary by itself (no
    // binfmt_misc here): start our own programs through the same emulator.
    static std::string emulator = FLOTILLA_EMULATOR;
    std::vector<char*> args;
    if (!emulator.empty()) args.push_back(emulator.data());
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    ::execv(args[0], args.data());
    ::_exit(127);
  }
}

Process::~Process() {
  if (pid_ > 0 && !reaped_) {
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
  }
}

void Process::signal(int sig) const {
  ::kill(pid_, sig);
}

std::optional<int> Process::wait(int timeout_ms) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  while (std::chrono::steady_clock::now() < until) {
    int status = 0;
    pid_t r = ::waitpid(pid_, &status, WNOHANG);
    if (r == pid_) {
      reaped_ = true;
      return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return std::nullopt;
}

std::string Process::log() const {
  return file_text(log_path_);
}

namespace {

// Binds a UDP socket to 127.0.0.1:0 and returns it (or -1) with the port the kernel chose.
int probe_udp_port(uint16_t& port) {
  int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof(a);
  if (fd < 0 || ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof(a)) != 0 ||
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) != 0) {
    if (fd >= 0) ::close(fd);
    return -1;
  }
  port = ntohs(a.sin_port);
  return fd;
}

}  // namespace

uint16_t free_udp_port() {
  // ctest runs the tests of this binary in parallel processes, and a port one test has just released for
  // its daemon to bind may be the kernel's next pick for another test: the two daemons then fight over it
  // (a test once waited on a shell that was another test's daemon). Ports handed out in the last two
  // minutes, by any process, are listed in one locked file and never handed out again.
  constexpr int64_t kReuseAfterS = 120;
  const char* const kRegistry = "/tmp/flotilla-test-ports";
  const int lock = ::open(kRegistry, O_RDWR | O_CREAT | O_CLOEXEC, 0666);
  if (lock >= 0) ::flock(lock, LOCK_EX);
  const int64_t now = static_cast<int64_t>(::time(nullptr));
  std::vector<std::pair<uint16_t, int64_t>> recent;
  if (lock >= 0) {
    std::string text;
    char buf[4096];
    for (ssize_t n; (n = ::pread(lock, buf, sizeof(buf), static_cast<off_t>(text.size()))) > 0;)
      text.append(buf, static_cast<size_t>(n));
    std::istringstream lines(text);
    unsigned port = 0;
    int64_t at = 0;
    while (lines >> port >> at) {
      if (now - at < kReuseAfterS) recent.emplace_back(static_cast<uint16_t>(port), at);
    }
  }
  std::vector<int> held;  // probes that landed on a listed port stay bound, so the next probe differs
  uint16_t port = 0;
  for (int attempts = 0; attempts < 1000; ++attempts) {
    const int fd = probe_udp_port(port);
    if (fd < 0) continue;
    const bool listed =
        std::any_of(recent.begin(), recent.end(), [&](const auto& r) { return r.first == port; });
    if (!listed) {
      ::close(fd);
      break;
    }
    held.push_back(fd);
  }
  for (int fd : held) ::close(fd);
  if (lock >= 0) {
    recent.emplace_back(port, now);
    std::string text;
    for (const auto& [p, at] : recent) text += std::to_string(p) + " " + std::to_string(at) + "\n";
    if (::ftruncate(lock, 0) == 0) (void)!::pwrite(lock, text.data(), text.size(), 0);
    ::flock(lock, LOCK_UN);
    ::close(lock);
  }
  return port;
}

std::optional<std::string> udp_request(uint16_t port, const std::string& request, int timeout_ms) {
  int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ::sendto(fd, request.data(), request.size(), 0, reinterpret_cast<sockaddr*>(&a), sizeof(a));
  pollfd p{fd, POLLIN, 0};
  std::optional<std::string> reply;
  if (::poll(&p, 1, timeout_ms) == 1) {
    char buf[65536];
    ssize_t n = ::recv(fd, buf, sizeof(buf), 0);
    if (n >= 0) reply = std::string(buf, static_cast<size_t>(n));
  }
  ::close(fd);
  return reply;
}

}  // namespace flotilla::testing
