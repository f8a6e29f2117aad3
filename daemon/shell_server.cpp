#include "daemon/shell_server.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sodium.h>
#include <sys/eventfd.h>
#include <sys/socket.h>

#include <array>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <system_error>

#include "daemon/shell_commands.h"
#include "kb/key_file.h"
#include "kb/value_text.h"

namespace flotilla::daemon {
namespace {

// Datagrams handled per wake-up before checking for stop again.
constexpr int kMaxDatagramsPerWake = 64;

std::string_view trim_request(std::string_view s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ' || s.back() == '\t')) {
    s.remove_suffix(1);
  }
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  return s;
}

std::string errno_text() {
  return std::strerror(errno);
}

}  // namespace

Status ShellServer::create(kb::KnowledgeBase& kb, const ShellConfig& cfg, ShellHooks hooks,
                           std::unique_ptr<ShellServer>& out) {
  in_addr addr{};
  if (::inet_pton(AF_INET, cfg.bind_host.c_str(), &addr) != 1) {
    return Status::error("shell.bind_host: \"" + cfg.bind_host + "\" is not a numeric IPv4 address");
  }
  if (!(cfg.max_requests_per_s > 0) || !std::isfinite(cfg.max_requests_per_s)) {
    return Status::error("shell.max_requests_per_s: " + std::to_string(cfg.max_requests_per_s) +
                         " must be a finite number > 0");
  }
  if (!(cfg.max_requests_per_source_per_s > 0) || !std::isfinite(cfg.max_requests_per_source_per_s)) {
    return Status::error("shell.max_requests_per_source_per_s: " +
                         std::to_string(cfg.max_requests_per_source_per_s) + " must be a finite number > 0");
  }
  if (::sodium_init() < 0) return Status::error("shell: libsodium failed to initialise");
  RequestKey key{};
  if (!cfg.key_file.empty()) {
    if (Status s = kb::load_key_file(cfg.key_file, key); !s.ok())
      return Status::error("shell." + s.message());
  }

  UniqueFd sock(::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0));
  if (!sock) return Status::error("shell: socket: " + errno_text());
  sockaddr_in sa{};
  sa.sin_family = AF_INET;
  sa.sin_port = htons(cfg.port);
  sa.sin_addr = addr;
  if (::bind(sock.get(), reinterpret_cast<const sockaddr*>(&sa), sizeof(sa)) != 0) {
    return Status::error("shell: bind " + cfg.bind_host + ":" + std::to_string(cfg.port) + ": " +
                         errno_text());
  }
  socklen_t len = sizeof(sa);
  if (::getsockname(sock.get(), reinterpret_cast<sockaddr*>(&sa), &len) != 0) {
    return Status::error("shell: getsockname: " + errno_text());
  }
  UniqueFd wake(::eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK));
  if (!wake) return Status::error("shell: eventfd: " + errno_text());

  std::unique_ptr<ShellServer> server(new ShellServer(kb, cfg, std::move(hooks)));
  server->socket_ = std::move(sock);
  server->wake_ = std::move(wake);
  server->port_ = ntohs(sa.sin_port);
  if (!cfg.key_file.empty()) server->verifier_.emplace(key);
  sodium_memzero(key.data(), key.size());
  out = std::move(server);
  return Status();
}

ShellServer::ShellServer(kb::KnowledgeBase& kb, const ShellConfig& cfg, ShellHooks hooks)
    : kb_(kb),
      cfg_(cfg),
      hooks_(std::move(hooks)),
      allow_set_(cfg.allow_set),
      per_source_(cfg.max_requests_per_source_per_s, std::max(1.0, cfg.max_requests_per_source_per_s),
                  TokenBucket::Clock::now()),
      bucket_(cfg.max_requests_per_s, std::max(1.0, cfg.max_requests_per_s), TokenBucket::Clock::now()) {}

ShellServer::~ShellServer() {
  stop();
}

Status ShellServer::start() {
  if (thread_.joinable()) return Status::error("shell: already started");
  try {
    thread_ = std::thread([this] { run(); });
  } catch (const std::system_error& e) {
    return Status::error(std::string("shell: cannot start thread: ") + e.what());
  }
  return Status();
}

void ShellServer::stop() {
  if (!thread_.joinable()) return;
  const uint64_t one = 1;
  while (::write(wake_.get(), &one, sizeof(one)) < 0 && errno == EINTR) {
  }
  thread_.join();
  uint64_t drained = 0;
  while (::read(wake_.get(), &drained, sizeof(drained)) < 0 && errno == EINTR) {
  }
}

void ShellServer::run() {
  std::array<char, kMaxShellDatagramBytes + 1> buf{};
  pollfd fds[2] = {{socket_.get(), POLLIN, 0}, {wake_.get(), POLLIN, 0}};
  for (;;) {
    if (::poll(fds, 2, -1) < 0) {
      if (errno == EINTR) continue;
      return;  // cannot happen with valid fds; the shell goes quiet rather than spin
    }
    if (fds[1].revents != 0) return;
    if ((fds[0].revents & POLLIN) == 0) continue;
    for (int k = 0; k < kMaxDatagramsPerWake; ++k) {
      sockaddr_in from{};
      socklen_t from_len = sizeof(from);
      // MSG_TRUNC: the return value is the datagram's real size even when it is larger than buf.
      ssize_t n = ::recvfrom(socket_.get(), buf.data(), buf.size(), MSG_DONTWAIT | MSG_TRUNC,
                             reinterpret_cast<sockaddr*>(&from), &from_len);
      if (n < 0) break;  // EAGAIN: drained; anything else: try again on the next wake-up
      const size_t real = static_cast<size_t>(n);
      handle_datagram(std::string_view(buf.data(), std::min(real, buf.size())), real, &from, from_len);
    }
  }
}

void ShellServer::handle_datagram(std::string_view data, size_t real_size, const void* from,
                                  unsigned from_len) {
  if (real_size > kMaxShellDatagramBytes) {
    dropped_oversized_.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  const auto* sa = static_cast<const sockaddr_in*>(from);
  // The source's own bucket first: what it refuses costs the other sources nothing.
  const auto now = TokenBucket::Clock::now();
  if (!per_source_.take(ntohl(sa->sin_addr.s_addr), now) || !bucket_.take(now)) {
    dropped_rate_limited_.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  const bool loopback = sa->sin_family == AF_INET && (ntohl(sa->sin_addr.s_addr) >> 24) == 127;
  const std::string reply = execute(data, loopback, /* authenticated = */ false);
  // Best effort, like any UDP reply: a full send buffer drops it and the client times out.
  (void)::sendto(socket_.get(), reply.data(), reply.size(), MSG_DONTWAIT | MSG_NOSIGNAL,
                 static_cast<const sockaddr*>(from), from_len);
}

std::string ShellServer::execute(std::string_view request, bool from_loopback, bool authenticated) {
  std::lock_guard lock(execute_mutex_);
  requests_.fetch_add(1, std::memory_order_relaxed);
  std::string reply = execute_locked(request, from_loopback, authenticated);
  if (reply.starts_with("ERR ")) errors_.fetch_add(1, std::memory_order_relaxed);
  return reply;
}

std::string ShellServer::execute_locked(std::string_view request, bool from_loopback, bool authenticated) {
  std::string_view text = trim_request(request);
  if (is_signed_request(text)) {
    if (!verifier_) {
      rejected_unauthenticated_.fetch_add(1, std::memory_order_relaxed);
      return shell_error("mac: this shell has no key (shell.key_file is empty); send the request unsigned");
    }
    std::string_view inner;
    if (Status s = verifier_->verify(text, unix_now_ms(), inner); !s.ok()) {
      rejected_unauthenticated_.fetch_add(1, std::memory_order_relaxed);
      return shell_error(s.message());
    }
    text = trim_request(inner);
    authenticated = true;
  }
  const size_t space = text.find_first_of(" \t");
  const std::string_view name = text.substr(0, space);
  const std::string_view args = space == std::string_view::npos ? std::string_view() : text.substr(space + 1);
  if (name.empty()) return shell_error("empty request (try help)");
  const ShellCommand* command = find_shell_command(name);
  if (command == nullptr) {
    return shell_error("unknown command " + kb::quote_text(name) + " (try help)");
  }
  if (command->modifies && !allow_set_.load(std::memory_order_relaxed)) {
    return shell_error(std::string(name) + " disabled (shell.allow_set=false)");
  }
  if (verifier_ && !authenticated && (command->modifies || !from_loopback)) {
    rejected_unauthenticated_.fetch_add(1, std::memory_order_relaxed);
    return shell_error(std::string(name) +
                       (command->modifies ? " needs a MAC" : " from a non-loopback address needs a MAC") +
                       " (shell.key_file is set; flotctl --key FILE signs requests)");
  }
  ShellContext ctx{kb_, hooks_, [this] { return counter_lines(); }};
  std::string reply = command->handle(ctx, args);
  if (reply.size() > kMaxShellDatagramBytes) {
    return shell_error(std::string(name) + ": the reply is " + std::to_string(reply.size()) +
                       " bytes, more than one datagram holds (" + std::to_string(kMaxShellDatagramBytes) +
                       ")");
  }
  return reply;
}

ShellServer::Counters ShellServer::counters() const {
  return Counters{requests_.load(std::memory_order_relaxed), errors_.load(std::memory_order_relaxed),
                  dropped_rate_limited_.load(std::memory_order_relaxed),
                  dropped_oversized_.load(std::memory_order_relaxed),
                  rejected_unauthenticated_.load(std::memory_order_relaxed)};
}

std::string ShellServer::counter_lines() const {
  const Counters c = counters();
  return "shell.requests=" + std::to_string(c.requests) + "\nshell.errors=" + std::to_string(c.errors) +
         "\nshell.dropped_rate_limited=" + std::to_string(c.dropped_rate_limited) +
         "\nshell.dropped_oversized=" + std::to_string(c.dropped_oversized) +
         "\nshell.rejected_unauthenticated=" + std::to_string(c.rejected_unauthenticated) + "\n";
}

}  // namespace flotilla::daemon
