#include "hal/platypus/lutra_codec.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

namespace flotilla::hal::platypus {
namespace {

double safe_unit(double v) {
  return std::isnan(v) ? 0.0 : std::clamp(v, -1.0, 1.0);
}

}  // namespace

std::string encode_thrust_rudder(double thrust, double rudder) {
  char buf[kMaxCommandLineBytes];
  std::snprintf(buf, sizeof buf, "{\"m0\":{\"v\":%.3f},\"s0\":{\"p\":%.3f}}\n", safe_unit(thrust),
                safe_unit(rudder));
  return buf;
}

std::string encode_differential(double left, double right) {
  char buf[kMaxCommandLineBytes];
  std::snprintf(buf, sizeof buf, "{\"m0\":{\"v\":%.3f},\"m1\":{\"v\":%.3f}}\n", safe_unit(left),
                safe_unit(right));
  return buf;
}

std::string encode_arm() {
  return "{\"e\":{\"cmd\":\"arm\"}}\n";
}

Result<SensorReport> decode_report(std::string_view line) {
  using R = Result<SensorReport>;
  while (!line.empty() && (line.back() == '\r' || line.back() == '\n')) line.remove_suffix(1);
  const auto j = nlohmann::json::parse(line, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) return R::failure("not JSON: '" + std::string(line.substr(0, 40)) + "'");
  if (!j.is_object() || j.size() != 1) return R::failure("report is not a one-key JSON object");
  const auto first = j.begin();
  const std::string& key = first.key();
  const nlohmann::json& body = first.value();
  SensorReport r;
  if (key.size() < 2 || key[0] != 's') return R::failure("report key '" + key + "' is not sN");
  // N is plain digits: from_chars alone also read "s-2" as channel -2.
  const auto conv = std::from_chars(key.data() + 1, key.data() + key.size(), r.channel);
  if (key[1] < '0' || key[1] > '9' || conv.ec != std::errc() || conv.ptr != key.data() + key.size()) {
    return R::failure("report key '" + key + "' channel is not a number");
  }
  if (!body.is_object()) return R::failure("report " + key + " is not an object");
  const auto type = body.find("type");
  if (type == body.end() || !type->is_string())
    return R::failure("report " + key + " has no string \"type\"");
  const auto data = body.find("data");
  if (data == body.end()) return R::failure("report " + key + " has no \"data\"");
  r.type = type->get<std::string>();
  r.data = data->is_string() ? data->get<std::string>() : data->dump();
  return R(std::move(r));
}

}  // namespace flotilla::hal::platypus
