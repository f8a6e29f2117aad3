#include "hal/dronecan/dronecan_platform.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "hal/angles.h"
#include "hal/dronecan/actuator_array_command.h"
#include "hal/dronecan/esc_raw_command.h"
#include "hal/dronecan/esc_status.h"
#include "hal/dronecan/node_status.h"
#include "hal/dronecan/socketcan_transport.h"

namespace flotilla::hal::dronecan {
namespace {

uint64_t to_us(double s) {
  return s > 0.0 ? static_cast<uint64_t>(s * 1e6) : 0;
}

std::string bad(const char* key, double value, const char* limit) {
  return std::string(key) + " " + std::to_string(value) + " " + limit;
}

}  // namespace

Status validate_dronecan_config(const DroneCanConfig& c) {
  if (c.node_id < 1 || c.node_id > kMaxNodeId)
    return Status::error(bad("dronecan.node_id", c.node_id, "out of range 1..127"));
  if (c.priority > kMaxPriority) return Status::error(bad("dronecan.priority", c.priority, "exceeds 31"));
  if (c.left_esc >= EscRawCommand::kMaxEscs || c.right_esc >= EscRawCommand::kMaxEscs) {
    return Status::error(bad("dronecan.esc_indices", std::max(c.left_esc, c.right_esc), "exceeds 19"));
  }
  if (c.drive == CanDrive::kDifferential && c.left_esc == c.right_esc) {
    return Status::error("dronecan.esc_indices left and right are both " + std::to_string(c.left_esc));
  }
  if (!(c.full_thrust_speed_mps > 0.0))
    return Status::error(bad("dronecan.full_thrust_speed_mps", c.full_thrust_speed_mps, "must be > 0"));
  if (!(c.full_turn_yaw_rate_rps > 0.0))
    return Status::error(bad("dronecan.full_turn_yaw_rate_rps", c.full_turn_yaw_rate_rps, "must be > 0"));
  if (c.rudder_sign != 1.0 && c.rudder_sign != -1.0)
    return Status::error(bad("dronecan.rudder_sign", c.rudder_sign, "must be 1 or -1"));
  if (!(c.fix_timeout_s > 0.0))
    return Status::error(bad("dronecan.fix_timeout_s", c.fix_timeout_s, "must be > 0"));
  if (!(c.battery_full_v > c.battery_empty_v)) {
    return Status::error(
        bad("dronecan.battery_full_v", c.battery_full_v, "must exceed dronecan.battery_empty_v"));
  }
  for (uint8_t id : c.esc_node_ids) {
    if (id < 1 || id > kMaxNodeId)
      return Status::error("dronecan.esc_node_ids " + std::to_string(id) + " out of range 1..127");
  }
  if (c.gnss_node_id > kMaxNodeId) {
    return Status::error("dronecan.gnss_node_id " + std::to_string(c.gnss_node_id) +
                         " out of range 0..127 (0 = learn)");
  }
  if (!(c.node_timeout_s > 0.0))
    return Status::error(bad("dronecan.node_timeout_s", c.node_timeout_s, "must be > 0"));
  return Status{};
}

Result<std::unique_ptr<DroneCanPlatform>> DroneCanPlatform::create(const DroneCanConfig& config,
                                                                   const EnuFrame& frame,
                                                                   std::unique_ptr<FrameTransport> transport,
                                                                   double now_s,
                                                                   std::shared_ptr<DroneCanCarryOver> carry) {
  using R = Result<std::unique_ptr<DroneCanPlatform>>;
  if (Status s = validate_dronecan_config(config); !s.ok()) return R::failure(s.message());
  if (!transport) return R::failure("dronecan transport missing");
  if (!carry) carry = std::make_shared<DroneCanCarryOver>();
  // The node shares the carry-over's NodeContinuity (aliasing pointer: it keeps the whole object alive).
  auto node = Node::create(*transport, config.node_id, to_us(now_s),
                           std::shared_ptr<NodeContinuity>(carry, &carry->node));
  if (!node.ok()) return R::failure(node.error());
  return std::unique_ptr<DroneCanPlatform>(new DroneCanPlatform(
      config, frame, std::move(transport), std::move(node).value(), std::move(carry), now_s));
}

Result<std::unique_ptr<DroneCanPlatform>> DroneCanPlatform::open(const DroneCanConfig& config,
                                                                 const EnuFrame& frame,
                                                                 const std::string& interface_name,
                                                                 double now_s,
                                                                 std::shared_ptr<DroneCanCarryOver> carry) {
  auto transport = SocketCanTransport::open(interface_name);
  if (!transport.ok()) return Result<std::unique_ptr<DroneCanPlatform>>::failure(transport.error());
  return create(config, frame, std::move(transport).value(), now_s, std::move(carry));
}

DroneCanPlatform::DroneCanPlatform(const DroneCanConfig& config, const EnuFrame& frame,
                                   std::unique_ptr<FrameTransport> transport, std::unique_ptr<Node> node,
                                   std::shared_ptr<DroneCanCarryOver> carry, double now_s)
    : config_(config),
      frame_(frame),
      transport_(std::move(transport)),
      node_(std::move(node)),
      carry_(std::move(carry)),
      monitor_(to_us(config.node_timeout_s)),
      drive_(config.guidance),
      now_s_(now_s) {
  // Nodes pinned by config or learned by an earlier platform are watched from now: one that stays silent is
  // offline after node_timeout_s.
  const uint64_t now_us = to_us(now_s);
  for (uint8_t id : config_.esc_node_ids.empty() ? carry_->esc_nodes : config_.esc_node_ids) {
    monitor_.watch(id, now_us);
    esc_problem_[id];
  }
  if (config_.gnss_node_id != 0) {
    monitor_.watch(config_.gnss_node_id, now_us);
  } else if (carry_->gnss_node) {
    monitor_.watch(*carry_->gnss_node, now_us);
  }
  node_->subscribe(GnssFix2::kDataTypeId, GnssFix2::kSignature, [this](const Transfer& t) { on_fix(t); });
  node_->subscribe(EscStatus::kDataTypeId, EscStatus::kSignature,
                   [this](const Transfer& t) { on_esc_status(t); });
  node_->subscribe(NodeStatus::kDataTypeId, NodeStatus::kSignature, [this](const Transfer& t) {
    auto s = decode_node_status(t.payload);
    if (s.ok()) monitor_.heard(t.id.source_node, s.value(), to_us(now_s_));
  });
  command(0.0, 0.0);
}

void DroneCanPlatform::on_esc_status(const Transfer& t) {
  auto s = decode_esc_status(t.payload);
  if (!s.ok()) return;
  const uint8_t source = t.id.source_node;
  if (config_.esc_node_ids.empty() && !esc_problem_.contains(source)) {
    carry_->esc_nodes.push_back(source);
    monitor_.watch(source, to_us(now_s_));
    esc_problem_[source];
  }
  if (std::isfinite(s.value().voltage_v) && s.value().voltage_v > 0.0) battery_v_ = s.value().voltage_v;
}

void DroneCanPlatform::on_fix(const Transfer& t) {
  auto fix = decode_gnss_fix2(t.payload);
  if (fix.ok() && config_.gnss_node_id == 0 && !carry_->gnss_node) {
    carry_->gnss_node = t.id.source_node;  // the first GNSS node heard is the one watched
    monitor_.watch(t.id.source_node, to_us(now_s_));
  }
  if (!fix.ok() || fix.value().status < GnssFix2::k2dFix)
    return;  // malformed or no position: keep the old fix
  const GnssFix2& f = fix.value();
  Position p = frame_.to_local(GeoPoint{f.latitude_deg(), f.longitude_deg(), frame_.origin().alt_m});
  p.z() = 0.0;
  pose_.position = p;
  const double vn = f.ned_velocity_mps[0], ve = f.ned_velocity_mps[1];
  pose_.speed_mps = std::hypot(vn, ve);
  if (pose_.speed_mps >= config_.min_course_speed_mps)
    pose_.heading_rad = std::atan2(vn, ve);  // CCW from east
  fix_s_ = now_s_;
}

bool DroneCanPlatform::lost() const {
  return !transport_->lost_reason().empty();
}

bool DroneCanPlatform::fix_fresh() const {
  return fix_s_ && now_s_ - *fix_s_ <= config_.fix_timeout_s;
}

void DroneCanPlatform::sense(double now_s) {
  now_s_ = now_s;
  if (lost()) return;  // nothing reaches the bus any more (not even NodeStatus): status says failed
  node_->spin(to_us(now_s), /*timeout_ms=*/0);
  check_nodes();
  if (drive_.blind(fix_fresh())) command(0.0, 0.0);
  send_now();
}

void DroneCanPlatform::check_nodes() {
  const uint64_t now_us = to_us(now_s_);
  auto note = [this](bool fault, const std::string& line) {
    if (carry_->log) carry_->log(fault, line);
  };
  for (auto& [id, problem] : esc_problem_) {
    std::string now_problem = monitor_.problem(id, now_us);
    const std::string name = "ESC node " + std::to_string(id);
    if (problem.empty() && !now_problem.empty()) {
      ++health_stats_.esc_node_faults;
      note(true, name + " " + now_problem + ": status reduced movement");
    } else if (!problem.empty() && now_problem.empty()) {
      note(false, name + " usable again");
    }
    problem = std::move(now_problem);
  }
  const uint8_t gnss = config_.gnss_node_id != 0 ? config_.gnss_node_id : carry_->gnss_node.value_or(0);
  if (gnss == 0) return;
  std::string now_problem = monitor_.problem(gnss, now_us);
  const std::string name = "GNSS node " + std::to_string(gnss);
  if (gnss_problem_.empty() && !now_problem.empty()) {
    ++health_stats_.gnss_node_faults;
    note(true, name + " " + now_problem + ": status reduced sensing");
  } else if (!gnss_problem_.empty() && now_problem.empty()) {
    note(false, name + " usable again");
  }
  gnss_problem_ = std::move(now_problem);
}

bool DroneCanPlatform::esc_nodes_ok() const {
  return std::all_of(esc_problem_.begin(), esc_problem_.end(),
                     [](const auto& entry) { return entry.second.empty(); });
}

std::string DroneCanPlatform::node_problems() const {
  std::string out;
  auto add = [&out](const std::string& line) { out += (out.empty() ? "" : "; ") + line; };
  for (const auto& [id, problem] : esc_problem_) {
    if (!problem.empty()) add("ESC node " + std::to_string(id) + " " + problem);
  }
  if (!gnss_problem_.empty()) {
    const uint8_t gnss = config_.gnss_node_id != 0 ? config_.gnss_node_id : carry_->gnss_node.value_or(0);
    add("GNSS node " + std::to_string(gnss) + " " + gnss_problem_);
  }
  return out;
}

MoveStatus DroneCanPlatform::move_to(const Position& target, double tolerance_m) {
  const GuidedDrive::Step step = drive_.move_to(pose_, target, tolerance_m, now_s_, fix_fresh() && !lost());
  command(step.command.surge_mps, step.command.yaw_rate_rps);
  send_now();
  return step.status;
}

void DroneCanPlatform::stop() {
  drive_.stop();
  command(0.0, 0.0);
  send_now();
}

void DroneCanPlatform::command(double surge_mps, double yaw_rate_rps) {
  const double thrust = std::clamp(surge_mps / config_.full_thrust_speed_mps, -1.0, 1.0);
  const double turn = std::clamp(yaw_rate_rps / config_.full_turn_yaw_rate_rps, -1.0, 1.0);
  const double floor = config_.esc_reversible ? -1.0 : 0.0;
  esc_.cmd.assign(std::max(config_.left_esc, config_.right_esc) + 1, 0);
  if (config_.drive == CanDrive::kDifferential) {
    const double t = std::clamp(thrust, -1.0 + std::abs(turn), 1.0 - std::abs(turn));
    esc_.cmd[config_.left_esc] = throttle_to_raw(std::max(floor, t - turn));
    esc_.cmd[config_.right_esc] = throttle_to_raw(std::max(floor, t + turn));
    rudder_.reset();
  } else {
    esc_.cmd.assign(config_.left_esc + 1, 0);
    esc_.cmd[config_.left_esc] = throttle_to_raw(std::max(floor, thrust));
    rudder_ = ActuatorArrayCommand{{{config_.rudder_actuator_id, ActuatorCommand::kUnitless,
                                     static_cast<float>(config_.rudder_sign * turn)}}};
  }
}

void DroneCanPlatform::send_now() {
  if (lost()) return;
  bool ok = node_->publish(esc_, config_.priority).ok();
  if (rudder_) ok = node_->publish(*rudder_, config_.priority).ok() && ok;
  send_failed_ = !ok;
}

double DroneCanPlatform::battery_percent() const {
  if (!battery_v_) return -1.0;
  return std::clamp(
      (*battery_v_ - config_.battery_empty_v) / (config_.battery_full_v - config_.battery_empty_v) * 100.0,
      0.0, 100.0);
}

uint32_t DroneCanPlatform::status() const {
  if (lost()) return kStatusFailed;
  uint32_t s = kStatusOk;
  if (!fix_fresh() || !gnss_problem_.empty()) s |= kStatusReducedSensing;
  if (send_failed_ || !esc_nodes_ok()) s |= kStatusReducedMovement;
  if (drive_.moving()) s |= kStatusMoving;
  return s;
}

}  // namespace flotilla::hal::dronecan
