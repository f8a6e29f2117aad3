// DroneCanBoardTest: the fixture the DroneCAN board suites share. The boat's transport is an endpoint on an
// in-process bus behind a SwitchableLink; a GPS node (120) and an ESC node (121) sit on the same bus.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>

#include "hal/dronecan/esc_raw_command.h"
#include "hal/dronecan/frame_transport.h"
#include "hal/dronecan/gnss_fix2.h"
#include "hal/dronecan/loopback_bus.h"
#include "hal/dronecan/node.h"
#include "tests/dronecan/switchable_link.h"
#include "tests/support/board_test.h"

namespace flotilla::hal::dronecan::testing {

class DroneCanBoardTest : public flotilla::testing::BoardTest<47.6, -122.3> {
 protected:
  /// A 3D fix at the frame origin moving at (`vn`, `ve`) m/s north and east, as the GPS node publishes it.
  static GnssFix2 fix_at_origin(float vn, float ve) {
    GnssFix2 fix;
    fix.latitude_deg_1e8 = static_cast<int64_t>(kLat * 1e8);
    fix.longitude_deg_1e8 = static_cast<int64_t>(kLon * 1e8);
    fix.ned_velocity_mps = {vn, ve, 0.0f};
    fix.status = GnssFix2::k3dFix;
    return fix;
  }

  /// A new transport for the boat: an endpoint on `bus` behind `link`.
  std::unique_ptr<FrameTransport> boat_endpoint() {
    return std::make_unique<SwitchableEndpoint>(bus.attach(), link);
  }

  /// Attaches the GPS and ESC nodes (after the boat, as on a bus that is already up) and hands every
  /// esc.RawCommand the ESC node decodes to `on_command`.
  void attach_peers(std::function<void(const EscRawCommand&)> on_command) {
    gps = Node::create(bus.attach(), 120, 0).value();
    esc = Node::create(bus.attach(), 121, 0).value();
    esc->subscribe(EscRawCommand::kDataTypeId, EscRawCommand::kSignature,
                   [on_command = std::move(on_command)](const Transfer& t) {
                     auto c = decode_esc_raw_command(t.payload);
                     if (c.ok()) on_command(c.value());
                   });
  }

  LoopbackBus bus;
  SwitchableLink link;
  std::unique_ptr<Node> gps;
  std::unique_ptr<Node> esc;
};

}  // namespace flotilla::hal::dronecan::testing
