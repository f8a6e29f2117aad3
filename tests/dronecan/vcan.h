// The virtual CAN interface the SocketCAN tests use: present only in the VM that scripts/vmtest boots
// (ip link add vcan0 type vcan); elsewhere those tests skip.
#pragma once

#include <linux/can.h>
#include <net/if.h>
#include <sys/socket.h>

#include "kb/unique_fd.h"

namespace flotilla::hal::dronecan::testing {

inline constexpr const char* kInterface = "vcan0";

inline bool have_vcan() {
  UniqueFd probe(::socket(PF_CAN, SOCK_RAW, CAN_RAW));
  return probe.get() >= 0 && ::if_nametoindex(kInterface) != 0;
}

}  // namespace flotilla::hal::dronecan::testing

#define REQUIRE_VCAN()                                  \
  if (!::flotilla::hal::dronecan::testing::have_vcan()) \
  GTEST_SKIP() << "no SocketCAN or no vcan0 on this kernel (scripts/vmtest runs these in a VM)"
