#include "hal/dronecan/socketcan_transport.h"

#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <memory>

namespace flotilla::hal::dronecan {
namespace {

// Errors that say the interface is down or gone, not that one frame was refused (ENOBUFS/EAGAIN: TX queue
// full, which bus-off or a bus without ACK cause and which clears by itself).
bool interface_lost(int err) {
  return err == ENETDOWN || err == ENODEV || err == ENXIO || err == EIO || err == ENETUNREACH || err == EBADF;
}

}  // namespace

Result<std::unique_ptr<SocketCanTransport>> SocketCanTransport::open(const std::string& interface_name,
                                                                     const std::vector<CanFilter>& filters) {
  using R = Result<std::unique_ptr<SocketCanTransport>>;
  if (interface_name.empty() || interface_name.size() >= IFNAMSIZ) {
    return R::failure("dronecan.iface '" + interface_name + "' must be 1.." + std::to_string(IFNAMSIZ - 1) +
                      " characters");
  }
  UniqueFd fd(::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW));
  if (fd.get() < 0) {
    return R::failure("socket(PF_CAN, SOCK_RAW, CAN_RAW) failed: " + std::string(std::strerror(errno)) +
                      " (kernel without SocketCAN?)");
  }
  const unsigned index = ::if_nametoindex(interface_name.c_str());
  if (index == 0) {
    return R::failure("CAN interface '" + interface_name + "' not found: " + std::strerror(errno));
  }
  // A socket binds to a down interface too, but then every send fails: refuse it, so that it is reopened
  // once up. (Should a kernel refuse SIOCGIFFLAGS on a CAN socket, the first send or read tells instead.)
  ifreq ifr{};
  std::memcpy(ifr.ifr_name, interface_name.c_str(), interface_name.size() + 1);
  if (::ioctl(fd.get(), SIOCGIFFLAGS, &ifr) == 0 && !(ifr.ifr_flags & IFF_UP)) {
    return R::failure("CAN interface '" + interface_name + "' is down (ip link set " + interface_name +
                      " up)");
  }
  std::vector<can_filter> kfilters;
  if (filters.empty()) {
    kfilters.push_back(can_filter{CAN_EFF_FLAG, CAN_EFF_FLAG | CAN_RTR_FLAG});
  } else {
    for (const CanFilter& f : filters) {
      kfilters.push_back(can_filter{(f.id & CAN_EFF_MASK) | CAN_EFF_FLAG,
                                    (f.mask & CAN_EFF_MASK) | CAN_EFF_FLAG | CAN_RTR_FLAG});
    }
  }
  if (::setsockopt(fd.get(), SOL_CAN_RAW, CAN_RAW_FILTER, kfilters.data(),
                   static_cast<socklen_t>(kfilters.size() * sizeof(can_filter))) != 0) {
    return R::failure("setsockopt(CAN_RAW_FILTER) on '" + interface_name +
                      "' failed: " + std::strerror(errno));
  }
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = static_cast<int>(index);
  if (::bind(fd.get(), reinterpret_cast<const sockaddr*>(&addr), sizeof(addr)) != 0) {
    return R::failure("bind to CAN interface '" + interface_name + "' failed: " + std::strerror(errno));
  }
  return R(std::unique_ptr<SocketCanTransport>(new SocketCanTransport(std::move(fd), interface_name)));
}

void SocketCanTransport::lose(int err, const char* what) {
  if (lost_.empty()) lost_ = std::string(what) + " '" + interface_name_ + "' failed: " + std::strerror(err);
}

Status SocketCanTransport::send(const CanFrame& frame) {
  if (!lost_.empty()) {
    ++stats_.send_failures;
    return Status::error(lost_);
  }
  if (frame.length > kCanMaxDataBytes) {
    ++stats_.send_failures;
    return Status::error("frame length " + std::to_string(frame.length) + " exceeds 8");
  }
  can_frame k{};
  k.can_id = (frame.id & CAN_EFF_MASK) | CAN_EFF_FLAG;
  k.can_dlc = frame.length;
  std::memcpy(k.data, frame.data.data(), frame.length);
  const ssize_t n = ::write(fd_.get(), &k, sizeof(k));
  if (n != static_cast<ssize_t>(sizeof(k))) {
    ++stats_.send_failures;
    if (n < 0 && interface_lost(errno)) lose(errno, "write to");
    return Status::error("write to '" + interface_name_ + "' failed: " +
                         (n < 0 ? std::string(std::strerror(errno)) : std::string("short write")));
  }
  ++stats_.frames_sent;
  return Status{};
}

std::optional<CanFrame> SocketCanTransport::receive(int timeout_ms) {
  if (!lost_.empty()) return std::nullopt;
  for (;;) {
    pollfd p{fd_.get(), POLLIN, 0};
    const int ready = ::poll(&p, 1, timeout_ms);
    if (ready < 0 && errno == EINTR) continue;
    if (ready < 0 || (p.revents & POLLNVAL)) {
      ++stats_.receive_errors;
      lose(ready < 0 ? errno : EBADF, "poll on");
      return std::nullopt;
    }
    if (ready == 0) return std::nullopt;
    can_frame k{};
    // POLLERR: the kernel queued an error on the socket (ENETDOWN when the interface went down, ENODEV when
    // it was removed), which this read returns.
    const ssize_t n = ::read(fd_.get(), &k, sizeof(k));
    if (n < 0) {
      if (errno == EINTR || errno == EAGAIN || errno == EWOULDBLOCK) return std::nullopt;
      ++stats_.receive_errors;
      if (interface_lost(errno)) lose(errno, "read from");
      return std::nullopt;
    }
    if (n != static_cast<ssize_t>(sizeof(k)) || !(k.can_id & CAN_EFF_FLAG) ||
        (k.can_id & (CAN_RTR_FLAG | CAN_ERR_FLAG)) || k.can_dlc > kCanMaxDataBytes) {
      ++stats_.frames_discarded;
      timeout_ms = 0;  // look for another queued frame without waiting again
      continue;
    }
    ++stats_.frames_received;
    CanFrame frame;
    frame.id = k.can_id & CAN_EFF_MASK;
    frame.length = k.can_dlc;
    std::memcpy(frame.data.data(), k.data, k.can_dlc);
    return frame;
  }
}

}  // namespace flotilla::hal::dronecan
