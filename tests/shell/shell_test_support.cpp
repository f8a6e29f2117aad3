#include "shell_test_support.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/stat.h>

#include <sstream>
#include <stdexcept>
#include <vector>

namespace flotilla::daemon::testing {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

RequestKey test_key() {
  RequestKey key{};
  for (size_t k = 0; k < key.size(); ++k) key[k] = static_cast<uint8_t>(k + 1);
  return key;
}

std::string write_key_file(const std::string& path, const RequestKey& key, unsigned mode) {
  UniqueFd fd(::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600));
  if (!fd || ::write(fd.get(), key.data(), key.size()) != static_cast<ssize_t>(key.size()) ||
      ::fchmod(fd.get(), static_cast<mode_t>(mode)) != 0) {
    throw std::runtime_error("cannot write key file " + path);
  }
  return path;
}

UdpPeer::UdpPeer(uint16_t port) : fd_(::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0)) {
  sockaddr_in sa{};
  sa.sin_family = AF_INET;
  sa.sin_port = htons(port);
  sa.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (!fd_ || ::connect(fd_.get(), reinterpret_cast<const sockaddr*>(&sa), sizeof(sa)) != 0) {
    throw std::runtime_error("cannot connect a UDP socket");
  }
}

void UdpPeer::send(std::string_view data) {
  (void)::send(fd_.get(), data.data(), data.size(), 0);
}

std::optional<std::string> UdpPeer::receive(int timeout_ms) {
  pollfd p{fd_.get(), POLLIN, 0};
  if (::poll(&p, 1, timeout_ms) != 1) return std::nullopt;
  std::vector<char> buf(65536);
  ssize_t n = ::recv(fd_.get(), buf.data(), buf.size(), 0);
  if (n < 0) return std::nullopt;
  return std::string(buf.data(), static_cast<size_t>(n));
}

std::optional<std::string> UdpPeer::ask(std::string_view request, int timeout_ms) {
  send(request);
  return receive(timeout_ms);
}

}  // namespace flotilla::daemon::testing
