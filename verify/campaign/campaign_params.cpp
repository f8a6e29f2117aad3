#include "verify/campaign/campaign_params.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string_view>

#include <nlohmann/json.hpp>

#include "hal/number_text.h"
#include "verify/campaign/atomic_write.h"

namespace flotilla::verify {
namespace {

constexpr int kCampaignFormat = 1;  // campaign.json's "format"

uint64_t fnv1a(const std::string& text, uint64_t h = 1469598103934665603ull) {
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

std::string joined(const std::vector<std::string>& v) {
  std::string o;
  for (size_t i = 0; i < v.size(); ++i) o += (i ? "," : "") + v[i];
  return "[" + o + "]";
}

}  // namespace

Status parse_shard(const std::string& text, Shard& out) {
  const size_t slash = text.find('/');
  if (slash == std::string::npos) return Status::error("--shard: \"" + text + "\" is not I/N");
  const auto i = hal::parse_unsigned(std::string_view(text).substr(0, slash));
  const auto n = hal::parse_unsigned(std::string_view(text).substr(slash + 1));
  if (!i || !n) return Status::error("--shard: \"" + text + "\" is not I/N with non-negative integers");
  if (*n == 0 || *i >= *n) return Status::error("--shard: \"" + text + "\" needs 0 <= I < N");
  out = Shard{*i, *n};
  return Status();
}

Status describe_scenario(const std::string& path, const std::vector<std::string>& sets, CampaignParams& out) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return Status::error(path + ": cannot read the scenario");
  std::stringstream ss;
  ss << f.rdbuf();
  uint64_t h = fnv1a(ss.str());
  for (const std::string& s : sets) h = fnv1a("\n--set " + s, h);
  char hex[24];
  std::snprintf(hex, sizeof(hex), "%016llx", static_cast<unsigned long long>(h));
  std::error_code ec;
  const auto abs = std::filesystem::weakly_canonical(path, ec);
  out.scenario_path = ec ? path : abs.string();
  out.scenario_hash = hex;
  out.sets = sets;
  return Status();
}

std::string campaign_params_json(const CampaignParams& p) {
  nlohmann::ordered_json j;
  j["format"] = kCampaignFormat;
  j["scenario"] = p.scenario_path;
  j["scenario_hash"] = p.scenario_hash;
  j["sets"] = p.sets;
  j["seed"] = p.seed;
  j["rule"] = p.rule;
  j["shard"] = p.shard;
  j["inputs"] = p.inputs;
  if (!p.proposal.empty()) j["proposal"] = p.proposal;
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

Status read_campaign_params(const std::string& dir, CampaignParams& out, bool& found) {
  const std::string path = dir + "/campaign.json";
  found = std::filesystem::exists(path);
  if (!found) return Status();
  std::ifstream f(path, std::ios::binary);
  if (!f) return Status::error(path + ": cannot read");
  const auto j = nlohmann::json::parse(f, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object()) return Status::error(path + ": not a JSON object");
  // kCampaignFormat is the only one; a file without the key is older than the key and is format 1 too.
  if (j.contains("format") && j["format"] != kCampaignFormat) {
    return Status::error(path + ": \"format\" is " + j["format"].dump() + "; this flotilla reads format " +
                         std::to_string(kCampaignFormat) + " (written by another version?)");
  }
  auto string_field = [&](const char* key, std::string& into) -> Status {
    if (!j.contains(key)) return Status::error(path + ": missing \"" + key + "\"");
    if (!j[key].is_string()) return Status::error(path + ": \"" + key + "\" is not a string");
    into = j[key].get<std::string>();
    return Status();
  };
  auto list_field = [&](const char* key, std::vector<std::string>& into, bool optional) -> Status {
    into.clear();
    if (!j.contains(key)) return optional ? Status() : Status::error(path + ": missing \"" + key + "\"");
    if (!j[key].is_array()) return Status::error(path + ": \"" + key + "\" is not a list of strings");
    for (const auto& item : j[key]) {
      if (!item.is_string())
        return Status::error(path + ": \"" + key + "\" holds a value that is not a string");
      into.push_back(item.get<std::string>());
    }
    return Status();
  };
  for (Status s :
       {string_field("scenario", out.scenario_path), string_field("scenario_hash", out.scenario_hash),
        string_field("rule", out.rule), string_field("shard", out.shard), list_field("sets", out.sets, false),
        list_field("inputs", out.inputs, false), list_field("proposal", out.proposal, true)}) {
    if (!s.ok()) return s;
  }
  if (!j.contains("seed")) return Status::error(path + ": missing \"seed\"");
  if (!j["seed"].is_number_unsigned())
    return Status::error(path + ": \"seed\" is not a non-negative integer");
  out.seed = j["seed"].get<uint64_t>();
  return Status();
}

Status check_same_campaign(const std::string& dir, const CampaignParams& existing,
                           const CampaignParams& wanted, bool ignore_shard) {
  std::vector<std::tuple<std::string, std::string, std::string>> fields = {
      {"scenario", existing.scenario_path, wanted.scenario_path},
      {"scenario_hash (file text and --set)", existing.scenario_hash, wanted.scenario_hash},
      {"sets", joined(existing.sets), joined(wanted.sets)},
      {"seed", std::to_string(existing.seed), std::to_string(wanted.seed)},
      {"rule", existing.rule, wanted.rule},
      {"inputs", joined(existing.inputs), joined(wanted.inputs)},
      {"proposal", joined(existing.proposal), joined(wanted.proposal)},
  };
  if (!ignore_shard) fields.emplace_back("shard", existing.shard, wanted.shard);
  for (const auto& [name, was, now] : fields) {
    if (was != now) {
      return Status::error(dir + "/campaign.json: " + name + " was \"" + was + "\", this run has \"" + now +
                           "\"; resume with the same parameters or use another --out");
    }
  }
  return Status();
}

Status write_campaign_params(const std::string& dir, const CampaignParams& p) {
  return write_file_atomically(dir + "/campaign.json", campaign_params_json(p));
}

}  // namespace flotilla::verify
