#include "verify/sil/scenario.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "daemon/config.h"
#include "daemon/key_value_text.h"
#include "verify/sil/derived_inputs.h"

namespace flotilla::verify {
namespace {

bool to_double(std::string_view text, double& out) {
  std::string s(text);
  char* end = nullptr;
  errno = 0;
  out = std::strtod(s.c_str(), &end);
  return !s.empty() && errno == 0 && end == s.c_str() + s.size() && std::isfinite(out);
}

Status number(std::string_view key, std::string_view value, double min, double max, double& out) {
  double v = 0;
  if (!to_double(value, v))
    return Status::error(std::string(key) + ": \"" + std::string(value) + "\" is not a number");
  if (v < min || v > max) {
    return Status::error(std::string(key) + ": " + std::string(value) + " must be between " +
                         std::to_string(min) + " and " + std::to_string(max));
  }
  out = v;
  return Status();
}

// A daemon key's value is checked now unless it holds ${...}, which is checked after substitution.
Status check_daemon_key(std::string_view key, std::string_view value) {
  daemon::Config scratch;
  if (value.find("${") != std::string_view::npos) {
    if (daemon::find_config_key(key) == nullptr)
      return Status::error(std::string(key) + ": unknown daemon key");
    return Status();
  }
  return scratch.set(key, value);
}

VehicleSpec& vehicle(Scenario& s, const std::string& id) {
  for (VehicleSpec& v : s.vehicles) {
    if (v.id == id) return v;
  }
  s.vehicles.push_back(VehicleSpec{id, "other", {}, {}});
  return s.vehicles.back();
}

struct Defaults {
  std::map<std::string, std::string> all;                             // defaults.KEY
  std::map<std::string, std::map<std::string, std::string>> by_role;  // role.ROLE.KEY
};

Status set_scenario_key(Scenario& s, Defaults& defaults, std::string_view key, std::string_view value) {
  if (key == "mission.name") {
    s.name = value;
  } else if (key == "mission.duration_s") {
    return number(key, value, 1, 86400, s.duration_s);
  } else if (key == "mission.time_scale") {
    return number(key, value, 0.1, kMaxTimeScale, s.time_scale);
  } else if (key == "mission.transport") {
    if (value != "multicast" && value != "unicast")
      return Status::error("mission.transport: expected multicast or unicast");
    s.multicast = value == "multicast";
  } else if (key == "mission.lockstep") {
    if (value != "true" && value != "false") return Status::error("mission.lockstep: expected true or false");
    s.lockstep = value == "true";
  } else if (key == "mission.domain") {
    if (value.empty()) return Status::error("mission.domain: must not be empty");
    s.domain = value;
  } else if (key == "mission.protector_count") {
    if (value.find("${") == std::string_view::npos) {
      double n = 0;
      if (Status st = number(key, value, 0, 10000, n); !st.ok()) return st;
      if (n != std::floor(n))
        return Status::error(std::string(key) + ": " + std::string(value) + " is not an integer");
    }
    s.protector_count = value;
  } else if (key == "mission.derived_inputs") {
    if (value != "true" && value != "false")
      return Status::error("mission.derived_inputs: expected true or false");
    s.derived_inputs = value == "true";
  } else if (key == "attribute.inputs") {
    s.attribute_inputs.clear();
    std::string item;
    for (size_t i = 0; i <= value.size(); ++i) {
      if (i == value.size() || value[i] == ',') {
        while (!item.empty() && item.back() == ' ') item.pop_back();
        if (item.empty()) return Status::error("attribute.inputs: an empty column name");
        s.attribute_inputs.push_back(item);
        item.clear();
      } else if (value[i] != ' ' || !item.empty()) {
        item += value[i];
      }
    }
  } else if (key == "paper.failure_rate") {
    double p = 0;
    if (Status st = number(key, value, 0, 1, p); !st.ok()) return st;
    s.paper_failure_rate = p;
  } else if (key == "paper.cv_auc") {
    double auc = 0;
    if (Status st = number(key, value, 0, 1, auc); !st.ok()) return st;
    s.paper_cv_auc = auc;
  } else if (key == "paper.reference") {
    s.paper_reference = value;
  } else if (key == "outcome.score_collisions") {
    if (value != "true" && value != "false")
      return Status::error("outcome.score_collisions: expected true or false");
    s.outcome.collisions_fail = value == "true";
  } else if (key == "outcome.camera_range_m") {
    return number(key, value, 0.01, 1e6, s.outcome.camera_range_m);
  } else if (key == "outcome.exposure_s") {
    return number(key, value, 0, 3600, s.outcome.exposure_s);
  } else if (key == "outcome.protect_radius_m") {
    return number(key, value, 0, 1000, s.outcome.protector_radius_m);
  } else if (key == "outcome.collision_distance_m") {
    return number(key, value, 0, 1000, s.outcome.collision_distance_m);
  } else if (key.starts_with("input.")) {
    const std::string name(key.substr(6));
    if (name.empty()) return Status::error("input.: missing input name");
    for (auto& [n, spec] : s.inputs) {
      if (n == name) {
        spec = value;
        return Status();
      }
    }
    s.inputs.emplace_back(name, value);
  } else if (key.starts_with("defaults.")) {
    const std::string_view daemon_key = key.substr(9);
    if (Status st = check_daemon_key(daemon_key, value); !st.ok()) {
      return Status::error("defaults." + st.message());
    }
    defaults.all[std::string(daemon_key)] = value;
  } else if (key.starts_with("role.")) {
    std::string_view rest = key.substr(5);
    const size_t dot = rest.find('.');
    const std::string role(rest.substr(0, dot));
    if (dot == std::string_view::npos ||
        (role != "vip" && role != "photographer" && role != "protector" && role != "other")) {
      return Status::error(std::string(key) +
                           ": expected role.ROLE.KEY with ROLE vip, photographer, protector or other");
    }
    const std::string_view daemon_key = rest.substr(dot + 1);
    if (Status st = check_daemon_key(daemon_key, value); !st.ok()) {
      return Status::error("role." + role + "." + st.message());
    }
    defaults.by_role[role][std::string(daemon_key)] = value;
  } else if (key.starts_with("vehicle.")) {
    std::string_view rest = key.substr(8);
    size_t dot = rest.find('.');
    if (dot == std::string_view::npos || dot == 0) {
      return Status::error(std::string(key) + ": expected vehicle.ID.KEY");
    }
    const std::string id(rest.substr(0, dot));
    const std::string_view sub = rest.substr(dot + 1);
    daemon::Config id_check;
    if (Status st = id_check.set("agent.id", id); !st.ok())
      return Status::error(std::string(key) + ": vehicle id " + st.message());
    VehicleSpec& v = vehicle(s, id);
    if (sub == "role") {
      if (value != "vip" && value != "photographer" && value != "protector" && value != "other") {
        return Status::error(std::string(key) + ": \"" + std::string(value) +
                             "\" must be vip, photographer, protector or other");
      }
      v.role = value;
    } else if (sub == "start_polar") {
      v.start_polar = value;
    } else {
      if (sub == "agent.id")
        return Status::error(std::string(key) + ": the id comes from the key (vehicle.ID.*)");
      if (Status st = check_daemon_key(sub, value); !st.ok())
        return Status::error("vehicle." + id + "." + st.message());
      v.settings[std::string(sub)] = value;
    }
  } else {
    return Status::error(
        std::string(key) +
        ": unknown scenario key (mission.*, outcome.*, input.*, attribute.inputs, paper.*, defaults.*, "
        "role.ROLE.*, vehicle.ID.*)");
  }
  return Status();
}

// A vehicle's own keys win over role.ROLE.* keys, which win over defaults.*.
struct Builder {
  Scenario& s;
  Defaults defaults;
  void finish() {
    for (VehicleSpec& v : s.vehicles) {
      for (const auto& [k, val] : defaults.by_role[v.role]) v.settings.try_emplace(k, val);
      for (const auto& [k, val] : defaults.all) v.settings.try_emplace(k, val);
    }
  }
};

}  // namespace

namespace {

// The scenario file, then each --set override as one whole setting named "--set" (later ones win).
void parse_scenario_sources(const std::string& text, const std::string& where,
                            const std::vector<std::string>& overrides, Scenario& out,
                            std::vector<std::string>& errors) {
  Builder b{out, {}};
  const daemon::KeyValueSink sink = [&](std::string_view k, std::string_view v, std::string_view) {
    return set_scenario_key(out, b.defaults, k, v);
  };
  daemon::parse_key_value_text(text, where, sink, errors);
  for (const std::string& o : overrides) daemon::parse_key_value_setting(o, "--set", sink, errors);
  b.finish();
}

}  // namespace

void parse_scenario(const std::string& text, const std::string& where, Scenario& out,
                    std::vector<std::string>& errors) {
  parse_scenario_sources(text, where, {}, out, errors);
}

void load_scenario(const std::string& path, const std::vector<std::string>& overrides, Scenario& out,
                   std::vector<std::string>& errors) {
  out.path = path;
  std::string text;
  if (Status s = daemon::read_text_file(path, text); !s.ok()) {
    errors.push_back(s.message());
    return;
  }
  const size_t slash = path.find_last_of('/');
  out.name = path.substr(slash == std::string::npos ? 0 : slash + 1);
  if (out.name.ends_with(".conf")) out.name.resize(out.name.size() - 5);
  parse_scenario_sources(text, path, overrides, out, errors);
  if (errors.empty()) {
    if (Status s = check_scenario(out); !s.ok()) errors.push_back(path + ": " + s.message());
  }
}

Status substitute_inputs(const std::string& text, const std::map<std::string, std::string>& values,
                         std::string& out) {
  std::string result;
  size_t pos = 0;
  while (true) {
    size_t open = text.find("${", pos);
    if (open == std::string::npos) break;
    size_t close = text.find('}', open);
    if (close == std::string::npos) return Status::error("\"" + text + "\": unterminated ${");
    const std::string name = text.substr(open + 2, close - open - 2);
    auto it = values.find(name);
    if (it == values.end()) return Status::error("\"" + text + "\": ${" + name + "} is not a declared input");
    result += text.substr(pos, open - pos) + it->second;
    pos = close + 1;
  }
  out = result + text.substr(pos);
  return Status();
}

Status check_scenario(const Scenario& s) {
  if (s.vehicles.empty()) return Status::error("no vehicles (vehicle.ID.* keys)");
  int vips = 0, photographers = 0;
  std::map<std::string, std::string> declared;
  for (const auto& [name, spec] : s.inputs) {
    if (name == kProtectorsName)
      return Status::error("input.protectors: the name is reserved (${protectors})");
    // An input's spec may use the inputs declared before it, e.g. uniform(5, ${photo_distance}).
    std::string ignored;
    if (Status st = substitute_inputs(spec, declared, ignored); !st.ok())
      return Status::error("input." + name + ": " + st.message() + " before it");
    declared[name] = "0";
  }
  {
    std::string ignored;
    if (Status st = substitute_inputs(s.protector_count, declared, ignored); !st.ok())
      return Status::error("mission.protector_count: " + st.message());
  }
  declared[kProtectorsName] = "";
  if (s.derived_inputs) {
    for (const std::string& name : derived_input_names()) {
      if (declared.contains(name))
        return Status::error("input." + name + ": the name is a derived input (mission.derived_inputs)");
    }
  }
  for (const VehicleSpec& v : s.vehicles) {
    vips += v.role == "vip";
    photographers += v.role == "photographer";
    for (const auto& [k, val] : v.settings) {
      std::string ignored;
      if (Status st = substitute_inputs(val, declared, ignored); !st.ok()) {
        return Status::error("vehicle." + v.id + "." + k + ": " + st.message());
      }
    }
    if (!v.start_polar.empty()) {
      const std::string ref = v.start_polar.substr(0, v.start_polar.find(','));
      bool found = false;
      for (const VehicleSpec& o : s.vehicles) found = found || (o.id == ref && o.id != v.id);
      if (!found) return Status::error("vehicle." + v.id + ".start_polar: no other vehicle \"" + ref + "\"");
    }
  }
  if (vips > 1 || photographers > 1) return Status::error("at most one vip and one photographer");
  return Status();
}

void unpace(Scenario& s) {
  if (s.lockstep) s.time_scale = kMaxTimeScale;
}

}  // namespace flotilla::verify
