#include "sim_hal/sim_config.h"

#include <charconv>
#include <cmath>
#include <optional>
#include <system_error>

#include "hal/angles.h"
#include "hal/number_text.h"
#include "sim_hal/model_registry.h"

namespace flotilla::sim {
namespace {

using hal::format_double;

std::string bounds_text(double lo, double hi) {
  return "[" + format_double(lo) + ", " + format_double(hi) + "]";
}

std::string quoted(std::string_view key, std::string_view value) {
  return std::string(key) + ": '" + std::string(value) + "'";
}

// A number key; the stored value is text * scale (e.g. degrees -> radians), bounds are in text units.
template <typename Access>
SimConfigKey number_key(std::string_view key, std::string_view unit, std::string_view description, double lo,
                        double hi, Access access, double scale = 1.0) {
  SimConfigKey k{key, unit, description, bounds_text(lo, hi), nullptr, nullptr};
  k.set = [key, unit, lo, hi, access, scale](SimConfig& c, std::string_view text) -> Status {
    const std::optional<double> v = hal::parse_finite_double(text);
    if (!v) return Status::error(quoted(key, text) + " is not a number");
    if (*v < lo || *v > hi) {
      return Status::error(std::string(key) + ": value " + format_double(*v) + " outside " +
                           bounds_text(lo, hi) + " " + std::string(unit));
    }
    access(c) = *v * scale;
    return Status();
  };
  // Converted back to text units, rounded to 1e-9 so that 60 deg/s does not print as 59.99999999999999.
  k.get = [access, scale](const SimConfig& c) {
    const double v = access(c) / scale;
    return format_double(scale == 1.0 ? v : std::round(v * 1e9) / 1e9);
  };
  return k;
}

// A vector key "x,y" or "x,y,z" (min_n..N components; missing ones become 0); bounds apply per component.
template <int N, typename Access>
SimConfigKey vector_key(std::string_view key, std::string_view unit, std::string_view description, double lo,
                        double hi, int min_n, Access access) {
  SimConfigKey k{key, unit, description, bounds_text(lo, hi) + " each", nullptr, nullptr};
  k.set = [key, unit, lo, hi, min_n, access](SimConfig& c, std::string_view text) -> Status {
    const std::vector<std::string_view> fields = hal::split_fields(text, ',');
    const int n = static_cast<int>(fields.size());
    if (n < min_n || n > N) {
      return Status::error(quoted(key, text) + " needs " + std::to_string(min_n) +
                           (min_n == N ? "" : " to " + std::to_string(N)) + " comma-separated numbers (" +
                           std::string(unit) + ")");
    }
    Eigen::Matrix<double, N, 1> v = Eigen::Matrix<double, N, 1>::Zero();
    for (int i = 0; i < n; ++i) {
      const std::optional<double> x = hal::parse_finite_double(fields[static_cast<size_t>(i)]);
      if (!x)
        return Status::error(quoted(key, text) + ": component " + std::to_string(i + 1) + " is not a number");
      if (*x < lo || *x > hi) {
        return Status::error(std::string(key) + ": component " + std::to_string(i + 1) + " value " +
                             format_double(*x) + " outside " + bounds_text(lo, hi) + " " + std::string(unit));
      }
      v[i] = *x;
    }
    access(c) = v;
    return Status();
  };
  k.get = [access](const SimConfig& c) {
    std::string out;
    const auto& v = access(c);
    for (int i = 0; i < N; ++i) out += (i ? "," : "") + format_double(v[i]);
    return out;
  };
  return k;
}

SimConfigKey model_key() {
  SimConfigKey k{"sim.model", "name", "physics model", model_names(), nullptr, nullptr};
  k.set = [](SimConfig& c, std::string_view text) -> Status {
    if (find_model(text) == nullptr) {
      return Status::error("sim.model: unknown model '" + std::string(text) + "' (known: " + model_names() +
                           ")");
    }
    c.model = std::string(text);
    return Status();
  };
  k.get = [](const SimConfig& c) { return c.model; };
  return k;
}

SimConfigKey seed_key() {
  SimConfigKey k{"sim.seed",    "",      "seed of wind gusts and sensor noise (same seed, same run)",
                 "[0, 2^64-1]", nullptr, nullptr};
  k.set = [](SimConfig& c, std::string_view text) -> Status {
    uint64_t v = 0;
    auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (text.empty() || ec != std::errc() || ptr != text.data() + text.size()) {
      return Status::error(quoted("sim.seed", text) + " is not an unsigned 64-bit integer");
    }
    c.seed = v;
    return Status();
  };
  k.get = [](const SimConfig& c) { return std::to_string(c.seed); };
  return k;
}

constexpr double kDeg = hal::deg_to_rad(1.0);

std::vector<SimConfigKey> build_keys() {
  std::vector<SimConfigKey> k;
  k.push_back(model_key());
  k.push_back(seed_key());
  k.push_back(vector_key<3>(
      "sim.start", "x,y[,z] m", "initial true position in the fleet frame (ENU)", -1e6, 1e6, 2,
      [](auto& c) -> auto& { return c.start_m; }));
  k.push_back(number_key(
      "sim.heading_deg", "deg", "initial heading, degrees counter-clockwise from east", -360, 360,
      [](auto& c) -> auto& { return c.heading_rad; }, kDeg));
  k.push_back(number_key(
      "sim.step_s", "s", "fixed physics step (virtual time)", 0.001, 0.1,
      [](auto& c) -> auto& { return c.step_s; }));
  k.push_back(number_key(
      "sim.control_hz", "Hz", "guidance update rate inside the sim (virtual time)", 1, 100,
      [](auto& c) -> auto& { return c.control_hz; }));
  k.push_back(number_key(
      "sim.command_timeout_s", "s", "stop when move_to is not called for this long; 0 = never", 0, 3600,
      [](auto& c) -> auto& { return c.command_timeout_s; }));
  k.push_back(vector_key<2>(
      "sim.current", "vx,vy m/s", "water current (where it flows to), drifts boats", -5, 5, 2,
      [](auto& c) -> auto& { return c.environment.current_mps; }));
  k.push_back(vector_key<2>(
      "sim.wind", "vx,vy m/s", "mean wind (where it blows to)", -40, 40, 2,
      [](auto& c) -> auto& { return c.environment.wind_mps; }));
  k.push_back(number_key(
      "sim.wind_gust_mps", "m/s", "gust standard deviation per axis (seeded)", 0, 20,
      [](auto& c) -> auto& { return c.environment.gust_sigma_mps; }));
  k.push_back(number_key(
      "sim.wind_gust_tau_s", "s", "gust correlation time", 0.1, 600,
      [](auto& c) -> auto& { return c.environment.gust_tau_s; }));
  k.push_back(number_key(
      "sim.gps_sigma_m", "m", "GPS white noise per axis (1 sigma)", 0, 50,
      [](auto& c) -> auto& { return c.sensors.gps_sigma_m; }));
  k.push_back(number_key(
      "sim.gps_bias_walk", "m/sqrt(s)", "GPS bias random walk per axis", 0, 10,
      [](auto& c) -> auto& { return c.sensors.gps_bias_walk; }));
  k.push_back(number_key(
      "sim.gps_hz", "Hz", "GPS fix rate; the estimate holds between fixes", 0.1, 100,
      [](auto& c) -> auto& { return c.sensors.gps_rate_hz; }));
  k.push_back(number_key(
      "sim.heading_sigma_deg", "deg", "heading noise (1 sigma)", 0, 180,
      [](auto& c) -> auto& { return c.sensors.heading_sigma_rad; }, kDeg));
  k.push_back(number_key(
      "sim.heading_hz", "Hz", "heading update rate", 0.1, 100,
      [](auto& c) -> auto& { return c.sensors.heading_rate_hz; }));
  k.push_back(number_key(
      "sim.speed_sigma_mps", "m/s", "ground-speed noise (1 sigma)", 0, 5,
      [](auto& c) -> auto& { return c.sensors.speed_sigma_mps; }));
  k.push_back(number_key(
      "sim.boat.max_speed_mps", "m/s", "boat surge limit", 0.1, 20,
      [](auto& c) -> auto& { return c.boat.max_speed_mps; }));
  k.push_back(number_key(
      "sim.boat.cruise_speed_mps", "m/s", "boat guidance cruise speed (<= max speed)", 0.1, 20,
      [](auto& c) -> auto& { return c.boat_cruise_speed_mps; }));
  k.push_back(number_key(
      "sim.boat.max_yaw_rate_dps", "deg/s", "boat yaw-rate limit", 1, 720,
      [](auto& c) -> auto& { return c.boat.max_yaw_rate_rps; }, kDeg));
  k.push_back(number_key(
      "sim.boat.min_turn_radius_m", "m", "boat minimum turning radius; 0 = turns in place", 0, 100,
      [](auto& c) -> auto& { return c.boat.min_turn_radius_m; }));
  k.push_back(number_key(
      "sim.boat.speed_tau_s", "s", "boat surge response time constant", 0.01, 60,
      [](auto& c) -> auto& { return c.boat.speed_tau_s; }));
  k.push_back(number_key(
      "sim.boat.yaw_tau_s", "s", "boat yaw-rate response time constant", 0.01, 60,
      [](auto& c) -> auto& { return c.boat.yaw_tau_s; }));
  k.push_back(number_key(
      "sim.boat.leeway", "", "fraction of the wind velocity that drifts the boat", 0, 1,
      [](auto& c) -> auto& { return c.boat.leeway; }));
  k.push_back(number_key(
      "sim.quad.max_speed_mps", "m/s", "quadcopter horizontal speed limit", 0.1, 30,
      [](auto& c) -> auto& { return c.quadcopter.max_speed_mps; }));
  k.push_back(number_key(
      "sim.quad.max_climb_mps", "m/s", "quadcopter vertical speed limit", 0.1, 10,
      [](auto& c) -> auto& { return c.quadcopter.max_climb_mps; }));
  k.push_back(number_key(
      "sim.quad.max_accel_mps2", "m/s^2", "quadcopter acceleration limit", 0.1, 20,
      [](auto& c) -> auto& { return c.quadcopter.max_accel_mps2; }));
  k.push_back(number_key(
      "sim.quad.velocity_tau_s", "s", "quadcopter velocity response time constant", 0.01, 10,
      [](auto& c) -> auto& { return c.quadcopter.velocity_tau_s; }));
  k.push_back(number_key(
      "sim.quad.max_yaw_rate_dps", "deg/s", "quadcopter yaw-rate limit", 1, 720,
      [](auto& c) -> auto& { return c.quadcopter.max_yaw_rate_rps; }, kDeg));
  k.push_back(number_key(
      "sim.quad.drag_per_s", "1/s", "quadcopter wind drag coefficient", 0, 10,
      [](auto& c) -> auto& { return c.quadcopter.drag_per_s; }));
  return k;
}

}  // namespace

const std::vector<SimConfigKey>& sim_config_keys() {
  static const std::vector<SimConfigKey> keys = build_keys();
  return keys;
}

Status set_sim_config(SimConfig& config, std::string_view key, std::string_view value) {
  for (const SimConfigKey& k : sim_config_keys()) {
    if (k.key == key) {
      SimConfig copy = config;
      Status s = k.set(copy, value);
      if (s.ok()) config = std::move(copy);
      return s;
    }
  }
  // Key first, like every other config message, so a caller's prefix reads "vehicle.a.sim.warp: ...".
  return Status::error(std::string(key) + ": unknown key (see flotillad --help-config)");
}

hal::Result<std::string> get_sim_config(const SimConfig& config, std::string_view key) {
  for (const SimConfigKey& k : sim_config_keys()) {
    if (k.key == key) return k.get(config);
  }
  return hal::Result<std::string>::failure(std::string(key) + ": unknown key (see flotillad --help-config)");
}

Status validate_sim_config(const SimConfig& c) {
  if (find_model(c.model) == nullptr) {
    return Status::error("sim.model: unknown model '" + c.model + "' (known: " + model_names() + ")");
  }
  if (c.boat_cruise_speed_mps > c.boat.max_speed_mps) {
    return Status::error("sim.boat.cruise_speed_mps: value " + format_double(c.boat_cruise_speed_mps) +
                         " exceeds sim.boat.max_speed_mps " + format_double(c.boat.max_speed_mps));
  }
  if (!(c.step_s >= 0.001 && c.step_s <= 0.1)) {
    return Status::error("sim.step_s: value " + format_double(c.step_s) + " outside [0.001, 0.1] s");
  }
  if (!(c.control_hz > 0.0) || 1.0 / c.control_hz < c.step_s) {
    return Status::error("sim.control_hz: value " + format_double(c.control_hz) +
                         " gives a period shorter than " + "sim.step_s " + format_double(c.step_s));
  }
  // Every remaining field is checked by its key's bounds when set from text; catch direct struct misuse too.
  for (const SimConfigKey& k : sim_config_keys()) {
    SimConfig probe = c;
    if (Status s = k.set(probe, k.get(c)); !s.ok()) return s;
  }
  return Status();
}

hal::Result<SimConfig> parse_sim_config(const std::vector<std::string>& lines) {
  SimConfig c;
  for (const std::string& line : lines) {
    std::string_view l = line;
    while (!l.empty() && (l.front() == ' ' || l.front() == '\t')) l.remove_prefix(1);
    while (!l.empty() && (l.back() == ' ' || l.back() == '\t' || l.back() == '\r')) l.remove_suffix(1);
    if (l.empty() || l.front() == '#') continue;
    const size_t eq = l.find('=');
    if (eq == std::string_view::npos) {
      return hal::Result<SimConfig>::failure("sim config line '" + std::string(l) + "' has no '='");
    }
    std::string_view key = l.substr(0, eq);
    std::string_view value = l.substr(eq + 1);
    while (!key.empty() && (key.back() == ' ' || key.back() == '\t')) key.remove_suffix(1);
    while (!value.empty() && (value.front() == ' ' || value.front() == '\t')) value.remove_prefix(1);
    if (Status s = set_sim_config(c, key, value); !s.ok())
      return hal::Result<SimConfig>::failure(s.message());
  }
  if (Status s = validate_sim_config(c); !s.ok()) return hal::Result<SimConfig>::failure(s.message());
  return c;
}

}  // namespace flotilla::sim
