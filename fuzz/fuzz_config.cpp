// Feeds arbitrary text to flotillad's config parser (the key=value format of --config files and --set). The
// first byte picks the entry point: even = a whole file (Config::parse), odd = one --set setting
// (Config::parse_setting).
// Invariants: every key the parser kept is in the key table and its value passes the table's check (an
// integer or real key reads back within [min, max], a bool is true|false); every error line is printable
// ASCII and cut to the documented length, and at most kMaxReportedErrors + 1 lines are reported.
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "daemon/config.h"
#include "daemon/config_table.h"
#include "daemon/key_value_text.h"
#include "fuzz/fuzz_input.h"

namespace {

using namespace flotilla::daemon;

void check_kept(const Config& cfg) {
  for (const auto& [key, value] : cfg.values()) {
    const ConfigKey* entry = find_config_key(key);
    FLOTILLA_FUZZ_CHECK(entry != nullptr);
    FLOTILLA_FUZZ_CHECK(check_config_value(*entry, value).empty());
    switch (entry->type) {
      case ConfigType::kInt: {
        const double v = static_cast<double>(cfg.integer(key));
        FLOTILLA_FUZZ_CHECK(v >= entry->min && v <= entry->max);
        break;
      }
      case ConfigType::kDouble: {
        const double v = cfg.real(key);
        FLOTILLA_FUZZ_CHECK(std::isfinite(v) && v >= entry->min && v <= entry->max);
        break;
      }
      case ConfigType::kBool:
        FLOTILLA_FUZZ_CHECK(value == "true" || value == "false");
        break;
      default:
        break;
    }
    FLOTILLA_FUZZ_CHECK(!cfg.origin(key).empty());
  }
}

void check_errors(const std::vector<std::string>& errors) {
  FLOTILLA_FUZZ_CHECK(errors.size() <= kMaxReportedErrors + 1);
  for (const std::string& e : errors) {
    // printable() stops after the escape that crosses kMaxErrorBytes (up to 4 bytes) and appends "...".
    FLOTILLA_FUZZ_CHECK(!e.empty() && e.size() <= kMaxErrorBytes + 6);
    for (const char c : e) {
      const auto u = static_cast<unsigned char>(c);
      FLOTILLA_FUZZ_CHECK(u >= 0x20 && u < 0x7f);
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  flotilla::fuzz::FuzzInput in(data, size);
  const bool as_setting = (in.take_byte() & 1u) != 0;
  const std::string_view text = in.rest_text();
  Config cfg;
  std::vector<std::string> errors;
  if (as_setting) {
    cfg.parse_setting(text, errors);
  } else {
    cfg.parse(text, "fuzz.conf", errors);
  }
  check_kept(cfg);
  check_errors(errors);
  return 0;
}
