// Feeds arbitrary values to the config value grammar: one key of the table (picked by the first two bytes)
// checked and set with the rest as its value, and the same text through the one number grammar
// (hal/number_text.h) that every number key uses.
// Invariants: a value Config::set accepts passes check_config_value and reads back within the key's bounds;
// the number grammar agrees with itself (a whole number parses as the same double, a finite double that is a
// whole number within 2^53 parses as that integer) and format_double() re-parses to the same double.
#include <cmath>
#include <cstdint>
#include <iterator>
#include <string>
#include <string_view>

#include "daemon/config.h"
#include "daemon/config_table.h"
#include "fuzz/fuzz_input.h"
#include "hal/number_text.h"

namespace {

using namespace flotilla;
using namespace flotilla::daemon;

// Members of the "prefix.*" families the value goes to (sim.* keys are checked by sim_hal's own table).
constexpr std::string_view kFamilyMembers[] = {"model",  "seed",    "start",    "heading_deg",
                                               "step_s", "current", "wind",     "gps_sigma_m",
                                               "gps_hz", "speed",   "radius_m", "x"};

// A concrete key name for a table entry (a "prefix.*" family gets one of kFamilyMembers).
std::string member_name(const ConfigKey& entry, uint8_t pick) {
  std::string name(entry.name);
  if (name.ends_with(".*")) {
    name = name.substr(0, name.size() - 1) + std::string(kFamilyMembers[pick % std::size(kFamilyMembers)]);
  }
  return name;
}

void check_number_grammar(std::string_view text) {
  const std::optional<double> d = hal::parse_finite_double(text);
  const std::optional<int64_t> n = hal::parse_whole_number(text);
  if (d) {
    FLOTILLA_FUZZ_CHECK(std::isfinite(*d));
    const std::optional<double> again = hal::parse_finite_double(hal::format_double(*d));
    FLOTILLA_FUZZ_CHECK(again && *again == *d);
    if (std::floor(*d) == *d && std::fabs(*d) <= 9007199254740992.0) {
      FLOTILLA_FUZZ_CHECK(n && static_cast<double>(*n) == *d);
    }
  }
  if (n) FLOTILLA_FUZZ_CHECK(d && *d == static_cast<double>(*n));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  flotilla::fuzz::FuzzInput in(data, size);
  const auto keys = config_keys();
  const ConfigKey& entry = keys[in.take_uint(2) % keys.size()];
  const uint8_t pick = in.take_byte();
  const std::string_view value = in.rest_text();
  check_number_grammar(value);

  const std::string key = member_name(entry, pick);
  const ConfigKey* found = find_config_key(key);
  FLOTILLA_FUZZ_CHECK(found != nullptr);
  Config cfg;
  if (!cfg.set(key, value).ok()) return 0;
  FLOTILLA_FUZZ_CHECK(cfg.text(key) == value);
  FLOTILLA_FUZZ_CHECK(check_config_value(*found, value).empty());
  if (found->type == ConfigType::kInt) {
    const double v = static_cast<double>(cfg.integer(key));
    FLOTILLA_FUZZ_CHECK(v >= found->min && v <= found->max);
  } else if (found->type == ConfigType::kDouble) {
    const double v = cfg.real(key);
    FLOTILLA_FUZZ_CHECK(std::isfinite(v) && v >= found->min && v <= found->max);
  } else if (found->type == ConfigType::kBool) {
    FLOTILLA_FUZZ_CHECK(value == "true" || value == "false");
  }
  return 0;
}
