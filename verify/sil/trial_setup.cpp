#include "verify/sil/trial_setup.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <sstream>

#include "daemon/config.h"
#include "kb/record.h"

namespace flotilla::verify {
namespace {

std::vector<double> parse_numbers(const std::string& text) {
  std::vector<double> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    char* end = nullptr;
    double v = std::strtod(item.c_str(), &end);
    if (end == item.c_str()) return {};
    out.push_back(v);
  }
  return out;
}

std::string format_point(double x, double y) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.3f,%.3f", x, y);
  return buf;
}

// Draw indices of a vehicle's per-trial streams (purposes): far from the input draws' small indices.
constexpr uint32_t kSimSeedDraw = 0x73696d00;    // "sim"
constexpr uint32_t kFaultSeedDraw = 0x666c7400;  // "flt"

}  // namespace

Status draw_trial_inputs(const Scenario& s, uint64_t seed, uint64_t trial, TrialInputs& out) {
  out = TrialInputs{seed, trial, {}};
  CounterRng rng(seed);
  uint32_t index = 0;
  std::map<std::string, std::string> drawn;  // for specs that use earlier inputs, e.g. uniform(5, ${d})
  for (const auto& [name, text] : s.inputs) {
    std::string concrete;
    if (Status st = substitute_inputs(text, drawn, concrete); !st.ok())
      return Status::error("input." + name + ": " + st.message());
    auto spec = parse_input_spec(name, concrete);
    if (!spec.ok()) return Status::error(spec.error() + (concrete != text ? " (from \"" + text + "\")" : ""));
    out.values.emplace_back(name, draw_input(spec.value(), rng, trial, index++));
    drawn[name] = out.values.back().second.text();
  }
  return Status();
}

Status scenario_input_specs(const Scenario& s, std::vector<InputSpec>& out) {
  std::vector<InputSpec> specs;
  for (const auto& [name, text] : s.inputs) {
    if (text.find("${") != std::string::npos) {
      return Status::error("input." + name + ": \"" + text +
                           "\" depends on other inputs; a fitted proposal needs fixed distributions");
    }
    auto spec = parse_input_spec(name, text);
    if (!spec.ok()) return Status::error(spec.error());
    specs.push_back(spec.value());
  }
  out = std::move(specs);
  return Status();
}

Status draw_weighted_inputs(const Scenario& s, uint64_t seed, uint64_t trial, const Proposal& proposal,
                            TrialInputs& out, double& weight) {
  std::vector<InputSpec> specs;
  if (Status st = scenario_input_specs(s, specs); !st.ok()) return st;
  if (auto checked = check_proposal(specs, proposal); !checked.ok()) return Status::error(checked.error());
  const WeightedDraw d = draw_from_proposal(specs, proposal, CounterRng(seed), trial);
  out = TrialInputs{seed, trial, {}};
  for (size_t i = 0; i < specs.size(); ++i) out.values.emplace_back(specs[i].name, d.values[i]);
  weight = d.weight;
  return Status();
}

Status launched_protectors(const Scenario& s, const TrialInputs& inputs, std::vector<std::string>& out) {
  std::vector<std::string> all;
  for (const VehicleSpec& v : s.vehicles) {
    if (v.role == "protector") all.push_back(v.id);
  }
  if (s.protector_count.empty()) {
    out = std::move(all);
    return Status();
  }
  std::map<std::string, std::string> values;
  for (const auto& [name, v] : inputs.values) values[name] = v.text();
  std::string text;
  if (Status st = substitute_inputs(s.protector_count, values, text); !st.ok())
    return Status::error("mission.protector_count: " + st.message());
  char* end = nullptr;
  const long n = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || n < 0 || static_cast<size_t>(n) > all.size()) {
    return Status::error("mission.protector_count: \"" + text + "\" is not a count in [0, " +
                         std::to_string(all.size()) + "] (the protectors the scenario declares)");
  }
  all.resize(static_cast<size_t>(n));
  out = std::move(all);
  return Status();
}

Status resolve_vehicles(const Scenario& s, const TrialInputs& inputs, std::vector<ResolvedVehicle>& out) {
  std::map<std::string, std::string> values;
  for (const auto& [name, v] : inputs.values) values[name] = v.text();
  std::vector<std::string> protectors;
  if (Status st = launched_protectors(s, inputs, protectors); !st.ok()) return st;
  std::string& list = values[kProtectorsName];
  for (const std::string& id : protectors) list += (list.empty() ? "" : ",") + id;
  std::vector<ResolvedVehicle> resolved;
  for (const VehicleSpec& v : s.vehicles) {
    ResolvedVehicle r{v.id, v.role, {}};
    for (const auto& [key, raw] : v.settings) {
      std::string value;
      if (Status st = substitute_inputs(raw, values, value); !st.ok()) {
        return Status::error("vehicle." + v.id + "." + key + ": " + st.message());
      }
      r.settings[key] = value;
    }
    // Each vehicle gets its own streams per trial (physics noise, gossip faults) unless the scenario pins
    // them: counter-based draws keyed by (campaign seed, trial, vehicle, purpose).
    const CounterRng streams(inputs.seed ^ kb::writer_id_for(v.id));
    r.settings.try_emplace("sim.seed", std::to_string(streams.bits64(inputs.trial, kSimSeedDraw)));
    // transport.fault_seed is a positive int64 key (0 means "derive from agent.id").
    r.settings.try_emplace("transport.fault_seed",
                           std::to_string((streams.bits64(inputs.trial, kFaultSeedDraw) >> 2) + 1));
    resolved.push_back(std::move(r));
  }
  // start_polar after every vehicle's own start is known (references are to other vehicles' sim.start).
  for (size_t i = 0; i < s.vehicles.size(); ++i) {
    const VehicleSpec& v = s.vehicles[i];
    if (v.start_polar.empty()) continue;
    std::string text;
    if (Status st = substitute_inputs(v.start_polar, values, text); !st.ok()) {
      return Status::error("vehicle." + v.id + ".start_polar: " + st.message());
    }
    const std::string ref = text.substr(0, text.find(','));
    const std::vector<double> nums = parse_numbers(text.substr(text.find(',') + 1));
    if (nums.size() != 2)
      return Status::error("vehicle." + v.id + ".start_polar: \"" + text +
                           "\" is not REF,BEARING_DEG,DIST_M");
    std::vector<double> origin = {0, 0};
    for (const ResolvedVehicle& o : resolved) {
      if (o.id == ref && o.settings.contains("sim.start")) origin = parse_numbers(o.settings.at("sim.start"));
    }
    if (origin.size() < 2) return Status::error("vehicle." + ref + ".sim.start: not x,y");
    const double a = nums[0] * std::numbers::pi / 180.0;
    resolved[i].settings["sim.start"] =
        format_point(origin[0] + nums[1] * std::cos(a), origin[1] + nums[1] * std::sin(a));
  }
  // Protectors beyond mission.protector_count are not launched (after start_polar: others may refer to them).
  std::erase_if(resolved, [&](const ResolvedVehicle& r) {
    return r.role == "protector" && std::find(protectors.begin(), protectors.end(), r.id) == protectors.end();
  });
  for (const ResolvedVehicle& r : resolved) {
    daemon::Config check;
    for (const auto& [key, value] : r.settings) {
      if (Status st = check.set(key, value); !st.ok())
        return Status::error("vehicle." + r.id + "." + st.message());
    }
  }
  out = std::move(resolved);
  return Status();
}

}  // namespace flotilla::verify
