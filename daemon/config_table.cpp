#include "daemon/config_table.h"

#include <array>
#include <string>

#include "hal/geodesy.h"
#include "sim_hal/sim_config.h"

namespace flotilla::daemon {
namespace {

using T = ConfigType;

// sim.* keys have their own table in sim_hal/sim_config.cpp (with units and bounds); defer to it.
std::string validate_sim_key(std::string_view key, std::string_view value) {
  sim::SimConfig scratch;
  Status s = sim::set_sim_config(scratch, key, value);
  return s.ok() ? std::string() : s.message();
}

// frame.origin: empty, or "lat,lon[,alt]" accepted by hal::EnuFrame::parse (whose errors name frame.origin).
std::string validate_frame_origin(std::string_view, std::string_view value) {
  if (value.empty()) return {};
  auto frame = hal::EnuFrame::parse(value);
  return frame.ok() ? std::string() : frame.error();
}

// dronecan.esc_indices: one or two RawCommand slots 0..19 ("left,right" or "only").
std::string validate_esc_indices(std::string_view key, std::string_view value) {
  const std::string why = std::string(key) + ": \"" + std::string(value) +
                          "\" must be one or two indices 0..19 separated by a comma";
  int count = 0;
  std::string_view rest = value;
  while (true) {
    const size_t comma = rest.find(',');
    std::string_view item = rest.substr(0, comma);
    while (!item.empty() && item.front() == ' ') item.remove_prefix(1);
    while (!item.empty() && item.back() == ' ') item.remove_suffix(1);
    if (item.empty() || item.size() > 2) return why;
    int v = 0;
    for (char c : item) {
      if (c < '0' || c > '9') return why;
      v = v * 10 + (c - '0');
    }
    if (v > 19 || ++count > 2) return why;
    if (comma == std::string_view::npos) break;
    rest = rest.substr(comma + 1);
  }
  return {};
}

// dronecan.esc_node_ids: empty (learn from esc.Status sources) or node ids 1..127 separated by commas.
std::string validate_node_ids(std::string_view key, std::string_view value) {
  const std::string why = std::string(key) + ": \"" + std::string(value) +
                          "\" must be empty or node ids 1..127 separated by commas";
  std::string_view rest = value;
  while (!rest.empty()) {
    const size_t comma = rest.find(',');
    std::string_view item = rest.substr(0, comma);
    while (!item.empty() && item.front() == ' ') item.remove_prefix(1);
    while (!item.empty() && item.back() == ' ') item.remove_suffix(1);
    if (item.empty() || item.size() > 3) return why;
    int v = 0;
    for (char c : item) {
      if (c < '0' || c > '9') return why;
      v = v * 10 + (c - '0');
    }
    if (v < 1 || v > 127) return why;
    if (comma == std::string_view::npos) break;
    rest = rest.substr(comma + 1);
    if (rest.empty()) return why;  // trailing comma
  }
  return {};
}

// Bounds sit next to defaults (Redis habit). Keep docs/CONFIG.md in step: tests/daemon/config_doc_test.cpp
// fails when they differ.
constexpr std::array kKeys = {
    ConfigKey{"agent.id", T::kString, "agent0", 0, 0, "", false, "",
              "this vehicle's id (1..64 letters, digits, '_' or '-'; e.g. boat3): KB keys are agent.{id}.*"},
    ConfigKey{"fleet.domain", T::kString, "flotilla", 0, 0, "", false, "",
              "fleet name carried in every datagram; other fleets' traffic is ignored"},
    ConfigKey{"hal", T::kEnum, "null", 0, 0, "", false, "null|sim|platypus|navio2|dronecan",
              "vehicle backend (platform); see docs/HARDWARE.md for the real ones"},
    ConfigKey{"loop.hz", T::kDouble, "10", 0.1, 1000, "Hz", true, "", "MAPE-K loop rate"},
    ConfigKey{"loop.epoch_mono_ns", T::kInt, "0", 0, 9.2e18, "ns", false, "",
              "CLOCK_MONOTONIC time of tick 0 (the SIL launcher gives all daemons one, so virtual clocks "
              "agree); 0 = now"},
    ConfigKey{
        "loop.epoch_fd", T::kInt, "-1", -1, 1023, "", false, "",
        "start handshake (the SIL launcher): once initialised, send X_FLOTILLA_INITIALIZED=1 to "
        "NOTIFY_SOCKET, then read tick 0's CLOCK_MONOTONIC ns (decimal, one line) from this inherited fd; "
        "it wins over loop.epoch_mono_ns; -1 = off"},
    ConfigKey{"loop.lockstep_fd", T::kInt, "-1", -1, 1023, "", false, "",
              "SIL fleets (the launcher): an inherited fd of a lockstep gate; a tick then starts at its "
              "deadline and once the whole fleet has finished the previous one (late ticks slow the fleet, "
              "none is skipped); -1 = off"},
    ConfigKey{"send.hz", T::kDouble, "5", 0.1, 1000, "Hz", true, "",
              "rate at which changed knowledge is gossiped (at most loop.hz)"},
    ConfigKey{"transport.mode", T::kEnum, "unicast", 0, 0, "", false, "unicast|broadcast|multicast|none",
              "gossip mode; none = no networking"},
    ConfigKey{"transport.bind", T::kString, "0.0.0.0", 0, 0, "", false, "",
              "numeric IPv4 address to listen on"},
    ConfigKey{"transport.port", T::kInt, "40000", 0, 65535, "", false, "", "UDP port to listen on (0 = any)"},
    ConfigKey{"transport.peers", T::kList, "", 0, 0, "", false, "",
              "unicast peers as host:port,host:port (numeric IPv4)"},
    ConfigKey{"transport.broadcast", T::kString, "127.255.255.255:40000", 0, 0, "", false, "",
              "broadcast address:port (broadcast mode)"},
    ConfigKey{"transport.group", T::kString, "239.255.0.1:40000", 0, 0, "", false, "",
              "multicast group:port (multicast mode)"},
    ConfigKey{"transport.interface", T::kString, "127.0.0.1", 0, 0, "", false, "",
              "numeric IPv4 of the interface multicast is sent from (IP_MULTICAST_IF)"},
    ConfigKey{"transport.max_datagram", T::kInt, "1200", 256, 65000, "bytes", false, "",
              "largest datagram sent (1200 avoids IP fragmentation)"},
    ConfigKey{
        "transport.max_clock_ahead", T::kInt, "4294967296", 1, 4e18, "", false, "",
        "refuse a received record whose Lamport clock is more than this past ours (records_clock_ahead)"},
    ConfigKey{"transport.resync_s", T::kDouble, "5", 0.1, 3600, "s", false, "",
              "anti-entropy period: re-send this agent's own globals"},
    ConfigKey{"transport.key_file", T::kString, "", 0, 0, "", false, "",
              "32-byte fleet key (mode 0600 or 0400, ours; flotillad --generate-key FILE makes one): "
              "HMAC-SHA256 on "
              "gossip and modifying shell requests"},
    ConfigKey{"transport.drop_rate", T::kDouble, "0", 0, 1, "", false, "",
              "fault injection: receive drop probability"},
    ConfigKey{"transport.duplicate_rate", T::kDouble, "0", 0, 1, "", false, "",
              "fault injection: receive duplication probability"},
    ConfigKey{"transport.delay_ms", T::kDouble, "0", 0, 10000, "ms", false, "",
              "fault injection: receive delay"},
    ConfigKey{"transport.fault_seed", T::kInt, "0", 0, 9.2e18, "", false, "",
              "fault injection: seed of the drop/duplicate/delay draws (0 = derived from agent.id; SIL "
              "trials derive one per vehicle and trial)"},
    ConfigKey{
        "transport.receive", T::kEnum, "thread", 0, 0, "", false, "thread|loop",
        "thread: a receive thread applies gossip as it arrives; loop: the loop applies what has arrived "
        "at the start of each tick (no wake-up per datagram; for SIL fleets at high sim.time_scale); "
        "lockstep (loop.lockstep_fd) needs loop"},
    ConfigKey{"shell.bind", T::kString, "127.0.0.1", 0, 0, "", false, "",
              "numeric IPv4 the UDP shell listens on"},
    ConfigKey{"shell.port", T::kInt, "41000", 0, 65535, "", false, "", "UDP shell port (0 = any)"},
    ConfigKey{"shell.enabled", T::kBool, "true", 0, 0, "", false, "", "run the UDP shell"},
    ConfigKey{"shell.allow_set", T::kBool, "false", 0, 0, "", true, "",
              "allow `set` and `algorithm` requests through the shell"},
    ConfigKey{"algorithm", T::kString, "null", 0, 0, "", true, "",
              "algorithm to run at start (see --help-algorithms)"},
    ConfigKey{"algorithm.args.*", T::kString, "", 0, 0, "", true, "", "arguments of the start algorithm"},
    ConfigKey{"state.dir", T::kString, "", 0, 0, "", false, "",
              "folder for the KB snapshot and the boot epoch; empty = no persistence"},
    ConfigKey{"record.dir", T::kString, "", 0, 0, "", false, "",
              "SIL recording: poses.csv (true and estimated pose per tick) and deltas.csv here; empty = off"},
    ConfigKey{"sil.truth_fd", T::kInt, "-1", -1, 1023, "", false, "",
              "SIL fleets (the launcher): an inherited pipe to which each gossip send writes this vehicle's "
              "true pose for the verification monitor (truth never enters the knowledge base); -1 = off"},
    ConfigKey{"snapshot.interval_s", T::kDouble, "0", 0, 86400, "s", true, "",
              "also save a snapshot this often (0 = only at stop)"},
    ConfigKey{"log.level", T::kEnum, "info", 0, 0, "", true, "error|warn|info|debug", "log verbosity"},
    ConfigKey{"sim.time_scale", T::kDouble, "1", 0.01, 1000, "", false, "",
              "simulated seconds per wall second (loop, physics, transport timers)"},
    ConfigKey{"debug.stall_at_tick", T::kInt, "0", 0, 1e12, "", false, "",
              "test only: the loop stops ticking at this tick (watchdog tests); 0 = never"},
    // --- real hardware (hal=platypus|navio2|dronecan); see docs/HARDWARE.md ---
    ConfigKey{"frame.origin", T::kString, "", 0, 0, "", false, "",
              "fleet frame anchor lat,lon[,alt] (deg, deg, m) for GPS -> local metres; required by real hals",
              &validate_frame_origin},
    ConfigKey{"failsafe.comm_timeout_s", T::kDouble, "0", 0, 86400, "s", false, "",
              "no valid gossip from any peer for this long: stop the platform and pause the algorithm until "
              "peers are heard again (0 = off; set above the peers' transport.resync_s)"},
    ConfigKey{
        "platypus.device", T::kString, "/dev/ttyACM0", 0, 0, "", false, "",
        "serial device of the Lutra e-board (missing = status failed, reopened every platypus.reopen_s)"},
    ConfigKey{"platypus.baud", T::kEnum, "115200", 0, 0, "", false, "9600|19200|38400|57600|115200|230400",
              "e-board baud rate (8N1 raw)"},
    ConfigKey{"platypus.mode", T::kEnum, "thrust_rudder", 0, 0, "", false, "thrust_rudder|differential",
              "thrust_rudder (m0 + rudder s0) or differential (m0 left, m1 right)"},
    ConfigKey{"platypus.full_thrust_speed_mps", T::kDouble, "2", 0.01, 20, "m/s", false, "",
              "surge speed that maps to thrust 1.0"},
    ConfigKey{"platypus.full_turn_yaw_rate_rps", T::kDouble, "1", 0.01, 10, "rad/s", false, "",
              "yaw rate that maps to full rudder / full differential"},
    ConfigKey{"platypus.rudder_sign", T::kEnum, "1", 0, 0, "", false, "1|-1",
              "1 if a positive rudder s0.p turns the boat left (CCW), else -1: check on the bench"},
    ConfigKey{"platypus.fix_timeout_s", T::kDouble, "2", 0.1, 60, "s", false, "",
              "stale-position failsafe: a fix older than this is lost (neutral command, move_to fails)"},
    ConfigKey{"platypus.silent_after_s", T::kDouble, "3", 0.1, 60, "s", false, "",
              "no decodable report for this long = board silent (status failed, neutral)"},
    ConfigKey{"platypus.reopen_s", T::kDouble, "1", 0.05, 60, "s", false, "",
              "wait between attempts to (re)open platypus.device"},
    ConfigKey{"platypus.battery_empty_v", T::kDouble, "13.2", 0, 100, "V", false, "",
              "pack voltage reported as 0 % battery"},
    ConfigKey{"platypus.battery_full_v", T::kDouble, "16.8", 0, 100, "V", false, "",
              "pack voltage reported as 100 % battery"},
    ConfigKey{"platypus.arm_on_connect", T::kBool, "false", 0, 0, "", false, "",
              "send the ESC arm command each time the port opens (motors spin briefly)"},
    ConfigKey{"navio2.gps", T::kEnum, "spi", 0, 0, "", false, "spi|uart",
              "port of the u-blox GPS: spi (the Navio2's own, navio2.spi_gps) or uart (navio2.gps_uart)"},
    ConfigKey{"navio2.spi_gps", T::kString, "/dev/spidev0.0", 0, 0, "", false, "",
              "spidev node of the u-blox GPS (navio2.gps=spi)"},
    ConfigKey{"navio2.spi_speed_hz", T::kInt, "5000000", 1, 50000000, "Hz", false, "",
              "SPI clock for the GPS"},
    ConfigKey{"navio2.gps_uart", T::kString, "/dev/ttyAMA0", 0, 0, "", false, "",
              "serial device of the u-blox GPS (navio2.gps=uart; missing = status failed, reopened every "
              "navio2.reopen_s)"},
    ConfigKey{"navio2.gps_baud", T::kEnum, "115200", 0, 0, "", false, "9600|19200|38400|57600|115200|230400",
              "baud rate of navio2.gps_uart (8N1 raw); the receiver must already use it (UBX output on)"},
    ConfigKey{"navio2.pwm_root", T::kString, "/sys/class/pwm/pwmchip0", 0, 0, "", false, "",
              "PWM chip directory of the RCIO outputs"},
    ConfigKey{"navio2.pwm_period_ns", T::kInt, "20000000", 1000000, 100000000, "ns", false, "",
              "PWM period (20 ms = 50 Hz servo/ESC frame)"},
    ConfigKey{"navio2.adc_root", T::kString, "/sys/kernel/rcio/adc", 0, 0, "", false, "",
              "RCIO ADC directory (ch0..ch5 in mV)"},
    ConfigKey{"navio2.batt_volt_pin", T::kInt, "2", 0, 5, "", false, "",
              "ADC channel of the power-module voltage"},
    ConfigKey{"navio2.batt_curr_pin", T::kInt, "3", 0, 5, "", false, "",
              "ADC channel of the power-module current"},
    ConfigKey{"navio2.batt_volt_mult", T::kDouble, "11.3", 0.01, 1000, "", false, "",
              "pack volts per ADC volt (check your power module)"},
    ConfigKey{"navio2.batt_amp_per_volt", T::kDouble, "17", 0, 1000, "A/V", false, "",
              "pack amperes per ADC volt (check your power module)"},
    ConfigKey{"navio2.batt_cells", T::kInt, "3", 1, 14, "", false, "",
              "series cells, for the charge estimate (3.3..4.2 V per cell = 0..100 %)"},
    ConfigKey{"navio2.mode", T::kEnum, "thrust_rudder", 0, 0, "", false, "thrust_rudder|differential",
              "thrust_rudder (ESC + rudder servo) or differential (left + right ESC)"},
    ConfigKey{"navio2.thrust_channel", T::kInt, "0", 0, 13, "", false, "",
              "PWM channel of the ESC (left ESC in differential mode)"},
    ConfigKey{"navio2.rudder_channel", T::kInt, "1", 0, 13, "", false, "",
              "PWM channel of the rudder servo (right ESC in differential mode)"},
    ConfigKey{"navio2.esc_reversible", T::kBool, "false", 0, 0, "", false, "",
              "true: 1500 us neutral, both ways; false: esc_min_us off .. esc_max_us full"},
    ConfigKey{"navio2.esc_min_us", T::kDouble, "1000", 0, 100000, "us", false, "", "ESC pulse at minimum"},
    ConfigKey{"navio2.esc_max_us", T::kDouble, "2000", 0, 100000, "us", false, "", "ESC pulse at maximum"},
    ConfigKey{"navio2.servo_center_us", T::kDouble, "1500", 0, 100000, "us", false, "",
              "rudder servo pulse when centred"},
    ConfigKey{"navio2.servo_range_us", T::kDouble, "400", 0, 100000, "us", false, "",
              "rudder deflection at full command (centre +- range)"},
    ConfigKey{"navio2.full_thrust_speed_mps", T::kDouble, "2", 0.01, 20, "m/s", false, "",
              "surge speed that maps to full throttle"},
    ConfigKey{"navio2.full_turn_yaw_rate_rps", T::kDouble, "1", 0.01, 10, "rad/s", false, "",
              "yaw rate that maps to full rudder / full differential"},
    ConfigKey{"navio2.rudder_sign", T::kEnum, "1", 0, 0, "", false, "1|-1",
              "1 if a longer rudder pulse turns the boat left (CCW), else -1"},
    ConfigKey{"navio2.fix_timeout_s", T::kDouble, "2", 0.1, 60, "s", false, "",
              "stale-position failsafe: a NAV-PVT older than this is lost (neutral pulses, move_to fails)"},
    ConfigKey{
        "navio2.reopen_s", T::kDouble, "2", 0.05, 600, "s", false, "",
        "wait between attempts to open the GPS port and the PWM outputs, missing at start or lost later"},
    ConfigKey{
        "navio2.baro_i2c", T::kString, "/dev/i2c-1", 0, 0, "", false, "",
        "I2C adapter of the MS5611 barometer; empty = none (missing or failing = status reduced sensing, "
        "retried every 2 s)"},
    ConfigKey{"navio2.baro_address", T::kEnum, "0x77", 0, 0, "", false, "0x77|0x76",
              "I2C address of the MS5611 (0x77 with CSB low, as on the Navio2)"},
    ConfigKey{"navio2.baro_qnh_pa", T::kDouble, "101325", 80000, 110000, "Pa", false, "",
              "pressure at which agent.{id}.baro.altitude_m is 0 (101325 = ISA standard; the local QNH gives "
              "height above sea level)"},
    ConfigKey{"dronecan.iface", T::kString, "can0", 0, 0, "", false, "",
              "SocketCAN interface (missing = status failed, reopened every dronecan.reopen_s)"},
    ConfigKey{"dronecan.node_id", T::kInt, "100", 1, 127, "", false, "", "this node's id, unique on the bus"},
    ConfigKey{"dronecan.priority", T::kInt, "16", 0, 31, "", false, "",
              "priority of our broadcasts, 0 (highest)..31"},
    ConfigKey{"dronecan.mode", T::kEnum, "differential", 0, 0, "", false, "differential|thrust_rudder",
              "differential (two ESCs) or thrust_rudder (one ESC + ArrayCommand rudder)"},
    ConfigKey{"dronecan.esc_indices", T::kList, "0,1", 0, 0, "", false, "",
              "RawCommand slots 0..19 of the left,right (or the only) thrusters", &validate_esc_indices},
    ConfigKey{"dronecan.rudder_actuator_id", T::kInt, "0", 0, 255, "", false, "",
              "ArrayCommand actuator id of the rudder (thrust_rudder mode)"},
    ConfigKey{"dronecan.esc_reversible", T::kBool, "false", 0, 0, "", false, "",
              "allow negative RawCommand setpoints (reverse)"},
    ConfigKey{"dronecan.full_thrust_speed_mps", T::kDouble, "2", 0.01, 20, "m/s", false, "",
              "surge speed that maps to full throttle"},
    ConfigKey{"dronecan.full_turn_yaw_rate_rps", T::kDouble, "1", 0.01, 10, "rad/s", false, "",
              "yaw rate that maps to full rudder / full differential"},
    ConfigKey{"dronecan.rudder_sign", T::kEnum, "1", 0, 0, "", false, "1|-1",
              "1 if a positive rudder command turns the boat left (CCW), else -1"},
    ConfigKey{"dronecan.fix_timeout_s", T::kDouble, "2", 0.1, 60, "s", false, "",
              "stale-position failsafe: a Fix2 older than this is lost (zero setpoints, move_to fails)"},
    ConfigKey{"dronecan.battery_empty_v", T::kDouble, "13.2", 0, 100, "V", false, "",
              "esc.Status voltage reported as 0 % battery"},
    ConfigKey{"dronecan.battery_full_v", T::kDouble, "16.8", 0, 100, "V", false, "",
              "esc.Status voltage reported as 100 % battery"},
    ConfigKey{"dronecan.esc_node_ids", T::kList, "", 0, 0, "", false, "",
              "ESC node ids whose NodeStatus is watched; empty = every node that sends esc.Status",
              &validate_node_ids},
    ConfigKey{"dronecan.gnss_node_id", T::kInt, "0", 0, 127, "", false, "",
              "GNSS node id whose NodeStatus is watched; 0 = the node that sends the first Fix2"},
    ConfigKey{"dronecan.node_timeout_s", T::kDouble, "3", 0.5, 60, "s", false, "",
              "a watched node without NodeStatus this long is offline (the DroneCAN spec says 3 s)"},
    ConfigKey{"dronecan.reopen_s", T::kDouble, "2", 0.05, 600, "s", false, "",
              "wait between attempts to open dronecan.iface, missing at start or lost later (down, removed)"},
    ConfigKey{"sim.*", T::kString, "", 0, 0, "", false, "",
              "software-in-the-loop vehicle parameters (hal=sim): see flotillad --help-config",
              &validate_sim_key},
};

}  // namespace

std::span<const ConfigKey> config_keys() {
  return kKeys;
}

const ConfigKey* find_config_key(std::string_view name) {
  for (const ConfigKey& k : kKeys) {
    if (k.name == name) return &k;
    if (k.name.ends_with(".*") && name.size() > k.name.size() - 1 &&
        name.starts_with(k.name.substr(0, k.name.size() - 1))) {
      return &k;
    }
  }
  return nullptr;
}

}  // namespace flotilla::daemon
