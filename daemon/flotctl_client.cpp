#include "daemon/flotctl_client.h"

#include <arpa/inet.h>
#include <netdb.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <memory>
#include <vector>

namespace flotilla::daemon {

namespace {

// The IPv4 address of `host`: numeric as is, else looked up with getaddrinfo (/etc/hosts, DNS, mDNS as the
// system's nsswitch.conf says). Static builds (FLOTILLA_NUMERIC_HOSTS_ONLY) cannot look names up.
Status resolve_ipv4(const std::string& host, in_addr& out) {
  if (::inet_pton(AF_INET, host.c_str(), &out) == 1) return Status();
#ifdef FLOTILLA_NUMERIC_HOSTS_ONLY
  return Status::error("host \"" + host + "\": this static build takes numeric IPv4 addresses only");
#else
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* found = nullptr;
  if (int rc = ::getaddrinfo(host.c_str(), nullptr, &hints, &found); rc != 0) {
    const std::string why = rc == EAI_SYSTEM ? std::strerror(errno) : ::gai_strerror(rc);
    return Status::error("host \"" + host + "\" does not resolve to an IPv4 address (" + why + ")");
  }
  std::unique_ptr<addrinfo, decltype(&::freeaddrinfo)> owner(found, &::freeaddrinfo);
  sockaddr_in first{};  // AF_INET was asked for, so ai_addr holds a sockaddr_in
  std::memcpy(&first, found->ai_addr, sizeof(first));
  out = first.sin_addr;
  return Status();
#endif
}

}  // namespace

Status ShellClient::connect(const std::string& host, uint16_t port, ShellClient& out) {
  sockaddr_in sa{};
  sa.sin_family = AF_INET;
  sa.sin_port = htons(port);
  if (Status s = resolve_ipv4(host, sa.sin_addr); !s.ok()) return s;
  const std::string where = host + ":" + std::to_string(port);
  UniqueFd sock(::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0));
  if (!sock) return Status::error(std::string("socket: ") + std::strerror(errno));
  if (::connect(sock.get(), reinterpret_cast<const sockaddr*>(&sa), sizeof(sa)) != 0) {
    return Status::error("connect " + where + ": " + std::strerror(errno));
  }
  out.socket_ = std::move(sock);
  out.where_ = where;
  return Status();
}

Status ShellClient::request(std::string_view request, int timeout_ms, std::string& reply) {
  std::vector<char> buf(65536);
  while (::recv(socket_.get(), buf.data(), buf.size(), MSG_DONTWAIT) >= 0 || errno == ECONNREFUSED) {
    // a late reply to an earlier request, or a stale ICMP error: discard
  }
  if (::send(socket_.get(), request.data(), request.size(), MSG_NOSIGNAL) < 0) {
    return Status::error("send to " + where_ + ": " + std::strerror(errno));
  }
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (left <= 0) break;
    pollfd fd{socket_.get(), POLLIN, 0};
    int r = ::poll(&fd, 1, static_cast<int>(left));
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) break;
    ssize_t n = ::recv(socket_.get(), buf.data(), buf.size(), MSG_DONTWAIT);
    if (n >= 0) {
      reply.assign(buf.data(), static_cast<size_t>(n));
      return Status();
    }
    if (errno == ECONNREFUSED) return Status::error("no shell at " + where_ + " (connection refused)");
    if (errno != EAGAIN && errno != EINTR)
      return Status::error("recv from " + where_ + ": " + std::strerror(errno));
  }
  return Status::error("no answer from " + where_ + " within " + std::to_string(timeout_ms) + " ms");
}

}  // namespace flotilla::daemon
