#include "daemon/platform_factory.h"

#include <charconv>

#include "daemon/log.h"
#include "daemon/retrying_platform.h"
#include "hal/dronecan/dronecan_platform.h"
#include "hal/geodesy.h"
#include "hal/navio2/navio2_platform.h"
#include "hal/navio2/spi_device.h"
#include "hal/navio2/ublox_serial.h"
#include "hal/navio2/ublox_spi.h"
#include "hal/null_platform.h"
#include "hal/platypus/platypus_platform.h"
#include "hal/platypus/serial_port.h"
#include "sim_hal/sim_config.h"
#include "sim_hal/sim_platform.h"

namespace flotilla::daemon {
namespace {

using PlatformPtr = std::unique_ptr<hal::Platform>;
using BuildResult = hal::Result<PlatformPtr>;

// Real backends convert GPS fixes with the fleet frame: frame.origin must be given.
Status fleet_frame(const Config& c, const std::string& hal, std::unique_ptr<hal::EnuFrame>& out) {
  const std::string origin = c.text("frame.origin");
  if (origin.empty()) {
    return Status::error("hal=" + hal +
                         ": frame.origin must be set (lat,lon[,alt] near the operating area; see FRAMES.md)");
  }
  auto frame = hal::EnuFrame::parse(origin);
  if (!frame.ok()) return Status::error("hal=" + hal + ": " + frame.error());
  out = std::make_unique<hal::EnuFrame>(frame.value());
  return Status();
}

unsigned as_unsigned(const Config& c, std::string_view key) {
  return static_cast<unsigned>(c.integer(key));
}

Status make_platypus(const Config& c, const hal::EnuFrame& frame, PlatformPtr& out) {
  hal::platypus::PlatypusConfig p;
  p.link.device = c.text("platypus.device");
  p.link.baud = static_cast<int>(c.integer("platypus.baud"));
  p.link.silent_after_s = c.real("platypus.silent_after_s");
  p.link.reopen_interval_s = c.real("platypus.reopen_s");
  p.drive = c.text("platypus.mode") == "differential" ? hal::platypus::LutraDrive::kDifferential
                                                      : hal::platypus::LutraDrive::kThrustRudder;
  p.full_thrust_speed_mps = c.real("platypus.full_thrust_speed_mps");
  p.full_turn_yaw_rate_rps = c.real("platypus.full_turn_yaw_rate_rps");
  p.rudder_sign = c.real("platypus.rudder_sign");
  p.fix_timeout_s = c.real("platypus.fix_timeout_s");
  p.battery_empty_v = c.real("platypus.battery_empty_v");
  p.battery_full_v = c.real("platypus.battery_full_v");
  p.arm_on_connect = c.boolean("platypus.arm_on_connect");
  // The serial link opens at the first sense() and reopens by itself (LutraLink), so a missing device is a
  // failed status, never a startup error.
  auto platform = hal::platypus::PlatypusPlatform::create(p, frame);
  if (!platform.ok()) return Status::error("hal=platypus: " + platform.error());
  out = std::move(platform).value();
  return Status();
}

Status make_navio2(const Config& c, const hal::EnuFrame& frame, PlatformPtr& out) {
  hal::navio2::Navio2Config n;
  n.pwm_root = c.text("navio2.pwm_root");
  n.pwm_period_ns = static_cast<uint64_t>(c.integer("navio2.pwm_period_ns"));
  n.drive = c.text("navio2.mode") == "differential" ? hal::navio2::PwmDrive::kDifferential
                                                    : hal::navio2::PwmDrive::kThrustRudder;
  n.thrust_channel = as_unsigned(c, "navio2.thrust_channel");
  n.rudder_channel = as_unsigned(c, "navio2.rudder_channel");
  n.esc_reversible = c.boolean("navio2.esc_reversible");
  n.esc_min_us = c.real("navio2.esc_min_us");
  n.esc_max_us = c.real("navio2.esc_max_us");
  n.servo_center_us = c.real("navio2.servo_center_us");
  n.servo_range_us = c.real("navio2.servo_range_us");
  n.full_thrust_speed_mps = c.real("navio2.full_thrust_speed_mps");
  n.full_turn_yaw_rate_rps = c.real("navio2.full_turn_yaw_rate_rps");
  n.rudder_sign = c.real("navio2.rudder_sign");
  n.fix_timeout_s = c.real("navio2.fix_timeout_s");
  n.adc_root = c.text("navio2.adc_root");
  n.battery.voltage_channel = as_unsigned(c, "navio2.batt_volt_pin");
  n.battery.current_channel = as_unsigned(c, "navio2.batt_curr_pin");
  n.battery.volt_multiplier = c.real("navio2.batt_volt_mult");
  n.battery.amps_per_volt = c.real("navio2.batt_amp_per_volt");
  n.battery.cells = static_cast<int>(c.integer("navio2.batt_cells"));
  n.baro.i2c_device = c.text("navio2.baro_i2c");
  n.baro.address = c.text("navio2.baro_address") == "0x76" ? 0x76 : 0x77;  // 0x77|0x76 (validated)
  n.baro.qnh_pa = c.real("navio2.baro_qnh_pa");
  if (Status s = hal::navio2::validate_navio2_config(n); !s.ok())
    return Status::error("hal=navio2: " + s.message());
  const bool gps_uart = c.text("navio2.gps") == "uart";  // spi|uart (validated)
  const std::string spi_path = c.text("navio2.spi_gps");
  const auto spi_hz = static_cast<uint32_t>(c.integer("navio2.spi_speed_hz"));
  const std::string uart_path = c.text("navio2.gps_uart");
  const int uart_baud = static_cast<int>(c.integer("navio2.gps_baud"));  // one of SerialPort's (validated)
  // Devices (GPS spidev or UART, PWM sysfs) open on the loop's first sense(), are retried until they do, and
  // the backend is rebuilt the same way if one is lost later. The barometer's I2C adapter is opened (and
  // retried) by the backend itself: a missing one is reduced sensing, not a failed build.
  auto build = [n, frame, gps_uart, spi_path, spi_hz, uart_path, uart_baud](double /*now_s*/) -> BuildResult {
    std::unique_ptr<hal::navio2::UbloxReceiver> gps;
    if (gps_uart) {
      auto port = hal::platypus::SerialPort::open(uart_path, uart_baud);
      if (!port.ok()) return BuildResult::failure(port.error());
      gps = std::make_unique<hal::navio2::UbloxSerial>(std::move(port).value());
    } else {
      auto spi = hal::navio2::SpiDevice::open(spi_path, spi_hz);
      if (!spi.ok()) return BuildResult::failure(spi.error());
      gps = std::make_unique<hal::navio2::UbloxSpi>(
          std::unique_ptr<hal::navio2::SpiTransport>(std::move(spi).value()));
    }
    auto platform = hal::navio2::Navio2Platform::create(n, frame, std::move(gps));
    if (!platform.ok()) return BuildResult::failure(platform.error());
    return PlatformPtr(std::move(platform).value());
  };
  out = make_retrying_platform("navio2", build, c.real("navio2.reopen_s"));
  return Status();
}

Status make_dronecan(const Config& c, const hal::EnuFrame& frame, PlatformPtr& out) {
  hal::dronecan::DroneCanConfig d;
  d.node_id = static_cast<int>(c.integer("dronecan.node_id"));
  d.priority = static_cast<uint8_t>(c.integer("dronecan.priority"));
  d.drive = c.text("dronecan.mode") == "thrust_rudder" ? hal::dronecan::CanDrive::kThrustRudder
                                                       : hal::dronecan::CanDrive::kDifferential;
  const std::vector<std::string> escs = c.list("dronecan.esc_indices");  // 1 or 2 items 0..19 (validated)
  auto parse_unsigned = [](const std::string& item) {
    unsigned index = 0;
    std::from_chars(item.data(), item.data() + item.size(), index);
    return index;
  };
  d.left_esc = escs.empty() ? 0u : parse_unsigned(escs[0]);
  d.right_esc = escs.size() < 2 ? d.left_esc : parse_unsigned(escs[1]);
  d.rudder_actuator_id = static_cast<uint8_t>(c.integer("dronecan.rudder_actuator_id"));
  d.esc_reversible = c.boolean("dronecan.esc_reversible");
  d.full_thrust_speed_mps = c.real("dronecan.full_thrust_speed_mps");
  d.full_turn_yaw_rate_rps = c.real("dronecan.full_turn_yaw_rate_rps");
  d.rudder_sign = c.real("dronecan.rudder_sign");
  d.fix_timeout_s = c.real("dronecan.fix_timeout_s");
  d.battery_empty_v = c.real("dronecan.battery_empty_v");
  d.battery_full_v = c.real("dronecan.battery_full_v");
  for (const std::string& item : c.list("dronecan.esc_node_ids"))  // each 1..127 (validated)
    d.esc_node_ids.push_back(static_cast<uint8_t>(parse_unsigned(item)));
  d.gnss_node_id = static_cast<uint8_t>(c.integer("dronecan.gnss_node_id"));
  d.node_timeout_s = c.real("dronecan.node_timeout_s");
  if (Status s = hal::dronecan::validate_dronecan_config(d); !s.ok())
    return Status::error("hal=dronecan: " + s.message());
  const std::string iface = c.text("dronecan.iface");
  // Kept across rebuilds: the node's uptime and transfer ids continue, learned ESC/GNSS nodes stay watched.
  auto carry = std::make_shared<hal::dronecan::DroneCanCarryOver>();
  carry->log = [](bool fault, const std::string& line) {
    if (fault) {
      log_warn("hal=dronecan: " + line);
    } else {
      log_info("hal=dronecan: " + line);
    }
  };
  // The CAN socket opens on the loop's first sense(); an interface that is missing, down or lost later makes
  // the backend be rebuilt every dronecan.reopen_s.
  auto build = [d, frame, iface, carry](double now_s) -> BuildResult {
    auto platform = hal::dronecan::DroneCanPlatform::open(d, frame, iface, now_s, carry);
    if (!platform.ok()) return BuildResult::failure(platform.error());
    return PlatformPtr(std::move(platform).value());
  };
  out = make_retrying_platform("dronecan", build, c.real("dronecan.reopen_s"));
  return Status();
}

}  // namespace

Status make_platform(const Config& config, std::unique_ptr<hal::Platform>& out) {
  const std::string hal = config.text("hal");
  if (hal == "null") {
    out = std::make_unique<hal::NullPlatform>();
    return Status();
  }
  if (hal == "sim") {
    std::vector<std::string> lines;
    for (const auto& [key, value] : config.values()) {
      if (key.starts_with("sim.") && key != "sim.time_scale") lines.push_back(key + "=" + value);
    }
    auto sim_config = sim::parse_sim_config(lines);
    if (!sim_config.ok()) return Status::error("hal=sim: " + sim_config.error());
    auto platform = sim::SimPlatform::create(sim_config.value());
    if (!platform.ok()) return Status::error("hal=sim: " + platform.error());
    out = std::move(platform).value();
    return Status();
  }
  if (hal == "platypus" || hal == "navio2" || hal == "dronecan") {
    std::unique_ptr<hal::EnuFrame> frame;
    if (Status s = fleet_frame(config, hal, frame); !s.ok()) return s;
    if (hal == "platypus") return make_platypus(config, *frame, out);
    if (hal == "navio2") return make_navio2(config, *frame, out);
    return make_dronecan(config, *frame, out);
  }
  return Status::error("hal: \"" + hal + "\" is not built into this flotillad");
}

}  // namespace flotilla::daemon
