// DroneCanPlatform: hal::Platform for a boat whose GPS and thrusters sit on a DroneCAN bus. Position and
// velocity come from gnss.Fix2, battery voltage from esc.Status; commands go out as esc.RawCommand (and an
// actuator.ArrayCommand for a rudder), streamed at every sense() because DroneCAN ESCs stop on silence. A
// transport that reports its interface down or removed makes the platform lost (lost_reason(),
// kStatusFailed): hal::ReopeningPlatform then rebuilds it on a new socket, continuing the node's uptime and
// transfer ids from a DroneCanCarryOver. The NodeStatus of the ESC and GNSS nodes is watched (NodeMonitor):
// an ESC node offline or in ERROR/CRITICAL is kStatusReducedMovement, the GNSS node kStatusReducedSensing.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hal/dronecan/actuator_array_command.h"
#include "hal/dronecan/esc_raw_command.h"
#include "hal/dronecan/frame_transport.h"
#include "hal/dronecan/gnss_fix2.h"
#include "hal/dronecan/node.h"
#include "hal/dronecan/node_monitor.h"
#include "hal/geodesy.h"
#include "hal/guided_drive.h"
#include "hal/platform.h"
#include "hal/result.h"
#include "hal/surface_guidance.h"

namespace flotilla::hal::dronecan {

/// How the thrusters are arranged.
enum class CanDrive : uint8_t {
  kDifferential,  ///< two ESCs: left_esc and right_esc
  kThrustRudder,  ///< one ESC (left_esc) and a rudder servo (rudder_actuator_id)
};

/// Settings of a DroneCanPlatform (keys dronecan.*; see docs/HARDWARE.md).
struct DroneCanConfig {
  int node_id = 100;                    ///< dronecan.node_id, 1..127
  uint8_t priority = kDefaultPriority;  ///< dronecan.priority, 0..31
  CanDrive drive = CanDrive::kDifferential;
  unsigned left_esc = 0;                ///< RawCommand index of the left (or only) thruster, 0..19
  unsigned right_esc = 1;               ///< RawCommand index of the right thruster, 0..19
  uint8_t rudder_actuator_id = 0;       ///< ArrayCommand actuator id of the rudder
  bool esc_reversible = false;          ///< negative setpoints allowed; otherwise reverse clamps to 0
  double full_thrust_speed_mps = 2.0;   ///< surge at full throttle
  double full_turn_yaw_rate_rps = 1.0;  ///< yaw rate at full rudder / full differential
  double rudder_sign = 1.0;             ///< +1 if a positive rudder command turns the boat left (CCW)
  double fix_timeout_s = 2.0;           ///< older fixes count as lost
  double min_course_speed_mps = 0.3;    ///< below this the velocity direction is not used as heading
  double battery_empty_v = 13.2;        ///< reported as 0 %
  double battery_full_v = 16.8;         ///< reported as 100 %
  /// dronecan.esc_node_ids: ESC nodes to watch, each 1..127; empty = every node whose esc.Status arrives.
  std::vector<uint8_t> esc_node_ids;
  uint8_t gnss_node_id = 0;     ///< dronecan.gnss_node_id, 1..127; 0 = the source of the first Fix2
  double node_timeout_s = 3.0;  ///< dronecan.node_timeout_s: a watched node silent this long is offline
  SurfaceGuidanceParams guidance;
};

/// What outlives one DroneCanPlatform: hal=dronecan rebuilds the platform after a lost interface, and the
/// new one continues from here. One per vehicle (daemon/platform_factory.cpp keeps it in the builder).
struct DroneCanCarryOver {
  NodeContinuity node;               ///< our NodeStatus uptime origin and transfer ids
  std::vector<uint8_t> esc_nodes;    ///< ESC nodes learned from esc.Status sources (no esc_node_ids)
  std::optional<uint8_t> gnss_node;  ///< GNSS node learned from the first Fix2 (gnss_node_id 0)
  /// Receives one line when a watched node becomes unusable (`fault` true, e.g. "ESC node 121 offline (no
  /// NodeStatus for 3.1 s): status reduced movement") or usable again ("ESC node 121 usable again"); may be
  /// empty.
  std::function<void(bool fault, const std::string& line)> log;
};

/// Counters of the watched nodes.
struct NodeHealthStats {
  uint64_t esc_node_faults = 0;   ///< times an ESC node became unusable (offline, ERROR, CRITICAL)
  uint64_t gnss_node_faults = 0;  ///< times the GNSS node became unusable
};

/// Checks the ranges of `config`; the message names the key, the value and the limit.
Status validate_dronecan_config(const DroneCanConfig& config);

/// A DroneCAN boat. Loop-thread only; never blocks (the transport is polled with a zero timeout).
class DroneCanPlatform final : public Platform {
 public:
  /// Takes ownership of `transport` (SocketCanTransport on a vehicle, a LoopbackEndpoint wrapper in tests).
  /// Continues from `carry` (uptime, transfer ids, learned nodes) and updates it; null = a fresh one.
  /// Fails on an invalid config.
  [[nodiscard]] static Result<std::unique_ptr<DroneCanPlatform>> create(
      const DroneCanConfig& config, const EnuFrame& frame, std::unique_ptr<FrameTransport> transport,
      double now_s, std::shared_ptr<DroneCanCarryOver> carry = nullptr);
  /// Opens a SocketCanTransport on `interface_name` (dronecan.iface) and creates the platform on it: what
  /// hal=dronecan builds and rebuilds through ReopeningPlatform. Fails naming the interface (no SocketCAN,
  /// not found, down) or the config error.
  [[nodiscard]] static Result<std::unique_ptr<DroneCanPlatform>> open(
      const DroneCanConfig& config, const EnuFrame& frame, const std::string& interface_name, double now_s,
      std::shared_ptr<DroneCanCarryOver> carry = nullptr);

  std::string_view name() const override { return "dronecan"; }
  /// Receives pending frames (Fix2, esc.Status), refreshes the pose, publishes NodeStatus at 1 Hz and streams
  /// the current command; does nothing once the transport is lost.
  void sense(double now_s) override;
  /// Guidance toward `target`; kError (and neutral) with no fresh fix, a lost transport or a bad
  /// target/tolerance.
  MoveStatus move_to(const Position& target, double tolerance_m) override;
  /// Zero throttle, rudder centred, sent at once and streamed.
  void stop() override;
  Pose pose() const override { return pose_; }
  double battery_percent() const override;
  /// kStatusFailed once the transport is lost; kStatusReducedMovement while frames are refused (TX queue
  /// full) or an ESC node is unusable; kStatusReducedSensing without a fresh fix or while the GNSS node is
  /// unusable (see node_problems()).
  uint32_t status() const override;
  /// The transport's lost_reason(): the CAN interface went down or was removed; empty while it works.
  std::string lost_reason() const override { return transport_->lost_reason(); }

  /// Why watched nodes are unusable, as of the last sense(), e.g. "ESC node 121 offline (no NodeStatus for
  /// 3.2 s); GNSS node 120 health CRITICAL"; empty while all are fine.
  std::string node_problems() const;
  /// How often watched nodes became unusable.
  const NodeHealthStats& node_health_stats() const { return health_stats_; }

  /// The setpoints streamed last (RawCommand cmd array).
  const EscRawCommand& last_esc_command() const { return esc_; }
  /// The node, for counters.
  const Node& node() const { return *node_; }

 private:
  DroneCanPlatform(const DroneCanConfig& config, const EnuFrame& frame,
                   std::unique_ptr<FrameTransport> transport, std::unique_ptr<Node> node,
                   std::shared_ptr<DroneCanCarryOver> carry, double now_s);
  void on_fix(const Transfer& t);
  void on_esc_status(const Transfer& t);
  void check_nodes();
  bool esc_nodes_ok() const;
  bool fix_fresh() const;
  bool lost() const;
  void command(double surge_mps, double yaw_rate_rps);
  void send_now();

  DroneCanConfig config_;
  EnuFrame frame_;
  std::unique_ptr<FrameTransport> transport_;
  std::unique_ptr<Node> node_;
  std::shared_ptr<DroneCanCarryOver> carry_;  // never null
  NodeMonitor monitor_;
  std::map<uint8_t, std::string> esc_problem_;  // watched ESC node -> problem ("" = fine), last sense()
  std::string gnss_problem_;                    // the GNSS node's problem, last sense()
  NodeHealthStats health_stats_;
  GuidedDrive drive_;
  Pose pose_;
  std::optional<double> fix_s_;
  std::optional<double> battery_v_;
  double now_s_ = 0.0;
  bool send_failed_ = false;
  EscRawCommand esc_;
  std::optional<ActuatorArrayCommand> rudder_;
};

}  // namespace flotilla::hal::dronecan
